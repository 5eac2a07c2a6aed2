// The study statistics against hand computations and against numpy 1.24 / scipy 1.10.1 on
// small known tables (the reference values were computed once with those libraries; the
// Python lines are quoted beside each value).

#include "uuvtrack/study/study_statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace uuvtrack {
namespace {

// x = [3.1, 0.4, 2.2, 5.9, 1.7, 2.2, 4.8, 0.9]; sorted 0.4 0.9 1.7 2.2 2.2 3.1 4.8 5.9.
const std::vector<double> kTable{3.1, 0.4, 2.2, 5.9, 1.7, 2.2, 4.8, 0.9};

TEST(StudyStatistics, MomentsByHand) {
  EXPECT_NEAR(mean(kTable), 21.2 / 8, 1e-15);
  // sum (x - 2.65)^2 = 24.82 by hand; / 7.
  EXPECT_NEAR(sample_std(kTable), std::sqrt(24.82 / 7), 1e-14);
  EXPECT_EQ(sample_std(std::vector<double>{4.0}), 0.0);
  EXPECT_TRUE(std::isnan(mean(std::vector<double>{})));
}

TEST(StudyStatistics, PercentilesAsNumpyLinear) {
  // h = 7 p: p5 -> h = 0.35: 0.4 + 0.35 (0.9 - 0.4); p95 -> h = 6.65: 4.8 + 0.65 (5.9 - 4.8).
  EXPECT_NEAR(percentile(kTable, 0.05), 0.575, 1e-15);
  EXPECT_NEAR(percentile(kTable, 0.95), 5.515, 1e-14);
  EXPECT_NEAR(median(kTable), 2.2, 1e-15);  // (2.2 + 2.2) / 2
  // numpy: np.percentile(x, 5) = 0.5750000000000001, np.percentile(x, 95) = 5.515.
  EXPECT_NEAR(percentile(kTable, 0.05), 0.5750000000000001, 1e-15);
  EXPECT_EQ(percentile(kTable, 0.0), 0.4);
  EXPECT_EQ(percentile(kTable, 1.0), 5.9);
  EXPECT_NEAR(median(std::vector<double>{1, 2, 3, 10}), 2.5, 1e-15);
  const Summary s = summarize(kTable, 200, 1);
  EXPECT_EQ(s.n, 8u);
  EXPECT_EQ(s.min, 0.4);
  EXPECT_EQ(s.max, 5.9);
  EXPECT_NEAR(s.p95, 5.515, 1e-14);
  EXPECT_NEAR(s.std, 1.8830067141978772, 1e-14);  // np.std(x, ddof=1)
}

TEST(StudyStatistics, WilcoxonExactByHand) {
  // All three positive: W+ = 6 is the largest of 8 equally likely sums: p = 2/8.
  EXPECT_DOUBLE_EQ(wilcoxon_signed_rank_p(std::vector<double>{1, 2, 3}), 0.25);
  // d = [1, -2, 3, 4]: W+ = 1 + 3 + 4 = 8; subsets of {1,2,3,4} summing to >= 8: {1,3,4},
  // {2,3,4}, {1,2,3,4}: 3 of 16, p = 6/16.
  EXPECT_DOUBLE_EQ(wilcoxon_signed_rank_p(std::vector<double>{1, -2, 3, 4}), 0.375);
  // Signs balanced: the statistic at the centre gives p = 1.
  EXPECT_DOUBLE_EQ(wilcoxon_signed_rank_p(std::vector<double>{1, -2, -3, 4}), 1.0);
  // Zeros are dropped: the same as [1, 2, 3].
  EXPECT_DOUBLE_EQ(wilcoxon_signed_rank_p(std::vector<double>{0, 1, 0, 2, 3}), 0.25);
  EXPECT_EQ(wilcoxon_signed_rank_p(std::vector<double>{0, 0}), 1.0);
}

TEST(StudyStatistics, WilcoxonAgainstScipy) {
  // scipy.stats.wilcoxon(a, b, method='exact') -> pvalue=0.0390625 (n = 9, no ties).
  const std::vector<double> a{1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const std::vector<double> b{0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  std::vector<double> d(a.size());
  for (size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  EXPECT_NEAR(wilcoxon_signed_rank_p(d), 0.0390625, 1e-15);
  EXPECT_NEAR(compare_paired(a, b, 100, 1).wilcoxon_p, 0.0390625, 1e-15);

  // Ties and a zero: the normal approximation with tie and continuity correction.
  // scipy.stats.wilcoxon(d, method='approx', correction=True, zero_method='wilcox')
  const std::vector<double> tied{1.5, -0.5, 2.0, 3.5, -1.0, 0.0, 2.5, 4.0, -3.0, 1.0, 0.5, 6.0};
  EXPECT_NEAR(wilcoxon_signed_rank_p(tied), 0.08265631260981372, 1e-12);

  // n = 37 non-zero values with many ties (and 3 zeros), same scipy call -> 0.15775597841218336.
  const std::vector<double> many{2.3,  -2.3, 0.7, -0.3, -0.2, 0.1,  -1.7, 0.1, -0.6, 3.6,
                                 0.5,  -0.1, 0.0, -0.4, -0.8, -0.1, 0.8,  0.1, 1.3,  0.1,
                                 0.3,  1.8,  0.8, -0.2, 0.1,  0.8,  2.2,  0.0, 0.1,  1.3,
                                 -0.6, 0.0,  1.2, 0.9,  0.4,  1.0,  -2.5, 1.3, -0.7, -1.4};
  EXPECT_NEAR(wilcoxon_signed_rank_p(many), 0.15775597841218336, 1e-12);

  // n = 30 > 25 without ties of |d| except the mirrored pairs: scipy -> 0.008978543154890564.
  std::vector<double> shifted;
  for (int k = 1; k <= 30; ++k) shifted.push_back(k - 10.5);
  EXPECT_NEAR(wilcoxon_signed_rank_p(shifted), 0.008978543154890564, 1e-12);
}

TEST(StudyStatistics, WilcoxonNormalApproximationByHand) {
  // n = 30 distinct |d| = 1..30, positive except rank 1: W+ = 465 - 1 = 464, mean 232.5,
  // var = 30 31 61 / 24 = 2363.75; z = (231.5 - 0.5) / sqrt(2363.75).
  std::vector<double> d;
  for (int k = 1; k <= 30; ++k) d.push_back(k == 1 ? -1.0 : k);
  const double z = 231.0 / std::sqrt(2363.75);
  EXPECT_NEAR(wilcoxon_signed_rank_p(d), std::erfc(z / std::sqrt(2.0)), 1e-15);
}

TEST(StudyStatistics, PairedComparisonWinRateCountsTiesHalf) {
  const std::vector<double> a{1, 2, 3, 4, 5};
  const std::vector<double> b{2, 2, 1, 5, 9};
  // a < b at 0, 3, 4; tie at 1; a > b at 2: (3 + 0.5) / 5.
  const PairedComparison c = compare_paired(a, b, 500, 7);
  EXPECT_EQ(c.n, 5u);
  EXPECT_DOUBLE_EQ(c.win_rate, 0.7);
  // Differences -1, 0, 2, -1, -4: median -1.
  EXPECT_DOUBLE_EQ(c.median_difference, -1.0);
  EXPECT_LE(c.median_difference_ci.low, c.median_difference);
  EXPECT_GE(c.median_difference_ci.high, c.median_difference);
  EXPECT_GE(c.median_difference_ci.low, -4.0);
  EXPECT_LE(c.median_difference_ci.high, 2.0);
  EXPECT_THROW(compare_paired(a, std::vector<double>{1.0}, 10, 1), std::invalid_argument);
}

TEST(StudyStatistics, BootstrapIsSeededAndMatchesNormalTheory) {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> normal(10.0, 2.0);
  std::vector<double> x(400);
  for (double& v : x) v = normal(rng);
  const Interval ci = bootstrap_mean_ci(x, 2000, 5);
  const Interval again = bootstrap_mean_ci(x, 2000, 5);
  EXPECT_EQ(ci.low, again.low);
  EXPECT_EQ(ci.high, again.high);
  const Interval other = bootstrap_mean_ci(x, 2000, 6);
  EXPECT_NE(ci.low, other.low);
  // The percentile bootstrap of a mean is close to mean +- 1.96 s / sqrt(n) for n = 400.
  const double half = 1.96 * sample_std(x) / std::sqrt(400.0);
  EXPECT_NEAR(ci.low, mean(x) - half, 0.15 * half);
  EXPECT_NEAR(ci.high, mean(x) + half, 0.15 * half);
  // The median's bootstrap CI: close to median +- 1.96 sqrt(pi/2) s / sqrt(n) for normal data.
  const Interval mci = bootstrap_median_ci(x, 2000, 5);
  const double mhalf = 1.96 * std::sqrt(M_PI / 2) * sample_std(x) / std::sqrt(400.0);
  EXPECT_NEAR(mci.high - mci.low, 2 * mhalf, 0.25 * mhalf);
  EXPECT_LT(mci.low, median(x));
  EXPECT_GT(mci.high, median(x));
  // Small samples by hand: every resample of {1, 2} has median 1, 1.5 or 2, so the CI lies
  // in [1, 2] and, with 1000 resamples, reaches both ends (each has probability 1/4).
  const Interval two = bootstrap_median_ci(std::vector<double>{2, 1}, 1000, 9);
  EXPECT_EQ(two.low, 1.0);
  EXPECT_EQ(two.high, 2.0);
  // Constant data: a zero-width interval at the constant.
  const Interval flat = bootstrap_mean_ci(std::vector<double>(20, 3.5), 100, 1);
  EXPECT_EQ(flat.low, 3.5);
  EXPECT_EQ(flat.high, 3.5);
  // Bounded by the data for any data.
  const Interval table = bootstrap_mean_ci(kTable, 1000, 3);
  EXPECT_GE(table.low, 0.4);
  EXPECT_LE(table.high, 5.9);
  EXPECT_LT(table.low, mean(kTable));
  EXPECT_GT(table.high, mean(kTable));
}

}  // namespace
}  // namespace uuvtrack
