#pragma once
/// Statistics of a study's runs: summaries of one controller's metric over the runs, paired
/// comparisons of two controllers on the same draws, divergence counts and their tests, and the
/// multiple-comparison correction. docs/studies.md states every definition with an example;
/// in short:
/// - std is the sample standard deviation (divisor n - 1; 0 for n = 1).
/// - Percentiles use linear interpolation between order statistics, numpy's default
///   ("linear", Hyndman & Fan type 7): for sorted x_0..x_{n-1} and p in [0, 1], h = (n - 1) p,
///   P = x_floor(h) + (h - floor(h)) (x_floor(h)+1 - x_floor(h)). The median is P(0.5).
/// - Bootstrap CIs are percentile bootstraps (Efron & Tibshirani 1993, ch. 13): B resamples of
///   n values drawn with replacement from the values sorted ascending, the statistic of each,
///   and the 2.5 % and 97.5 % percentiles (definition above) of the B statistics. Every CI
///   starts a fresh generator random_stream(seed, 0, RandomStream::Bootstrap), so a CI depends
///   only on the data, B and the seed; resample indices are exactly uniform, by Lemire's
///   multiply-and-reject on the 32-bit halves of the generator's 64-bit draws (low half first).
///   The mean, median and p95 of one controller's metric share one set of resamples.
/// - The Monte Carlo standard error of a bootstrap endpoint at level q: with s = sqrt(B q (1-q))
///   (the binomial spread of the endpoint's rank), half the distance between the percentiles
///   q + s/B and q - s/B (clamped to [0, 1]) of the B statistics.
/// - Wilcoxon signed-rank test of d = a - b, two-sided, zeros dropped (Wilcoxon's method),
///   |d| ranked with midranks. With at most kWilcoxonExactMax non-zero differences: exact, by
///   counting all 2^n sign patterns of the observed midranks (ties and zeros allowed);
///   p = min(1, 2 min(P(W+ <= w), P(W+ >= w))). Above: the normal approximation with tie
///   correction and continuity correction. Infinite differences (a divergence) rank highest.
/// - Rank-biserial correlation (matched pairs): (W+ - W-) / (W+ + W-) over the non-zero
///   differences; -1 when a < b on every pair with a difference.
/// - Hodges-Lehmann estimate: the median of the n (n + 1) / 2 Walsh averages (d_i + d_j) / 2,
///   i <= j, all n differences (zeros included); its 95 % CI the Walsh averages of ranks C and
///   M + 1 - C, C from the signed-rank null distribution of n (exact up to kWilcoxonExactMax,
///   normal above).
/// - Clopper-Pearson (exact binomial) 95 % CI for a count, Wilson score 95 % CI for a share.
/// - McNemar's exact test: two-sided binomial test of b against b + c at 1/2.
/// - Holm's step-down adjustment of a family of p-values.
/// - Runs needed for +-5 % of the mean: the smallest n >= 2 whose 95 % t interval of the mean,
///   with the observed std s, has a half-width of at most 5 % of |mean|:
///   t_{0.975, n-1} s / sqrt(n) <= 0.05 |mean| (a t-based iteration from the normal formula's
///   n = (z s / (0.05 mean))^2 upward). Undefined (NaN) for a mean of 0 or fewer than 2 values:
///   a mean near 0 makes a relative precision meaningless, and n grows without bound.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace uuvtrack {

/// Exact Wilcoxon p-values (and exact Hodges-Lehmann ranks) up to this many differences.
constexpr size_t kWilcoxonExactMax = 50;
/// The normal quantile of 0.975 (two-sided 95 %).
constexpr double kZ975 = 1.959963984540054;

/// A confidence interval [low, high].
struct Interval {
  double low = 0;
  double high = 0;
};

double mean(std::span<const double> x);
/// Sample standard deviation (n - 1); 0 for a single value.
double sample_std(std::span<const double> x);
/// Percentile p in [0, 1] of values already sorted ascending (numpy's linear method).
double percentile_sorted(std::span<const double> sorted, double p);
/// Percentile p in [0, 1] (numpy's linear method); sorts a copy.
double percentile(std::span<const double> x, double p);
double median(std::span<const double> x);

/// A percentile-bootstrap 95 % CI and the Monte Carlo standard error of each endpoint.
struct BootstrapInterval {
  Interval ci;
  Interval mc_se;  ///< of ci.low and ci.high
};

/// Percentile-bootstrap 95 % CI of the mean with `resamples` resamples (see the header).
Interval bootstrap_mean_ci(std::span<const double> x, int resamples, std::uint64_t seed);
/// Percentile-bootstrap 95 % CI of the median, with its Monte Carlo errors.
BootstrapInterval bootstrap_median(std::span<const double> x, int resamples, std::uint64_t seed);
Interval bootstrap_median_ci(std::span<const double> x, int resamples, std::uint64_t seed);

/// The two-sided 95 % quantile of Student's t with `dof` >= 1 degrees of freedom, t_{0.975, dof}:
/// exact (the finite series of P(|T| <= t) for whole dof, solved by bisection) up to 200, the
/// Cornish-Fisher expansion in 1/dof to the fourth order above (error below 1e-12).
double student_t_975(size_t dof);

/// The fraction of |mean| a precision target asks for: +-5 %.
constexpr double kRelativePrecision = 0.05;
/// Runs needed for a 95 % t interval of the mean within +-`relative` |mean| (see the header),
/// from a sample's mean and std over n values; NaN when mean is 0 or not finite, or n < 2.
double runs_for_relative_precision(double mean, double std, size_t n,
                                   double relative = kRelativePrecision);

/// One metric of one controller over the runs. Empty input gives n = 0 and NaN elsewhere.
struct Summary {
  size_t n = 0;
  double mean = 0, std = 0, median = 0, p5 = 0, p95 = 0, min = 0, max = 0;
  double runs_for_5pct = 0;  ///< runs_for_relative_precision(mean, std, n)
  BootstrapInterval mean_ci, median_ci, p95_ci;  ///< bootstrap 95 % CIs, one set of resamples
};

Summary summarize(std::span<const double> x, int resamples, std::uint64_t seed);

/// Clopper-Pearson 95 % CI of a proportion from `successes` of `trials` (NaN for 0 trials).
Interval clopper_pearson_interval(size_t successes, size_t trials);
/// Wilson score 95 % CI of a share `share` of `trials` (the share may count ties as halves).
Interval wilson_interval(double share, size_t trials);
/// McNemar's exact two-sided p: only_a and only_b are the discordant pairs' counts.
double mcnemar_exact_p(size_t only_a, size_t only_b);
/// Holm-adjusted p-values, in the input's order: sorted ascending p_(1..m),
/// adj_(k) = max over j <= k of min(1, (m - j + 1) p_(j)). NaN entries stay NaN, outside the
/// family.
std::vector<double> holm_adjust(std::span<const double> p);

enum class WilcoxonMethod { None, Exact, Normal };
const char* wilcoxon_method_name(WilcoxonMethod m);

/// The signed-rank test of differences (infinities allowed; NaN not).
struct WilcoxonTest {
  size_t nonzero = 0;  ///< differences ranked
  size_t zeros = 0;    ///< zero differences, dropped
  double w_plus = 0;   ///< sum of the midranks of the positive differences
  double w_minus = 0;
  double p = 1;
  WilcoxonMethod method = WilcoxonMethod::None;  ///< None: no non-zero difference (p = 1)
  double rank_biserial = 0;                      ///< (W+ - W-) / (W+ + W-); 0 when none
};
WilcoxonTest wilcoxon_signed_rank(std::span<const double> differences);
/// Its two-sided p-value.
double wilcoxon_signed_rank_p(std::span<const double> differences);

/// The Hodges-Lehmann estimate of finite differences and its distribution-free 95 % CI (NaN
/// where n < 6: no rank gives 95 %).
struct HodgesLehmann {
  double estimate = 0;
  Interval ci;
};
HodgesLehmann hodges_lehmann(std::span<const double> differences);
/// The k-th smallest (1-based) Walsh average (d_i + d_j) / 2, i <= j, of `sorted` ascending.
double walsh_order_statistic(std::span<const double> sorted, std::uint64_t k);

/// Controller A against controller B on the same draws (a[i] and b[i] from run i), both
/// finite.
struct PairedComparison {
  size_t n = 0;         ///< pairs compared
  double win_rate = 0;  ///< share of pairs with a < b, ties counting 1/2
  Interval win_rate_ci;
  double median_difference = 0;  ///< median of a - b
  BootstrapInterval median_difference_ci;
  HodgesLehmann hodges_lehmann;
  WilcoxonTest wilcoxon;
};

/// Requires a.size() == b.size() (std::invalid_argument otherwise).
PairedComparison compare_paired(std::span<const double> a, std::span<const double> b, int resamples,
                                std::uint64_t seed);

/// A against B over all runs: a diverged run's value is +infinity, worse than any finite value;
/// two divergences tie (a zero difference, half a win each).
struct AllRunsComparison {
  size_t n = 0;
  size_t a_only_diverged = 0, b_only_diverged = 0, both_diverged = 0;
  double win_rate = 0;  ///< of A, ties counting 1/2
  Interval win_rate_ci;
  WilcoxonTest wilcoxon;
};
AllRunsComparison compare_all_runs(std::span<const double> a, std::span<const double> b);

}  // namespace uuvtrack
