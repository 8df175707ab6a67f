#pragma once
// Paired comparison of the deployment metrics of several controllers on the same runs: the
// three scalars an engineer checks before deploying, each a reduction over the four drives
// [τ_l, τ_r, τ1, τ2] of the run's deployment metrics (src/sim/deployment_metrics.h), the
// largest over the drives as for the tuner's constraints (a figure of one drive's spec sheet):
//   peak_after_start  max over drives of the peak |τ_applied| for t ≥ t_s        [N·m]
//   total_variation   max over drives of ∫|τ̇_applied| dt (noise amplification)  [N·m]
//   saturation        max over drives of the fraction of steps at the limit       [-]
// The pairing follows the ITAE comparison (src/batch/run_statistics.h, ComparePaired): per run
// the value of a completed run, +inf for a run that diverged or failed (it loses), NaN for a
// run that did not finish (left out). Differences candidate − reference over the runs both
// completed, with a 95 % bootstrap interval; the win fraction over the runs both finished.

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "src/batch/run_statistics.h"
#include "src/sim/closed_loop_simulator.h"

namespace adrc {

enum class PairedDeploymentMetric { kPeakAfterStart, kTotalVariation, kSaturation };
inline constexpr int kPairedDeploymentMetrics = 3;
inline constexpr std::array<std::string_view, kPairedDeploymentMetrics>
    kPairedDeploymentMetricNames = {"peak_after_start", "total_variation", "saturation"};

/// The metric's value for one run (the reduction over the drives in the header comment).
double PairedDeploymentValue(const DeploymentMetrics& deployment, PairedDeploymentMetric metric);

/// Per run the value ComparePaired takes: the metric of a completed run, +inf for a diverged or
/// failed one, NaN for one that did not finish.
std::vector<double> PairedDeploymentValues(const std::vector<RunResult>& runs, std::size_t n,
                                           PairedDeploymentMetric metric);

/// Per metric, its statistics over the completed runs of `runs` (the first n).
std::array<SummaryStatistics, kPairedDeploymentMetrics> SummarizeDeploymentScalars(
    const std::vector<RunResult>& runs, std::size_t n);

/// results[c][i]: controller c on run i (n runs). Per controller, per metric, the comparison
/// with controller `reference` (the reference against itself too). `key` seeds the bootstrap
/// streams (distinct per controller and metric).
std::vector<std::array<PairedComparison, kPairedDeploymentMetrics>> CompareDeploymentPaired(
    const std::vector<std::vector<RunResult>>& results, std::size_t n, std::size_t reference,
    std::uint64_t key, int resamples);

}  // namespace adrc
