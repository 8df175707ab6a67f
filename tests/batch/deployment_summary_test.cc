// SummarizeDeployment on known inputs: the field-wise mean and maximum over the runs, every
// status included, and zeros for no run.
#include "src/batch/deployment_summary.h"

#include <gtest/gtest.h>

#include <vector>

namespace adrc {
namespace {

RunResult WithDeployment(double scale, RunStatus status) {
  RunResult r;
  r.status = status;
  DeploymentMetrics& d = r.metrics.deployment;
  for (std::size_t i = 0; i < 4; ++i) {
    const double base = scale * static_cast<double>(i + 1);
    d.actuator[i] = {0.1 * base, 2 * base, base, 0.5 * base, 0.25 * base, 10 * base};
  }
  d.longest_saturation = 0.01 * scale;
  d.heading_excursion = 0.2 * scale;
  d.peak_heading_rate = 3 * scale;
  return r;
}

TEST(DeploymentSummary, IsTheFieldWiseMeanAndMaximumOverEveryRun) {
  const std::vector<RunResult> runs = {WithDeployment(1, RunStatus::kCompleted),
                                       WithDeployment(3, RunStatus::kFailed),
                                       WithDeployment(2, RunStatus::kDiverged)};
  const DeploymentSummary s = SummarizeDeployment(runs);
  for (std::size_t i = 0; i < 4; ++i) {
    const double k = static_cast<double>(i + 1);
    EXPECT_DOUBLE_EQ(s.mean.actuator[i].peak_applied, 2 * k);  // (1 + 3 + 2) / 3 · k
    EXPECT_DOUBLE_EQ(s.worst.actuator[i].peak_applied, 3 * k);
    EXPECT_DOUBLE_EQ(s.mean.actuator[i].saturation_fraction, 0.2 * k);
    EXPECT_DOUBLE_EQ(s.worst.actuator[i].total_variation, 30 * k);
    EXPECT_DOUBLE_EQ(s.mean.actuator[i].peak_applied_after_start, k);
    EXPECT_DOUBLE_EQ(s.worst.actuator[i].rms_applied, 0.75 * k);
    EXPECT_DOUBLE_EQ(s.worst.actuator[i].peak_demanded, 6 * k);
  }
  EXPECT_DOUBLE_EQ(s.mean.heading_excursion, 0.4);
  EXPECT_DOUBLE_EQ(s.worst.heading_excursion, 0.6);
  EXPECT_DOUBLE_EQ(s.worst.peak_heading_rate, 9);
  EXPECT_DOUBLE_EQ(s.mean.longest_saturation, 0.02);
}

TEST(DeploymentSummary, IsZeroForNoRun) {
  const DeploymentSummary s = SummarizeDeployment({});
  EXPECT_EQ(s.mean.actuator[3].peak_applied, 0.0);
  EXPECT_EQ(s.worst.heading_excursion, 0.0);
}

}  // namespace
}  // namespace adrc
