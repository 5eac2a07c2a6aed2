#pragma once
/// Statistics of a study's runs: summaries of one controller's metric over the runs, and paired
/// comparisons of two controllers on the same draws.
///
/// Definitions (also in docs/studies.md):
/// - std is the sample standard deviation (divisor n - 1; 0 for n = 1).
/// - Percentiles use linear interpolation between order statistics, numpy's default
///   ("linear", Hyndman & Fan type 7): for sorted x_0..x_{n-1} and p in [0, 1], h = (n - 1) p,
///   P = x_floor(h) + (h - floor(h)) (x_floor(h)+1 - x_floor(h)). The median is P(0.5).
/// - Bootstrap CIs are percentile bootstraps (Efron & Tibshirani 1993, ch. 13): B resamples of
///   n values drawn with replacement, the statistic of each, and the 2.5 % and 97.5 %
///   percentiles (definition above) of the B statistics. Every CI starts a fresh generator
///   random_stream(seed, 0, RandomStream::Bootstrap), so a CI depends only on the data, B and
///   the seed; resample indices are exactly uniform, by Lemire's multiply-and-reject on the
///   32-bit halves of the generator's 64-bit draws (low half first).
/// - Win rate of A over B: the share of pairs where A's value is lower (lower is better for
///   every metric of the study), a tie counting one half.
/// - Wilcoxon signed-rank test of the paired differences d = a - b, two-sided: zero
///   differences are dropped (Wilcoxon's method), |d| ranked with average ranks for ties,
///   W+ = the sum of the ranks of positive d. With n <= 25 non-zero differences and no ties,
///   the exact null distribution of W+ (all 2^n sign patterns equally likely) gives
///   p = min(1, 2 min(P(W+ <= w), P(W+ >= w))). Otherwise the normal approximation with
///   mean n(n+1)/4, variance n(n+1)(2n+1)/24 - sum(t^3 - t)/48 over tie groups of size t, and
///   continuity correction: z = max(|W+ - mean| - 1/2, 0) / sd, p = erfc(z / sqrt 2).
///   With no non-zero difference at all the p-value is 1 (nothing speaks against equality).

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace uuvtrack {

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

/// Percentile-bootstrap 95 % CI of the mean with `resamples` resamples (see the header).
Interval bootstrap_mean_ci(std::span<const double> x, int resamples, std::uint64_t seed);
/// Percentile-bootstrap 95 % CI of the median.
Interval bootstrap_median_ci(std::span<const double> x, int resamples, std::uint64_t seed);

/// One metric of one controller over the runs. Empty input gives n = 0 and NaN elsewhere.
struct Summary {
  size_t n = 0;
  double mean = 0, std = 0, median = 0, p5 = 0, p95 = 0, min = 0, max = 0;
  Interval mean_ci;  ///< bootstrap 95 % CI of the mean
};

Summary summarize(std::span<const double> x, int resamples, std::uint64_t seed);

/// Two-sided p-value of the Wilcoxon signed-rank test of the differences (see the header).
double wilcoxon_signed_rank_p(std::span<const double> differences);

/// Controller A against controller B on the same draws (a[i] and b[i] from run i).
struct PairedComparison {
  size_t n = 0;                   ///< pairs compared
  double win_rate = 0;            ///< share of pairs with a < b, ties counting 1/2
  double median_difference = 0;   ///< median of a - b
  Interval median_difference_ci;  ///< bootstrap 95 % CI of that median
  double wilcoxon_p = 1;          ///< two-sided signed-rank p-value of a - b
};

/// Requires a.size() == b.size() (std::invalid_argument otherwise).
PairedComparison compare_paired(std::span<const double> a, std::span<const double> b, int resamples,
                                std::uint64_t seed);

}  // namespace uuvtrack
