#pragma once
// Summaries of a Monte Carlo batch (several controllers on the same perturbed runs) for the
// robustness report (src/io/reports/robustness_report_json.h and robustness_report_markdown.h
// render them; docs/robustness.md documents them). All statistics are defined in
// src/batch/run_statistics.h.
//
// Which runs count where:
//   metric statistics (ITAE, IAE, RMS, max |e| per channel, control effort, peak torque, the
//   recorded deployment metrics) and sensitivities: over the COMPLETED runs of the controller
//   (a diverged or failed run's metrics cover only the time before it stopped, so they are
//   counted, not averaged);
//   paired comparison: differences over the runs both controllers completed; wins over the
//   runs both finished, a diverged or failed run losing against a completed one (both enter
//   as +inf: two runs that did not complete tie, whichever way each stopped);
//   worst runs: diverged runs first (earliest divergence first), then failed runs (earliest
//   failure first), then the largest ITAE sum.
//   Ties are broken by run position, so the result never depends on scheduling.
// Runs that did not finish (interrupted batch) are left out everywhere.

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "src/batch/paired_deployment.h"
#include "src/batch/plant_perturbation.h"
#include "src/batch/run_statistics.h"
#include "src/sim/closed_loop_simulator.h"

namespace adrc {

/// Tracking metrics summarized per channel.
enum class TrackingMetric { kItae, kIae, kRms, kMaxAbs };
inline constexpr std::array<std::string_view, 4> kTrackingMetricNames = {"itae", "iae", "rms",
                                                                         "max_abs"};
/// Channels of the report: the four task channels and their sum (max for max |e|).
inline constexpr int kReportChannels = 5;
std::string_view ReportChannelName(int channel);  ///< x_a, y_a, x_c, y_c, sum
double MetricValue(const RunMetrics& metrics, TrackingMetric metric, int channel);

/// The sampled dimensions of a spec, in sample order: the parameter names, then
/// "disturbance.amplitude" and "disturbance.hold_interval" if swept, then the scaled hardware
/// quantities and "latency".
std::vector<std::string> PerturbationDimensions(const PerturbationSpec& spec);
/// A sample's coordinates in those dimensions: the relative change δ for a parameter, the
/// amplitude [N] and the hold interval [s] for the disturbance, δ of a hardware factor, the
/// latency [s].
std::vector<double> DimensionValues(const PerturbationSpec& spec, const PerturbationSample& s);

/// The deployment metrics (src/sim/deployment_metrics.h) a study records per run (runs.json)
/// and summarizes: per actuator these fields, and the heading excursion.
inline constexpr int kRecordedActuatorFields = 3;
inline constexpr std::array<double ActuatorMetrics::*, kRecordedActuatorFields>
    kRecordedActuatorField = {&ActuatorMetrics::peak_applied_after_start,
                              &ActuatorMetrics::saturation_fraction,
                              &ActuatorMetrics::total_variation};
inline constexpr std::array<std::string_view, kRecordedActuatorFields> kRecordedActuatorFieldNames =
    {"peak_applied_after_start", "saturation_fraction", "total_variation"};

/// Statistics of the recorded deployment metrics over the completed runs.
struct DeploymentRobustness {
  /// [field of kRecordedActuatorField][actuator τ_l, τ_r, τ1, τ2]: [N·m], [-], [N·m].
  std::array<std::array<SummaryStatistics, 4>, kRecordedActuatorFields> actuator;
  SummaryStatistics heading_excursion;  ///< [rad]
};

struct WorstRun {
  std::size_t position = 0;  ///< position in the batch (= run index)
  RunStatus status = RunStatus::kCompleted;
  double itae_sum = 0.0;
  long steps = 0;
};

struct Sensitivity {
  std::string dimension;
  double spearman_itae = 0.0;  ///< ρ(dimension value, ITAE sum) over completed runs
};

struct ControllerRobustness {
  long finished = 0, completed = 0, diverged = 0, failed = 0;
  /// [channel][metric] over the completed runs.
  std::array<std::array<SummaryStatistics, 4>, kReportChannels> metrics;
  SummaryStatistics control_effort;  ///< ∫|τ|² dt [N²·m²·s]
  SummaryStatistics peak_torque;     ///< [N·m]
  DeploymentRobustness deployment;
  /// ITAE per channel against the reference controller (the reference against itself too).
  std::array<PairedComparison, kReportChannels> itae_vs_reference;
  /// The deployment scalars against the reference (src/batch/paired_deployment.h).
  std::array<PairedComparison, kPairedDeploymentMetrics> deployment_vs_reference;
  /// The same scalars summarized over the completed runs.
  std::array<SummaryStatistics, kPairedDeploymentMetrics> deployment_scalars;
  std::vector<WorstRun> worst;
  std::vector<Sensitivity> sensitivity;
};

struct RobustnessAnalysisOptions {
  std::size_t reference = 0;  ///< index of the reference controller
  int worst_runs = 5;
  int bootstrap_resamples = 2000;
  std::uint64_t bootstrap_seed = 1;  ///< keys the bootstrap streams (the batch's base seed)
};

/// results[c][i]: controller c on samples[i]. One summary per controller.
std::vector<ControllerRobustness> AnalyzeRobustness(
    const std::vector<std::vector<RunResult>>& results, std::span<const PerturbationSample> samples,
    const PerturbationSpec& spec, const RobustnessAnalysisOptions& options);

/// Records ‖e_a‖ = sqrt(e_xa² + e_ya²) (end effector) and ‖e_c‖ (platform) [m] at every
/// `every`-th control step (k = 0, every, 2·every, …) of a run.
class ErrorNormTrace final : public TraceSink {
 public:
  explicit ErrorNormTrace(int every, std::size_t expected_rows = 0);
  /// A trace recorded before (read back for a resumed study); it takes no more rows.
  ErrorNormTrace(int every, std::vector<double> time, std::vector<double> end_effector,
                 std::vector<double> platform);
  void Append(const TraceRow& row) override;
  int every() const { return every_; }
  const std::vector<double>& time() const { return time_; }
  const std::vector<double>& end_effector() const { return ee_; }
  const std::vector<double>& platform() const { return platform_; }

 private:
  int every_;
  long count_ = 0;
  std::vector<double> time_, ee_, platform_;
};

/// Pointwise p5 / p50 / p95 (type 7) over traces, at the sample times of the longest trace,
/// using at each time the traces that reach it.
struct PercentileEnvelope {
  std::vector<double> time, p5, p50, p95;
  long traces = 0;
};
PercentileEnvelope EndEffectorEnvelope(std::span<const ErrorNormTrace* const> traces);

}  // namespace adrc
