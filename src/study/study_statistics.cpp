#include "uuvtrack/study/study_statistics.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <random>
#include <stdexcept>

#include "uuvtrack/core/random_streams.h"
#include "uuvtrack/core/types.h"

namespace uuvtrack {

namespace {

constexpr double kLowerTail = 0.025;  // a 95 % interval
constexpr double kUpperTail = 0.975;

/// Uniform indices in [0, n), exactly uniform: Lemire's multiply-and-reject ("Fast random
/// integer generation in an interval", 2019) on 32-bit halves of the 64-bit draws (low half
/// first), so that one draw of the generator usually gives two indices. For n >= 2^32 (no
/// study is that large) the multiply-high of a whole draw, whose bias is below n / 2^64.
class IndexPicker {
 public:
  explicit IndexPicker(size_t n)
      : n_(n),
        threshold_(static_cast<std::uint32_t>(-static_cast<std::uint32_t>(n)) %
                   static_cast<std::uint32_t>(n < (1ull << 32) ? n : 1)) {}
  size_t operator()(std::mt19937_64& rng) {
    if (n_ >= (1ull << 32)) {
      __extension__ using u128 = unsigned __int128;
      return static_cast<size_t>((static_cast<u128>(rng()) * n_) >> 64);
    }
    for (;;) {
      const std::uint64_t m = static_cast<std::uint64_t>(next32(rng)) * n_;
      if (static_cast<std::uint32_t>(m) >= threshold_) return static_cast<size_t>(m >> 32);
    }
  }

 private:
  std::uint32_t next32(std::mt19937_64& rng) {
    if (have_high_) {
      have_high_ = false;
      return static_cast<std::uint32_t>(bits_ >> 32);
    }
    bits_ = rng();
    have_high_ = true;
    return static_cast<std::uint32_t>(bits_);
  }
  std::uint64_t n_;
  std::uint32_t threshold_;  // (2^32 - n) mod n: products below it in the low half are redrawn
  std::uint64_t bits_ = 0;
  bool have_high_ = false;
};

/// A bootstrap endpoint and its Monte Carlo standard error, from the B statistics sorted.
struct Endpoint {
  double value, mc_se;
};
Endpoint endpoint(std::span<const double> sorted_stats, double q) {
  const double b = static_cast<double>(sorted_stats.size());
  const double spread = std::sqrt(b * q * (1 - q)) / b;  // one binomial sd of the rank, as a level
  const double above = percentile_sorted(sorted_stats, std::min(1.0, q + spread));
  const double below = percentile_sorted(sorted_stats, std::max(0.0, q - spread));
  return {percentile_sorted(sorted_stats, q), 0.5 * (above - below)};
}

/// The 2.5 % and 97.5 % percentiles of the bootstrap statistics, with their Monte Carlo errors.
BootstrapInterval percentile_interval(std::vector<double>& stats) {
  std::sort(stats.begin(), stats.end());
  const Endpoint low = endpoint(stats, kLowerTail), high = endpoint(stats, kUpperTail);
  return {{low.value, high.value}, {low.mc_se, high.mc_se}};
}

constexpr BootstrapInterval kNoInterval{{kNan, kNan}, {kNan, kNan}};

/// Bootstrap statistics of `sorted` (ascending): each of `resamples` resamples is a count per
/// sorted value (its indices drawn with IndexPicker from the Bootstrap stream); `mean_stats`
/// (if not null) receives each resample's mean and `level_stats[k]` its percentile
/// `levels[k]` (numpy's linear method over the resample's sorted values).
void bootstrap_sorted(std::span<const double> sorted, int resamples, std::uint64_t seed,
                      std::vector<double>* mean_stats, std::span<const double> levels,
                      std::vector<std::vector<double>>& level_stats) {
  const size_t n = sorted.size();
  const size_t b = static_cast<size_t>(resamples);
  // The order statistics (0-based ranks of the resample) each level needs: floor(h), and the
  // next one when it exists, h = (n - 1) level.
  struct Need {
    size_t rank, slot;
  };
  std::vector<Need> needs;
  std::vector<double> fraction(levels.size());
  for (size_t k = 0; k < levels.size(); ++k) {
    const double h = static_cast<double>(n - 1) * levels[k];
    const size_t lo = static_cast<size_t>(std::floor(h));
    fraction[k] = h - static_cast<double>(lo);
    needs.push_back({lo, 2 * k});
    needs.push_back({std::min(lo + 1, n - 1), 2 * k + 1});
  }
  std::sort(needs.begin(), needs.end(),
            [](const Need& x, const Need& y) { return x.rank < y.rank; });
  std::vector<double> order_stat(needs.size());
  if (mean_stats) mean_stats->assign(b, 0.0);
  level_stats.assign(levels.size(), std::vector<double>(b));

  std::mt19937_64 rng = random_stream(seed, 0, RandomStream::Bootstrap);
  IndexPicker pick(n);
  std::vector<std::uint32_t> count(n);
  for (size_t r = 0; r < b; ++r) {
    std::fill(count.begin(), count.end(), 0u);
    for (size_t k = 0; k < n; ++k) ++count[pick(rng)];
    if (mean_stats) {
      double sum = 0;
      for (size_t i = 0; i < n; ++i) sum += static_cast<double>(count[i]) * sorted[i];
      (*mean_stats)[r] = sum / static_cast<double>(n);
    }
    size_t seen = 0, next = 0;
    for (size_t i = 0; next < needs.size(); ++i) {
      seen += count[i];  // the resample's ranks below `seen` hold values up to sorted[i]
      while (next < needs.size() && needs[next].rank < seen)
        order_stat[needs[next++].slot] = sorted[i];
    }
    for (size_t k = 0; k < levels.size(); ++k) {
      const double lo = order_stat[2 * k], hi = order_stat[2 * k + 1];
      level_stats[k][r] = fraction[k] == 0 ? lo : lo + fraction[k] * (hi - lo);
    }
  }
}

/// P(X <= k) for X ~ Binomial(n, p), 0 < p < 1, summed from the pmf in logs.
double binomial_cdf(size_t k, size_t n, double p) {
  if (k >= n) return 1.0;
  const double nn = static_cast<double>(n);
  const double log_p = std::log(p), log_q = std::log1p(-p);
  const double log_n_factorial = std::lgamma(nn + 1);
  double sum = 0;
  for (size_t i = 0; i <= k; ++i) {
    const double ii = static_cast<double>(i);
    sum += std::exp(log_n_factorial - std::lgamma(ii + 1) - std::lgamma(nn - ii + 1) + ii * log_p +
                    (nn - ii) * log_q);
  }
  return std::min(sum, 1.0);
}

/// The p in (0, 1) where the decreasing function f(p) crosses `target`, by bisection.
template <class F>
double solve_decreasing(F f, double target) {
  double lo = 0, hi = 1;
  for (int i = 0; i < 200 && hi - lo > 0; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (f(mid) > target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/// Midranks of |d| (1-based, ties averaged) doubled, so that they are whole numbers; and the
/// tie term sum(t^3 - t) over tie groups of size t.
std::vector<std::uint64_t> doubled_midranks(std::span<const double> d, double& tie_term) {
  const size_t n = d.size();
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(),
            [&](size_t i, size_t j) { return std::abs(d[i]) < std::abs(d[j]); });
  std::vector<std::uint64_t> rank2(n);
  tie_term = 0;
  for (size_t start = 0; start < n;) {
    size_t end = start + 1;
    while (end < n && std::abs(d[order[end]]) == std::abs(d[order[start]])) ++end;
    const double t = static_cast<double>(end - start);
    for (size_t k = start; k < end; ++k) rank2[order[k]] = start + 1 + end;  // 2 x midrank
    tie_term += t * t * t - t;
    start = end;
  }
  return rank2;
}

/// counts[s] = the number of the 2^n sign patterns whose positive weights sum to s (exact in
/// doubles up to 2^53 patterns).
std::vector<double> sign_pattern_counts(std::span<const std::uint64_t> weights) {
  std::uint64_t total = 0;
  for (std::uint64_t w : weights) total += w;
  std::vector<double> count(total + 1, 0.0);
  count[0] = 1;
  std::uint64_t reach = 0;
  for (std::uint64_t w : weights) {
    reach += w;
    for (std::uint64_t s = reach; s >= w; --s) count[s] += count[s - w];
  }
  return count;
}

/// The largest c with P(W+ <= c) <= 0.025 under the signed-rank null distribution of n
/// untied differences, or -1 when there is none (n < 6).
long signed_rank_lower_critical(size_t n) {
  if (n == 0) return -1;
  if (n <= kWilcoxonExactMax) {
    std::vector<std::uint64_t> ranks(n);
    std::iota(ranks.begin(), ranks.end(), std::uint64_t{1});
    const std::vector<double> count = sign_pattern_counts(ranks);
    const double patterns = std::ldexp(1.0, static_cast<int>(n));
    double cumulative = 0;
    long c = -1;
    for (size_t s = 0; s < count.size(); ++s) {
      cumulative += count[s];
      if (cumulative / patterns > kLowerTail) break;
      c = static_cast<long>(s);
    }
    return c;
  }
  const double nn = static_cast<double>(n);
  const double mu = nn * (nn + 1) / 4, sd = std::sqrt(nn * (nn + 1) * (2 * nn + 1) / 24);
  return static_cast<long>(std::floor(mu - 0.5 - kZ975 * sd));
}

/// Doubles in an order-preserving unsigned code (negative values below positive ones).
std::uint64_t order_key(double x) {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
  return bits >> 63 ? ~bits : bits | (1ull << 63);
}
double from_order_key(std::uint64_t key) {
  return std::bit_cast<double>(key >> 63 ? key & ~(1ull << 63) : ~key);
}

/// The number of Walsh averages (d_i + d_j) / 2, i <= j, of `sorted` that are <= t. For a
/// fixed i the averages grow with j and the boundary moves down as i grows: O(n).
std::uint64_t walsh_at_most(std::span<const double> sorted, double t) {
  const size_t n = sorted.size();
  std::uint64_t count = 0;
  size_t end = n;  // averages (i, j) with j < end are <= t
  for (size_t i = 0; i < n; ++i) {
    while (end > i && (sorted[i] + sorted[end - 1]) * 0.5 > t) --end;
    if (end <= i) break;
    count += end - i;
  }
  return count;
}

/// P(|T| <= t) for Student's t with a whole number nu >= 1 of degrees of freedom: the finite
/// series in theta = atan(t / sqrt(nu)) (Abramowitz & Stegun 26.7.3): for odd nu,
/// (2/pi) (theta + sin cos (1 + 2/3 c + 2.4/(3.5) c^2 + ...)), for even nu,
/// sin (1 + 1/2 c + 1.3/(2.4) c^2 + ...), c = cos^2 theta, up to the power (nu - 3)/2 or
/// (nu - 2)/2.
double student_t_central(double t, size_t nu) {
  const double theta = std::atan(t / std::sqrt(static_cast<double>(nu)));
  const double sin_t = std::sin(theta), cos_t = std::cos(theta), c = cos_t * cos_t;
  double term = 1, sum = 1;
  if (nu % 2 == 1) {
    if (nu == 1) return 2 * theta / std::numbers::pi;
    for (size_t k = 1; 2 * k + 1 < nu; ++k) {  // powers c^1 .. c^((nu - 3) / 2)
      term *= c * static_cast<double>(2 * k) / static_cast<double>(2 * k + 1);
      sum += term;
    }
    return 2 / std::numbers::pi * (theta + sin_t * cos_t * sum);
  }
  for (size_t k = 1; 2 * k < nu; ++k) {  // powers c^1 .. c^((nu - 2) / 2)
    term *= c * static_cast<double>(2 * k - 1) / static_cast<double>(2 * k);
    sum += term;
  }
  return sin_t * sum;
}

}  // namespace

double student_t_975(size_t dof) {
  if (dof == 0) return kNan;
  if (dof > 200) {
    // Cornish-Fisher (A&S 26.7.5): t = z + g1/nu + g2/nu^2 + g3/nu^3 + g4/nu^4.
    const double z = kZ975, z2 = z * z, nu = static_cast<double>(dof);
    const double g1 = (z2 + 1) * z / 4;
    const double g2 = ((5 * z2 + 16) * z2 + 3) * z / 96;
    const double g3 = (((3 * z2 + 19) * z2 + 17) * z2 - 15) * z / 384;
    const double g4 = ((((79 * z2 + 776) * z2 + 1482) * z2 - 1920) * z2 - 945) * z / 92160;
    return z + (g1 + (g2 + (g3 + g4 / nu) / nu) / nu) / nu;
  }
  double lo = 0, hi = 100;  // t_{0.975, 1} = 12.71
  for (int i = 0; i < 200 && hi - lo > 0; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (student_t_central(mid, dof) < 0.95 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double runs_for_relative_precision(double mean, double std, size_t n, double relative) {
  if (n < 2 || !std::isfinite(mean) || mean == 0 || !std::isfinite(std)) return kNan;
  if (std == 0) return 2;
  const double ratio = relative * std::abs(mean) / std;  // the half-width allowed, in stds
  const double normal = std::ceil(kZ975 * kZ975 / (ratio * ratio));
  if (!(normal < 1e15)) return normal;  // t = z to double precision there
  // t_{0.975, n-1} / sqrt(n) falls as n grows; t > z, so the answer is at least `normal`.
  double runs = std::max(2.0, normal);
  while (student_t_975(static_cast<size_t>(runs) - 1) / std::sqrt(runs) > ratio) ++runs;
  return runs;
}

double mean(std::span<const double> x) {
  if (x.empty()) return kNan;
  return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

double sample_std(std::span<const double> x) {
  if (x.empty()) return kNan;
  if (x.size() == 1) return 0.0;
  const double m = mean(x);
  double ss = 0;
  for (double v : x) ss += (v - m) * (v - m);
  return std::sqrt(ss / static_cast<double>(x.size() - 1));
}

double percentile_sorted(std::span<const double> sorted, double p) {
  if (sorted.empty()) return kNan;
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const size_t lo = static_cast<size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  const double frac = h - static_cast<double>(lo);
  return sorted[lo] + frac * (sorted[lo + 1] - sorted[lo]);
}

double percentile(std::span<const double> x, double p) {
  std::vector<double> sorted(x.begin(), x.end());
  std::sort(sorted.begin(), sorted.end());
  return percentile_sorted(sorted, p);
}

double median(std::span<const double> x) { return percentile(x, 0.5); }

Interval bootstrap_mean_ci(std::span<const double> x, int resamples, std::uint64_t seed) {
  if (x.empty() || resamples < 1) return {kNan, kNan};
  std::vector<double> sorted(x.begin(), x.end());
  std::sort(sorted.begin(), sorted.end());
  std::vector<double> means;
  std::vector<std::vector<double>> none;
  bootstrap_sorted(sorted, resamples, seed, &means, {}, none);
  return percentile_interval(means).ci;
}

BootstrapInterval bootstrap_median(std::span<const double> x, int resamples, std::uint64_t seed) {
  if (x.empty() || resamples < 1) return kNoInterval;
  std::vector<double> sorted(x.begin(), x.end());
  std::sort(sorted.begin(), sorted.end());
  const double half[] = {0.5};
  std::vector<std::vector<double>> medians;
  bootstrap_sorted(sorted, resamples, seed, nullptr, half, medians);
  return percentile_interval(medians[0]);
}

Interval bootstrap_median_ci(std::span<const double> x, int resamples, std::uint64_t seed) {
  return bootstrap_median(x, resamples, seed).ci;
}

Summary summarize(std::span<const double> x, int resamples, std::uint64_t seed) {
  Summary s;
  s.n = x.size();
  if (x.empty()) {
    s.mean = s.std = s.median = s.p5 = s.p95 = s.min = s.max = s.runs_for_5pct = kNan;
    s.mean_ci = s.median_ci = s.p95_ci = kNoInterval;
    return s;
  }
  std::vector<double> sorted(x.begin(), x.end());
  std::sort(sorted.begin(), sorted.end());
  s.mean = mean(x);
  s.std = sample_std(x);
  s.median = percentile_sorted(sorted, 0.5);
  s.p5 = percentile_sorted(sorted, 0.05);
  s.p95 = percentile_sorted(sorted, 0.95);
  s.min = sorted.front();
  s.max = sorted.back();
  s.runs_for_5pct = runs_for_relative_precision(s.mean, s.std, s.n);
  if (resamples < 1) {
    s.mean_ci = s.median_ci = s.p95_ci = kNoInterval;
    return s;
  }
  std::vector<double> means;
  std::vector<std::vector<double>> at_levels;
  const double levels[] = {0.5, 0.95};
  bootstrap_sorted(sorted, resamples, seed, &means, levels, at_levels);
  s.mean_ci = percentile_interval(means);
  s.median_ci = percentile_interval(at_levels[0]);
  s.p95_ci = percentile_interval(at_levels[1]);
  return s;
}

Interval clopper_pearson_interval(size_t successes, size_t trials) {
  if (trials == 0 || successes > trials) return {kNan, kNan};
  const size_t k = successes, n = trials;
  // low: P(X >= k | p) = 0.025, i.e. P(X <= k - 1 | p) = 0.975 (decreasing in p);
  // high: P(X <= k | p) = 0.025.
  const double low =
      k == 0 ? 0.0
             : solve_decreasing([&](double p) { return binomial_cdf(k - 1, n, p); }, kUpperTail);
  const double high =
      k == n ? 1.0 : solve_decreasing([&](double p) { return binomial_cdf(k, n, p); }, kLowerTail);
  return {low, high};
}

Interval wilson_interval(double share, size_t trials) {
  if (trials == 0 || std::isnan(share)) return {kNan, kNan};
  const double n = static_cast<double>(trials), z2 = kZ975 * kZ975;
  const double denominator = 1 + z2 / n;
  const double centre = (share + z2 / (2 * n)) / denominator;
  const double half = kZ975 * std::sqrt(share * (1 - share) / n + z2 / (4 * n * n)) / denominator;
  // The ends are exact at a share of 0 or 1 (centre and half cancel, but not in rounding).
  return {share == 0 ? 0.0 : std::max(0.0, centre - half),
          share == 1 ? 1.0 : std::min(1.0, centre + half)};
}

double mcnemar_exact_p(size_t only_a, size_t only_b) {
  const size_t discordant = only_a + only_b;
  if (discordant == 0) return 1.0;
  return std::min(1.0, 2.0 * binomial_cdf(std::min(only_a, only_b), discordant, 0.5));
}

std::vector<double> holm_adjust(std::span<const double> p) {
  std::vector<size_t> order;
  for (size_t i = 0; i < p.size(); ++i)
    if (!std::isnan(p[i])) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](size_t i, size_t j) { return p[i] < p[j]; });
  std::vector<double> adjusted(p.size(), kNan);
  const double m = static_cast<double>(order.size());
  double running = 0;
  for (size_t k = 0; k < order.size(); ++k) {
    running = std::max(running, std::min(1.0, (m - static_cast<double>(k)) * p[order[k]]));
    adjusted[order[k]] = running;
  }
  return adjusted;
}

const char* wilcoxon_method_name(WilcoxonMethod m) {
  switch (m) {
    case WilcoxonMethod::Exact:
      return "exact";
    case WilcoxonMethod::Normal:
      return "normal";
    case WilcoxonMethod::None:
      break;
  }
  return "none";
}

WilcoxonTest wilcoxon_signed_rank(std::span<const double> differences) {
  WilcoxonTest t;
  std::vector<double> d;
  for (double v : differences)
    if (v != 0.0) d.push_back(v);  // Wilcoxon's method: zeros dropped
  t.zeros = differences.size() - d.size();
  t.nonzero = d.size();
  const size_t n = d.size();
  if (n == 0) return t;  // p = 1, method None, rank-biserial 0

  double tie_term = 0;
  const std::vector<std::uint64_t> rank2 = doubled_midranks(d, tie_term);
  std::uint64_t w2_plus = 0;  // 2 W+
  for (size_t i = 0; i < n; ++i)
    if (d[i] > 0) w2_plus += rank2[i];
  const double nn = static_cast<double>(n);
  const double total = nn * (nn + 1) / 2;
  t.w_plus = 0.5 * static_cast<double>(w2_plus);
  t.w_minus = total - t.w_plus;
  t.rank_biserial = (t.w_plus - t.w_minus) / total;

  if (n <= kWilcoxonExactMax) {
    // Every sign pattern of the observed midranks is equally likely under the null.
    const std::vector<double> count = sign_pattern_counts(rank2);
    double at_most = 0, at_least = 0;
    for (size_t s = 0; s < count.size(); ++s) {
      if (s <= w2_plus) at_most += count[s];
      if (s >= w2_plus) at_least += count[s];
    }
    const double patterns = std::ldexp(1.0, static_cast<int>(n));
    t.p = std::min(1.0, 2.0 * std::min(at_most, at_least) / patterns);
    t.method = WilcoxonMethod::Exact;
    return t;
  }
  t.method = WilcoxonMethod::Normal;
  const double mean_w = total / 2;
  const double var_w = nn * (nn + 1) * (2 * nn + 1) / 24 - tie_term / 48;
  if (var_w <= 0) return t;
  const double z = std::max(std::abs(t.w_plus - mean_w) - 0.5, 0.0) / std::sqrt(var_w);
  t.p = std::min(1.0, std::erfc(z / std::sqrt(2.0)));
  return t;
}

double wilcoxon_signed_rank_p(std::span<const double> differences) {
  return wilcoxon_signed_rank(differences).p;
}

double walsh_order_statistic(std::span<const double> sorted, std::uint64_t k) {
  // The smallest double t with at least k averages <= t is the k-th average: bisect over the
  // doubles' order codes between min and max (about 64 counts).
  std::uint64_t lo = order_key(sorted.front()) - 1, hi = order_key(sorted.back());
  while (hi - lo > 1) {
    const std::uint64_t mid = lo + (hi - lo) / 2;
    (walsh_at_most(sorted, from_order_key(mid)) >= k ? hi : lo) = mid;
  }
  return from_order_key(hi) + 0.0;  // + 0.0: no -0
}

HodgesLehmann hodges_lehmann(std::span<const double> differences) {
  HodgesLehmann h{kNan, {kNan, kNan}};
  const size_t n = differences.size();
  if (n == 0) return h;
  std::vector<double> sorted(differences.begin(), differences.end());
  std::sort(sorted.begin(), sorted.end());
  const std::uint64_t m = static_cast<std::uint64_t>(n) * (n + 1) / 2;
  if (m % 2 == 1) {
    h.estimate = walsh_order_statistic(sorted, (m + 1) / 2);
  } else {
    const double lower = walsh_order_statistic(sorted, m / 2);
    const double upper = walsh_order_statistic(sorted, m / 2 + 1);
    h.estimate = lower + 0.5 * (upper - lower);
  }
  const long c = signed_rank_lower_critical(n);
  if (c >= 0) {
    const std::uint64_t rank = static_cast<std::uint64_t>(c) + 1;
    h.ci = {walsh_order_statistic(sorted, rank), walsh_order_statistic(sorted, m + 1 - rank)};
  }
  return h;
}

PairedComparison compare_paired(std::span<const double> a, std::span<const double> b, int resamples,
                                std::uint64_t seed) {
  if (a.size() != b.size())
    throw std::invalid_argument("compare_paired: the two samples differ in length");
  PairedComparison c;
  c.n = a.size();
  if (c.n == 0) {
    c.win_rate = c.median_difference = kNan;
    c.win_rate_ci = {kNan, kNan};
    c.median_difference_ci = kNoInterval;
    c.hodges_lehmann = {kNan, {kNan, kNan}};
    c.wilcoxon.p = kNan;
    return c;
  }
  std::vector<double> diff(c.n);
  double wins = 0;
  for (size_t i = 0; i < c.n; ++i) {
    diff[i] = a[i] - b[i];
    wins += a[i] < b[i] ? 1.0 : (a[i] == b[i] ? 0.5 : 0.0);
  }
  c.win_rate = wins / static_cast<double>(c.n);
  c.win_rate_ci = wilson_interval(c.win_rate, c.n);
  c.median_difference = median(diff);
  c.median_difference_ci = bootstrap_median(diff, resamples, seed);
  c.hodges_lehmann = hodges_lehmann(diff);
  c.wilcoxon = wilcoxon_signed_rank(diff);
  return c;
}

AllRunsComparison compare_all_runs(std::span<const double> a, std::span<const double> b) {
  if (a.size() != b.size())
    throw std::invalid_argument("compare_all_runs: the two samples differ in length");
  AllRunsComparison c;
  c.n = a.size();
  if (c.n == 0) {
    c.win_rate = kNan;
    c.win_rate_ci = {kNan, kNan};
    c.wilcoxon.p = kNan;
    return c;
  }
  std::vector<double> diff(c.n);
  double wins = 0;
  for (size_t i = 0; i < c.n; ++i) {
    const bool a_diverged = std::isinf(a[i]), b_diverged = std::isinf(b[i]);
    c.a_only_diverged += a_diverged && !b_diverged;
    c.b_only_diverged += b_diverged && !a_diverged;
    c.both_diverged += a_diverged && b_diverged;
    diff[i] = a_diverged && b_diverged ? 0.0 : a[i] - b[i];  // two divergences tie
    wins += a[i] < b[i] ? 1.0 : (a[i] == b[i] ? 0.5 : 0.0);
  }
  c.win_rate = wins / static_cast<double>(c.n);
  c.win_rate_ci = wilson_interval(c.win_rate, c.n);
  c.wilcoxon = wilcoxon_signed_rank(diff);
  return c;
}

}  // namespace uuvtrack
