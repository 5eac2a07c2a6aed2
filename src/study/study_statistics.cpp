#include "uuvtrack/study/study_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

#include "uuvtrack/core/random_streams.h"

namespace uuvtrack {

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kLowerTail = 0.025;  // a 95 % interval
constexpr double kUpperTail = 0.975;
// Exact Wilcoxon distribution up to this many non-zero differences (2^25 sign patterns, counted
// by a dynamic programme over rank sums, not enumerated).
constexpr size_t kWilcoxonExactMax = 25;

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

/// The 2.5 % and 97.5 % percentiles of the bootstrap statistics.
Interval percentile_interval(std::vector<double>& stats) {
  std::sort(stats.begin(), stats.end());
  return {percentile_sorted(stats, kLowerTail), percentile_sorted(stats, kUpperTail)};
}

}  // namespace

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
  std::mt19937_64 rng = random_stream(seed, 0, RandomStream::Bootstrap);
  IndexPicker pick(x.size());
  std::vector<double> stats(static_cast<size_t>(resamples));
  for (double& s : stats) {
    double sum = 0;
    for (size_t k = 0; k < x.size(); ++k) sum += x[pick(rng)];
    s = sum / static_cast<double>(x.size());
  }
  return percentile_interval(stats);
}

Interval bootstrap_median_ci(std::span<const double> x, int resamples, std::uint64_t seed) {
  if (x.empty() || resamples < 1) return {kNan, kNan};
  // A resample of the sorted values is sorted by index: count how often each index is drawn
  // and walk the counts to the middle order statistics (no sort per resample).
  std::vector<double> sorted(x.begin(), x.end());
  std::sort(sorted.begin(), sorted.end());
  const size_t n = sorted.size();
  const size_t lower_rank = (n - 1) / 2, upper_rank = n / 2;  // equal for odd n
  std::mt19937_64 rng = random_stream(seed, 0, RandomStream::Bootstrap);
  IndexPicker pick(n);
  std::vector<std::uint32_t> count(n);
  std::vector<double> stats(static_cast<size_t>(resamples));
  for (double& s : stats) {
    std::fill(count.begin(), count.end(), 0u);
    for (size_t k = 0; k < n; ++k) ++count[pick(rng)];
    size_t seen = 0, i = 0;
    while (seen + count[i] <= lower_rank) seen += count[i++];
    const double lower = sorted[i];
    while (seen + count[i] <= upper_rank) seen += count[i++];
    const double upper = sorted[i];
    s = lower + 0.5 * (upper - lower);
  }
  return percentile_interval(stats);
}

Summary summarize(std::span<const double> x, int resamples, std::uint64_t seed) {
  Summary s;
  s.n = x.size();
  if (x.empty()) {
    s.mean = s.std = s.median = s.p5 = s.p95 = s.min = s.max = kNan;
    s.mean_ci = {kNan, kNan};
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
  s.mean_ci = bootstrap_mean_ci(x, resamples, seed);
  return s;
}

double wilcoxon_signed_rank_p(std::span<const double> differences) {
  std::vector<double> d;
  for (double v : differences)
    if (v != 0.0) d.push_back(v);  // Wilcoxon's method: zeros dropped
  const size_t n = d.size();
  if (n == 0) return 1.0;

  // Average ranks of |d|, and the tie groups' sizes.
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(),
            [&](size_t i, size_t j) { return std::abs(d[i]) < std::abs(d[j]); });
  std::vector<double> rank(n);
  double tie_term = 0;  // sum of t^3 - t
  bool ties = false;
  for (size_t start = 0; start < n;) {
    size_t end = start + 1;
    while (end < n && std::abs(d[order[end]]) == std::abs(d[order[start]])) ++end;
    const double t = static_cast<double>(end - start);
    const double average = 0.5 * static_cast<double>(start + 1 + end);  // ranks start+1..end
    for (size_t k = start; k < end; ++k) rank[order[k]] = average;
    if (end - start > 1) {
      ties = true;
      tie_term += t * t * t - t;
    }
    start = end;
  }
  double w_plus = 0;
  for (size_t i = 0; i < n; ++i)
    if (d[i] > 0) w_plus += rank[i];

  const double nn = static_cast<double>(n);
  if (n <= kWilcoxonExactMax && !ties) {
    // Ranks are 1..n: count the sign patterns giving each rank sum (subset-sum counts).
    const size_t total = n * (n + 1) / 2;
    std::vector<double> count(total + 1, 0.0);
    count[0] = 1;
    for (size_t r = 1; r <= n; ++r)
      for (size_t s = total; s >= r; --s) count[s] += count[s - r];
    const size_t w = static_cast<size_t>(std::llround(w_plus));
    double at_most = 0, at_least = 0;
    for (size_t s = 0; s <= total; ++s) {
      if (s <= w) at_most += count[s];
      if (s >= w) at_least += count[s];
    }
    const double patterns = std::ldexp(1.0, static_cast<int>(n));
    return std::min(1.0, 2.0 * std::min(at_most, at_least) / patterns);
  }
  const double mean_w = nn * (nn + 1) / 4;
  const double var_w = nn * (nn + 1) * (2 * nn + 1) / 24 - tie_term / 48;
  if (var_w <= 0) return 1.0;
  const double z = std::max(std::abs(w_plus - mean_w) - 0.5, 0.0) / std::sqrt(var_w);
  return std::min(1.0, std::erfc(z / std::sqrt(2.0)));
}

PairedComparison compare_paired(std::span<const double> a, std::span<const double> b, int resamples,
                                std::uint64_t seed) {
  if (a.size() != b.size())
    throw std::invalid_argument("compare_paired: the two samples differ in length");
  PairedComparison c;
  c.n = a.size();
  if (c.n == 0) {
    c.win_rate = c.median_difference = kNan;
    c.median_difference_ci = {kNan, kNan};
    c.wilcoxon_p = kNan;
    return c;
  }
  std::vector<double> diff(c.n);
  double wins = 0;
  for (size_t i = 0; i < c.n; ++i) {
    diff[i] = a[i] - b[i];
    wins += a[i] < b[i] ? 1.0 : (a[i] == b[i] ? 0.5 : 0.0);
  }
  c.win_rate = wins / static_cast<double>(c.n);
  c.median_difference = median(diff);
  c.median_difference_ci = bootstrap_median_ci(diff, resamples, seed);
  c.wilcoxon_p = wilcoxon_signed_rank_p(diff);
  return c;
}

}  // namespace uuvtrack
