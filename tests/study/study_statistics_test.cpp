// The study statistics against hand computations and against numpy 1.24 / scipy 1.10.1 on
// small known tables (the reference values were computed once with those libraries; the
// Python lines are quoted beside each value).

#include "uuvtrack/study/study_statistics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <limits>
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

TEST(StudyStatistics, WilcoxonAgainstScipyAndEnumeration) {
  // scipy.stats.wilcoxon(a, b, method='exact') -> pvalue=0.0390625 (n = 9, no ties).
  const std::vector<double> a{1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const std::vector<double> b{0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  std::vector<double> d(a.size());
  for (size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  EXPECT_NEAR(wilcoxon_signed_rank_p(d), 0.0390625, 1e-15);
  EXPECT_NEAR(compare_paired(a, b, 200, 1).wilcoxon.p, 0.0390625, 1e-15);
  EXPECT_EQ(compare_paired(a, b, 200, 1).wilcoxon.method, WilcoxonMethod::Exact);

  // Ties and zeros up to 50 non-zero differences: exact, by counting the sign patterns of the
  // midranks. The references: an independent enumeration in Python (integer counts over
  // 2 x midranks, numpy/scipy rankdata), not scipy 1.10's wilcoxon, which switches to the
  // normal approximation when there are zeros.
  const std::vector<double> tied{1.5, -0.5, 2.0, 3.5, -1.0, 0.0, 2.5, 4.0, -3.0, 1.0, 0.5, 6.0};
  EXPECT_NEAR(wilcoxon_signed_rank_p(tied), 0.0791015625, 1e-15);
  const std::vector<double> many{2.3,  -2.3, 0.7, -0.3, -0.2, 0.1,  -1.7, 0.1, -0.6, 3.6,
                                 0.5,  -0.1, 0.0, -0.4, -0.8, -0.1, 0.8,  0.1, 1.3,  0.1,
                                 0.3,  1.8,  0.8, -0.2, 0.1,  0.8,  2.2,  0.0, 0.1,  1.3,
                                 -0.6, 0.0,  1.2, 0.9,  0.4,  1.0,  -2.5, 1.3, -0.7, -1.4};
  const WilcoxonTest t = wilcoxon_signed_rank(many);
  EXPECT_NEAR(t.p, 0.15837575572368223, 1e-14);
  EXPECT_EQ(t.zeros, 3u);
  EXPECT_EQ(t.nonzero, 37u);
  std::vector<double> shifted;  // |d| tie in mirrored pairs
  for (int k = 1; k <= 30; ++k) shifted.push_back(k - 10.5);
  EXPECT_NEAR(wilcoxon_signed_rank_p(shifted), 0.007468201220035553, 1e-14);

  // Above 50: the normal approximation with tie and continuity correction, as
  // scipy.stats.wilcoxon(d, zero_method='wilcox', correction=True, method='approx')
  // -> 0.2511214097048141 (70 values, 4 of them zero, one -0.0).
  const std::vector<double> seventy{
      -0.5, -1.0, 0.1,  0.7,  1.4,  0.4,  -0.3, -0.5, 1.0,  1.9,  0.6, -0.9, -0.7, 1.9,
      0.5,  -1.4, 0.2,  -0.9, -0.3, -0.2, -0.4, 0.9,  0.2,  -0.3, 0.7, 1.1,  -1.3, 0.0,
      -0.7, 0.1,  -1.0, 0.3,  0.3,  -0.0, -0.7, -0.1, -0.8, -1.1, 0.5, -0.8, 1.5,  1.0,
      -1.7, 0.6,  -0.8, 0.3,  0.3,  -1.7, 0.1,  0.0,  1.3,  -0.9, 1.0, -0.8, -0.0, -0.5,
      1.7,  0.9,  2.7,  0.9,  1.1,  1.1,  -0.3, 0.2,  1.7,  -0.1, 0.5, 0.3,  0.9,  -0.1};
  const WilcoxonTest big = wilcoxon_signed_rank(seventy);
  EXPECT_EQ(big.method, WilcoxonMethod::Normal);
  EXPECT_EQ(big.zeros, 4u);
  EXPECT_NEAR(big.p, 0.2511214097048141, 1e-12);
}

TEST(StudyStatistics, WilcoxonExactWithTiesByHand) {
  // |d| = 1, 2, 2: midranks 1, 2.5, 2.5, all positive: W+ = 6 is the largest of 8 equally
  // likely sums, so p = 2/8. The normal approximation would say 0.1736 (scipy's 'approx').
  EXPECT_DOUBLE_EQ(wilcoxon_signed_rank_p(std::vector<double>{2, 2, 1}), 0.25);
  // Four tied positives and two zeros: midranks 2.5, W+ = 10 of 16 patterns: p = 2/16.
  const WilcoxonTest t = wilcoxon_signed_rank(std::vector<double>{0, 1, 1, 0, 1, 1});
  EXPECT_DOUBLE_EQ(t.p, 0.125);
  EXPECT_EQ(t.zeros, 2u);
  EXPECT_EQ(t.method, WilcoxonMethod::Exact);
  EXPECT_DOUBLE_EQ(t.rank_biserial, 1.0);
  // [1, 1, -1]: W+ = 4 of sums 0, 2, 4, 6 (counts 1, 3, 3, 1): 2 min(7/8, 4/8) -> 1.
  EXPECT_DOUBLE_EQ(wilcoxon_signed_rank_p(std::vector<double>{1, 1, -1}), 1.0);
  // Rank-biserial of [1, -2, 3, 4]: W+ = 8, W- = 2: (8 - 2) / 10.
  EXPECT_DOUBLE_EQ(wilcoxon_signed_rank(std::vector<double>{1, -2, 3, 4}).rank_biserial, 0.6);
  // Nothing to rank: p = 1, method none, no effect.
  const WilcoxonTest none = wilcoxon_signed_rank(std::vector<double>{0, 0});
  EXPECT_EQ(none.method, WilcoxonMethod::None);
  EXPECT_EQ(none.p, 1.0);
  EXPECT_EQ(none.rank_biserial, 0.0);
}

TEST(StudyStatistics, WilcoxonNormalApproximationByHand) {
  // n = 60 distinct |d| = 1..60, positive except rank 1: W+ = 1830 - 1 = 1829, mean 915,
  // var = 60 61 121 / 24 = 18452.5; z = (914 - 0.5) / sqrt(18452.5).
  std::vector<double> d;
  for (int k = 1; k <= 60; ++k) d.push_back(k == 1 ? -1.0 : k);
  const double z = 913.5 / std::sqrt(18452.5);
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
  EXPECT_LE(c.median_difference_ci.ci.low, c.median_difference);
  EXPECT_GE(c.median_difference_ci.ci.high, c.median_difference);
  EXPECT_GE(c.median_difference_ci.ci.low, -4.0);
  EXPECT_LE(c.median_difference_ci.ci.high, 2.0);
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

TEST(StudyStatistics, ClopperPearsonIntervals) {
  // k = 0: the upper end solves (1 - p)^n = 0.025; k = n: the lower end solves p^n = 0.025.
  const Interval none = clopper_pearson_interval(0, 10);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, 1 - std::pow(0.025, 0.1), 1e-12);
  const Interval all = clopper_pearson_interval(8, 8);
  EXPECT_NEAR(all.low, std::pow(0.025, 1.0 / 8), 1e-12);
  EXPECT_EQ(all.high, 1.0);
  // scipy.stats.beta.ppf(0.025, 5, 6), beta.ppf(0.975, 6, 5); and for 3 of 10000.
  const Interval half = clopper_pearson_interval(5, 10);
  EXPECT_NEAR(half.low, 0.18708602844739855, 1e-12);
  EXPECT_NEAR(half.high, 0.8129139715526015, 1e-12);
  const Interval rare = clopper_pearson_interval(3, 10000);
  // (lgamma at n = 10^4 costs some digits: 1e-9 relative.)
  EXPECT_NEAR(rare.low, 6.187148574838713e-05, 1e-9 * 6.2e-5);
  EXPECT_NEAR(rare.high, 0.0008764745225140007, 1e-9 * 8.8e-4);
  EXPECT_TRUE(std::isnan(clopper_pearson_interval(0, 0).low));
}

TEST(StudyStatistics, StudentQuantileAgainstFortyDigitValues) {
  // Closed forms where there are some: 1 dof is Cauchy's, t = tan(0.475 pi); 2 dof,
  // t = sqrt(2 p^2 / (1 - p^2)) with p = 0.95. Ours holds them to 1e-14.
  EXPECT_NEAR(student_t_975(1), std::tan(0.475 * std::numbers::pi), 1e-14 * 12.7);
  EXPECT_NEAR(student_t_975(2), std::sqrt(2 * 0.95 * 0.95 / (1 - 0.95 * 0.95)), 1e-14 * 4.3);
  // The quantile to 40 digits (mpmath: the root of 1 - betainc(nu/2, 1/2, 0, nu/(nu+t^2)) =
  // 0.95): the exact series up to 200, the expansion above. scipy 1.10's t.ppf is off by up to
  // 4e-10 relative here (2.5705818366147395 at 5 dof), so it cannot serve at this tolerance.
  const std::pair<size_t, double> table[] = {
      {3, 3.1824463052837095927},  {4, 2.7764451051977943578},   {5, 2.5705818356363155147},
      {10, 2.2281388519862747484}, {30, 2.04227245630123831},    {199, 1.9719565442517538344},
      {200, 1.9718962236339093822}, {201, 1.9718365067798592651}, {1000, 1.962339080826408485},
      {1000000, 1.9599663568141070353}};
  // The series is within 1e-15; the expansion within 1.2e-12 (at 201 dof, its worst).
  for (const auto& [dof, t] : table) EXPECT_NEAR(student_t_975(dof), t, 2e-12 * t) << dof;
  EXPECT_TRUE(std::isnan(student_t_975(0)));
}

TEST(StudyStatistics, RunsForFivePercentOfTheMean) {
  // Mean 10, std 2: the normal formula says ceil((1.96 x 2 / 0.5)^2) = 62; with t, 62 and 63
  // runs still give a half-width above 0.5 (t(61) 2 / sqrt(62) = 0.508), 64 do not.
  EXPECT_EQ(runs_for_relative_precision(10, 2, 30), 64);
  EXPECT_EQ(runs_for_relative_precision(-10, 2, 30), 64);  // |mean|
  // std = mean: normal 1537, t 1540 (scipy: the first n with t.ppf(.975, n-1)/sqrt(n) <= 0.05).
  EXPECT_EQ(runs_for_relative_precision(1, 1, 5), 1540);
  EXPECT_EQ(runs_for_relative_precision(3, 1, 5), 174);
  EXPECT_EQ(runs_for_relative_precision(3, 0, 5), 2);  // no spread: two runs show it
  EXPECT_TRUE(std::isnan(runs_for_relative_precision(0, 1, 5)));  // no relative precision at 0
  EXPECT_TRUE(std::isnan(runs_for_relative_precision(3, 0, 1)));  // one run: no std
  // A mean near 0 asks for ever more runs: 1e-6 in std units, about 1.5e15 runs.
  EXPECT_GT(runs_for_relative_precision(1e-6, 1, 5), 1e15);
  const std::vector<double> x{3.1, 0.4, 2.2, 5.9, 1.7, 2.2, 4.8, 0.9};
  const Summary s = summarize(x, 200, 1);
  EXPECT_EQ(s.runs_for_5pct, runs_for_relative_precision(s.mean, s.std, 8));
}

TEST(StudyStatistics, WilsonIntervals) {
  // Share 0 of n: [0, z^2 / (n + z^2)]; share 1: the mirror image.
  const double z2 = kZ975 * kZ975;
  const Interval zero = wilson_interval(0.0, 8);
  EXPECT_EQ(zero.low, 0.0);
  EXPECT_NEAR(zero.high, z2 / (8 + z2), 1e-15);
  const Interval one = wilson_interval(1.0, 8);
  EXPECT_NEAR(one.low, 8 / (8 + z2), 1e-15);
  EXPECT_EQ(one.high, 1.0);
  // Share 1/2: symmetric about 1/2 with half-width z sqrt(1/(4n) + z^2/(4n^2)) / (1 + z^2/n).
  const Interval mid = wilson_interval(0.5, 100);
  const double half = kZ975 * std::sqrt(0.25 / 100 + z2 / 40000) / (1 + z2 / 100);
  EXPECT_NEAR(mid.low, 0.5 - half, 1e-15);
  EXPECT_NEAR(mid.high, 0.5 + half, 1e-15);
}

TEST(StudyStatistics, McNemarAndHolm) {
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(0, 8), 2.0 / 256);       // 2 x (1/2)^8
  EXPECT_NEAR(mcnemar_exact_p(1, 4), 2.0 * 6 / 32, 1e-15);  // 2 x (1 + 5) / 32
  EXPECT_EQ(mcnemar_exact_p(3, 3), 1.0);
  EXPECT_EQ(mcnemar_exact_p(0, 0), 1.0);
  // Sorted 0.005, 0.01, 0.03, 0.04 -> 4 x, 3 x, 2 x, 1 x: 0.02, 0.03, 0.06, max(0.04, 0.06).
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> holm = holm_adjust(std::vector<double>{0.01, 0.04, nan, 0.03, 0.005});
  EXPECT_NEAR(holm[0], 0.03, 1e-15);
  EXPECT_NEAR(holm[1], 0.06, 1e-15);
  EXPECT_TRUE(std::isnan(holm[2]));
  EXPECT_NEAR(holm[3], 0.06, 1e-15);
  EXPECT_NEAR(holm[4], 0.02, 1e-15);
  EXPECT_EQ(holm_adjust(std::vector<double>{0.6, 0.9})[0], 1.0);  // capped at 1
}

TEST(StudyStatistics, HodgesLehmannByHandAndBruteForce) {
  // [1, 2, 3]: Walsh averages 1, 1.5, 2, 2, 2.5, 3: median 2; n = 3 has no 95 % CI.
  const HodgesLehmann three = hodges_lehmann(std::vector<double>{3, 1, 2});
  EXPECT_DOUBLE_EQ(three.estimate, 2.0);
  EXPECT_TRUE(std::isnan(three.ci.low));
  // 1..6: symmetric about 3.5; P(W+ <= 0) = 1/64 <= 0.025 < P(W+ <= 1) = 2/64, so C = 1: the
  // CI is the smallest and largest Walsh average.
  const HodgesLehmann six = hodges_lehmann(std::vector<double>{1, 2, 3, 4, 5, 6});
  EXPECT_DOUBLE_EQ(six.estimate, 3.5);
  EXPECT_EQ(six.ci.low, 1.0);
  EXPECT_EQ(six.ci.high, 6.0);
  // Every order statistic of the Walsh averages against sorting them all.
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal(0.3, 1.0);
  std::vector<double> d(37);
  for (double& v : d) v = std::round(normal(rng) * 10) / 10;  // ties on purpose
  std::sort(d.begin(), d.end());
  std::vector<double> walsh;
  for (size_t i = 0; i < d.size(); ++i)
    for (size_t j = i; j < d.size(); ++j) walsh.push_back((d[i] + d[j]) * 0.5);
  std::sort(walsh.begin(), walsh.end());
  for (size_t k = 1; k <= walsh.size(); ++k)
    ASSERT_EQ(walsh_order_statistic(d, k), walsh[k - 1] + 0.0) << k;
}

TEST(StudyStatistics, AlwaysDivergedLosesEveryRun) {
  // A diverges on every run (+inf), B never: B wins 100 %, the signed-rank test sees n equal
  // midranks all positive: p = 2 / 2^n exactly.
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> a(10, inf);
  const std::vector<double> b{1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const AllRunsComparison c = compare_all_runs(a, b);
  EXPECT_EQ(c.n, 10u);
  EXPECT_EQ(c.a_only_diverged, 10u);
  EXPECT_EQ(c.win_rate, 0.0);
  EXPECT_DOUBLE_EQ(c.wilcoxon.p, 2.0 / 1024);
  EXPECT_EQ(c.wilcoxon.rank_biserial, 1.0);
  EXPECT_EQ(compare_all_runs(b, a).win_rate, 1.0);
  // Two divergences tie: half a win, a zero difference.
  const AllRunsComparison both =
      compare_all_runs(std::vector<double>{inf, 1}, std::vector<double>{inf, 2});
  EXPECT_EQ(both.both_diverged, 1u);
  EXPECT_DOUBLE_EQ(both.win_rate, 0.75);
  EXPECT_EQ(both.wilcoxon.zeros, 1u);
}

TEST(StudyStatistics, OneResampleSetForMeanMedianAndP95) {
  std::mt19937_64 rng(42);
  std::lognormal_distribution<double> lognormal(0.0, 0.5);
  std::vector<double> x(300);
  for (double& v : x) v = lognormal(rng);
  const Summary s = summarize(x, 1000, 5);
  // The median's CI is the one bootstrap_median gives on the same stream.
  const BootstrapInterval m = bootstrap_median(x, 1000, 5);
  EXPECT_EQ(s.median_ci.ci.low, m.ci.low);
  EXPECT_EQ(s.median_ci.ci.high, m.ci.high);
  EXPECT_EQ(s.mean_ci.ci.low, bootstrap_mean_ci(x, 1000, 5).low);
  EXPECT_LT(s.p95_ci.ci.low, s.p95);
  EXPECT_GT(s.p95_ci.ci.high, s.p95);
  // The Monte Carlo error estimate against the endpoints' actual spread over 60 seeds.
  std::vector<double> lows, estimates;
  for (std::uint64_t seed = 100; seed < 160; ++seed) {
    const Summary again = summarize(x, 1000, seed);
    lows.push_back(again.p95_ci.ci.low);
    estimates.push_back(again.p95_ci.mc_se.low);
  }
  EXPECT_NEAR(mean(estimates), sample_std(lows), 0.35 * sample_std(lows));
  // Constant data: no Monte Carlo error.
  EXPECT_EQ(summarize(std::vector<double>(30, 2.0), 500, 1).p95_ci.mc_se.high, 0.0);
}

}  // namespace
}  // namespace uuvtrack
