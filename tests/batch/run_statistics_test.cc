// Statistics against hand-computed values: type-7 percentiles, CVaR with a fractional
// boundary, the bootstrap (deterministic, covering the mean, of the expected width), Spearman
// with ties, and the paired comparison's treatment of diverged and unfinished runs.
#include "src/batch/run_statistics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "src/batch/plant_perturbation.h"
#include "src/sim/counter_random.h"

namespace adrc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(RunStatistics, PercentilesInterpolateLinearlyBetweenOrderStatistics) {
  const std::vector<double> x = {1, 2, 3, 4, 5};
  EXPECT_DOUBLE_EQ(PercentileOfSorted(x, 0), 1.0);
  EXPECT_DOUBLE_EQ(PercentileOfSorted(x, 5), 1.2);  // h = 0.2
  EXPECT_DOUBLE_EQ(PercentileOfSorted(x, 50), 3.0);
  EXPECT_DOUBLE_EQ(PercentileOfSorted(x, 95), 4.8);  // h = 3.8
  EXPECT_DOUBLE_EQ(PercentileOfSorted(x, 99), 4.96);
  EXPECT_DOUBLE_EQ(PercentileOfSorted(x, 100), 5.0);
  const std::vector<double> one = {7};
  EXPECT_DOUBLE_EQ(PercentileOfSorted(one, 95), 7.0);
  EXPECT_TRUE(std::isnan(PercentileOfSorted({}, 50)));
  // numpy.percentile([10, 20, 40, 80], 30): h = 0.9 → 10 + 0.9 · 10 = 19.
  const std::vector<double> y = {10, 20, 40, 80};
  EXPECT_DOUBLE_EQ(PercentileOfSorted(y, 30), 19.0);
  EXPECT_DOUBLE_EQ(PercentileOfSorted(y, 75), 50.0);  // h = 2.25 → 40 + 0.25·40
}

TEST(RunStatistics, CvarIsTheMeanOfTheWorstTailWithAFractionalBoundary) {
  std::vector<double> x(100);
  for (int i = 0; i < 100; ++i) x[static_cast<std::size_t>(i)] = i + 1;
  EXPECT_DOUBLE_EQ(CvarOfSorted(x, 0.95), (96 + 97 + 98 + 99 + 100) / 5.0);
  std::vector<double> y(30);
  for (int i = 0; i < 30; ++i) y[static_cast<std::size_t>(i)] = i + 1;
  // m = 1.5: the largest fully, the next with weight 0.5.
  EXPECT_DOUBLE_EQ(CvarOfSorted(y, 0.95), (30 + 0.5 * 29) / 1.5);
  const std::vector<double> small = {1, 2, 3};
  EXPECT_DOUBLE_EQ(CvarOfSorted(small, 0.95), 3.0);  // m < 1: the maximum
  std::vector<double> z(500);
  for (int i = 0; i < 500; ++i) z[static_cast<std::size_t>(i)] = i;
  double top = 0;
  for (int i = 475; i < 500; ++i) top += i;
  EXPECT_DOUBLE_EQ(CvarOfSorted(z, 0.95), top / 25.0);
  EXPECT_DOUBLE_EQ(CvarOfSorted(small, 0.0), 2.0);  // the mean
}

TEST(RunStatistics, SummarizeMatchesTheDefinitions) {
  const std::vector<double> x = {4, 1, 3, 2, 5};
  const SummaryStatistics s = Summarize(x);
  EXPECT_EQ(s.n, 5);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(2.5));
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.p5, 1.2);
  EXPECT_DOUBLE_EQ(s.p95, 4.8);
  EXPECT_DOUBLE_EQ(s.max, 5.0);
  EXPECT_DOUBLE_EQ(s.cvar95, 5.0);
  const SummaryStatistics e = Summarize({});
  EXPECT_EQ(e.n, 0);
  EXPECT_TRUE(std::isnan(e.mean));
  EXPECT_EQ(Summarize(std::vector<double>{2.0}).std, 0.0);
}

TEST(RunStatistics, BootstrapIsDeterministicAndHasTheExpectedWidth) {
  std::vector<double> x(400);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = 3.0 + 2.0 * NormalQuantile(CounterUniform(99, i) * 0.999 + 0.0005);
  }
  const ConfidenceInterval a = BootstrapMeanCi(x, 5);
  const ConfidenceInterval b = BootstrapMeanCi(x, 5);
  EXPECT_EQ(a.low, b.low);
  EXPECT_EQ(a.high, b.high);
  const double m = Mean(x), se = SampleStd(x) / std::sqrt(400.0);
  EXPECT_LT(a.low, m);
  EXPECT_GT(a.high, m);
  EXPECT_NEAR(a.high - a.low, 2 * 1.96 * se, 0.15 * 2 * 1.96 * se);
  const ConfidenceInterval c = BootstrapMeanCi(x, 6);
  EXPECT_NE(a.low, c.low);  // another key, another (equally valid) interval
  const std::vector<double> constant(10, 2.5);
  const ConfidenceInterval k = BootstrapMeanCi(constant, 1);
  EXPECT_DOUBLE_EQ(k.low, 2.5);
  EXPECT_DOUBLE_EQ(k.high, 2.5);
}

TEST(RunStatistics, SpearmanUsesAverageRanks) {
  const std::vector<double> x = {1, 2, 3, 4, 5}, up = {2, 4, 8, 16, 100}, down = {5, 4, 3, 2, 1};
  EXPECT_DOUBLE_EQ(SpearmanCorrelation(x, up), 1.0);
  EXPECT_DOUBLE_EQ(SpearmanCorrelation(x, down), -1.0);
  const std::vector<double> ties = {1, 2, 2, 3};
  EXPECT_EQ(AverageRanks(ties), (std::vector<double>{1, 2.5, 2.5, 4}));
  // x = [1,2,3,4], y = [1,3,2,4]: ρ = 1 − 6·2/(4·15) = 0.8.
  EXPECT_NEAR(SpearmanCorrelation(std::vector<double>{1, 2, 3, 4}, std::vector<double>{1, 3, 2, 4}),
              0.8, 1e-15);
  EXPECT_TRUE(std::isnan(SpearmanCorrelation(x, std::vector<double>(5, 1.0))));
  EXPECT_TRUE(
      std::isnan(SpearmanCorrelation(std::vector<double>{1, 2}, std::vector<double>{1, 2})));
}

TEST(RunStatistics, PairedComparisonCountsDivergedAsLossesAndSkipsUnfinishedRuns) {
  const std::vector<double> cand = {1.0, 2.0, 3.0, kInf, 1.0, kNaN, kInf};
  const std::vector<double> ref = {2.0, 2.0, 1.0, 1.0, kInf, 1.0, kInf};
  const PairedComparison p = ComparePaired(cand, ref, 1, 500);
  EXPECT_EQ(p.n_decided, 6);  // run 5 did not finish for the candidate
  EXPECT_EQ(p.wins, 2);       // run 0, and run 4 (reference diverged)
  EXPECT_EQ(p.losses, 2);     // run 2, run 3 (candidate diverged)
  EXPECT_EQ(p.ties, 2);       // run 1, run 6 (both diverged)
  EXPECT_DOUBLE_EQ(p.win_fraction, 3.0 / 6.0);
  EXPECT_EQ(p.n_pairs, 3);  // runs 0, 1, 2 completed by both
  EXPECT_DOUBLE_EQ(p.mean_difference, (-1.0 + 0.0 + 2.0) / 3.0);
  EXPECT_DOUBLE_EQ(p.relative_difference, (1.0 / 3.0) / (5.0 / 3.0));
  EXPECT_LE(p.ci.low, p.mean_difference);
  EXPECT_GE(p.ci.high, p.mean_difference);
}

}  // namespace
}  // namespace adrc
