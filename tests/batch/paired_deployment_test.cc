// The paired deployment comparison: each scalar is the stated reduction over the four drives;
// a diverged or failed run loses and an interrupted one is left out; the differences and wins
// are those of the runs given, and the reference compares equal with itself. The robustness
// analysis carries the comparison for every controller.
#include "src/batch/paired_deployment.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/batch/robustness_analysis.h"

namespace adrc {
namespace {

RunResult Completed(double peak, double tv, double saturation) {
  RunResult r;
  r.status = RunStatus::kCompleted;
  for (int i = 0; i < 4; ++i) {
    ActuatorMetrics& a = r.metrics.deployment.actuator[static_cast<std::size_t>(i)];
    a.peak_applied_after_start = peak * (i + 1) / 4.0;  // the largest is drive 4: peak
    a.total_variation = i == 2 ? tv : tv / 4.0;         // the largest is drive 3: tv
    a.saturation_fraction = i == 1 ? saturation : 0.0;  // only drive 2 saturates
  }
  return r;
}

RunResult Stopped(RunStatus status) {
  RunResult r = Completed(1.0, 1.0, 0.0);
  r.status = status;
  return r;
}

TEST(PairedDeployment, EachScalarIsItsReductionOverTheDrives) {
  const DeploymentMetrics d = Completed(8.0, 400.0, 0.25).metrics.deployment;
  EXPECT_DOUBLE_EQ(PairedDeploymentValue(d, PairedDeploymentMetric::kPeakAfterStart), 8.0);
  EXPECT_DOUBLE_EQ(PairedDeploymentValue(d, PairedDeploymentMetric::kTotalVariation), 400.0);
  EXPECT_DOUBLE_EQ(PairedDeploymentValue(d, PairedDeploymentMetric::kSaturation), 0.25);
}

TEST(PairedDeployment, ADivergedOrFailedRunLosesAndAnInterruptedOneIsLeftOut) {
  const std::vector<RunResult> runs = {Completed(2, 10, 0), Stopped(RunStatus::kDiverged),
                                       Stopped(RunStatus::kFailed),
                                       Stopped(RunStatus::kInterrupted)};
  const std::vector<double> v =
      PairedDeploymentValues(runs, runs.size(), PairedDeploymentMetric::kTotalVariation);
  EXPECT_DOUBLE_EQ(v[0], 10.0);
  EXPECT_TRUE(std::isinf(v[1]) && v[1] > 0);
  EXPECT_TRUE(std::isinf(v[2]) && v[2] > 0);
  EXPECT_TRUE(std::isnan(v[3]));
  const auto stats = SummarizeDeploymentScalars(runs, runs.size());
  EXPECT_EQ(stats[1].n, 1);  // only the completed run is summarized
  EXPECT_DOUBLE_EQ(stats[1].mean, 10.0);
}

TEST(PairedDeployment, DifferencesAndWinsAreThoseOfTheRunsGiven) {
  // Reference: peaks 5, 6, 7, 8; candidate: 4, 6.5, 6, diverged.
  const std::vector<std::vector<RunResult>> results = {
      {Completed(5, 1, 0), Completed(6, 1, 0), Completed(7, 1, 0), Completed(8, 1, 0)},
      {Completed(4, 1, 0), Completed(6.5, 1, 0), Completed(6, 1, 0),
       Stopped(RunStatus::kDiverged)}};
  const auto cmp = CompareDeploymentPaired(results, 4, 0, 7, 500);
  const PairedComparison& peak = cmp[1][0];
  EXPECT_EQ(peak.n_pairs, 3);
  EXPECT_DOUBLE_EQ(peak.mean_difference, (-1.0 + 0.5 - 1.0) / 3.0);
  EXPECT_LE(peak.ci.low, peak.mean_difference);
  EXPECT_GE(peak.ci.high, peak.mean_difference);
  EXPECT_EQ(peak.n_decided, 4);
  EXPECT_EQ(peak.wins, 2);
  EXPECT_EQ(peak.losses, 2);  // 6.5 > 6, and the diverged run
  const PairedComparison& self = cmp[0][0];
  EXPECT_EQ(self.mean_difference, 0.0);
  EXPECT_EQ(self.ties, 4);
  // Total variation: all equal on the completed pairs; the diverged run still loses.
  EXPECT_EQ(cmp[1][1].mean_difference, 0.0);
  EXPECT_EQ(cmp[1][1].losses, 1);
}

TEST(PairedDeployment, TheRobustnessAnalysisCarriesItForEveryController) {
  const std::vector<std::vector<RunResult>> results = {
      {Completed(5, 100, 0.1), Completed(6, 100, 0.2)},
      {Completed(4, 80, 0.0), Completed(5, 90, 0.0)}};
  std::vector<PerturbationSample> samples(2);
  const auto analysis = AnalyzeRobustness(results, samples, PerturbationSpec{}, {});
  ASSERT_EQ(analysis.size(), 2u);
  EXPECT_DOUBLE_EQ(analysis[1].deployment_vs_reference[0].mean_difference, -1.0);
  EXPECT_DOUBLE_EQ(analysis[1].deployment_vs_reference[1].mean_difference, -15.0);
  EXPECT_DOUBLE_EQ(analysis[1].deployment_vs_reference[2].win_fraction, 1.0);
  EXPECT_DOUBLE_EQ(analysis[0].deployment_scalars[0].mean, 5.5);
}

}  // namespace
}  // namespace adrc
