#pragma once
// Deployment constraints of a tune (docs/tuning.md#constraints): a statistic over the training
// runs of one deployment metric (src/sim/deployment_metrics.h), bounded from above.
//
// Per run r, the metric m_r is the largest over the four drives [τ_l, τ_r, τ1, τ2] of
//   peak_after_start   max |τ_a| over t ≥ simulation.evaluation_start      [N·m]
//   saturation         the fraction of control steps the command saturates  [-]
//   total_variation    Σ |Δτ_a| ≈ ∫|τ̇_a| dt                                [N·m]
//   rms_torque         sqrt(∫τ_a² dt / T)                                  [N·m]
// The statistic over the N runs, s = max_r m_r ("max") or the q-quantile: the ⌈qN⌉-th smallest
// m_r ("qQ", 0 < q < 1: at least a fraction q of the runs meet the limit when s ≤ limit).
// NLopt sees c(x) = s(x) / limit − 1 ≤ 0 (normalized, so constraints of any unit compare).
// Gains the controller rejects have no runs: s = 2 · limit (c = 1, infeasible; 0 when monitored).
//
// Text form: METRIC<=LIMIT[@STAT], e.g. "peak_after_start<=8", "total_variation<=40@q0.9".

#include <span>
#include <string>
#include <vector>

#include "src/sim/closed_loop_simulator.h"

namespace adrc {

enum class ConstraintMetric { kPeakAfterStart, kSaturation, kTotalVariation, kRmsTorque };

struct DeploymentConstraint {
  ConstraintMetric metric = ConstraintMetric::kPeakAfterStart;
  double limit = 1.0;     ///< in the metric's unit, > 0; +inf: monitored only (no constraint)
  double quantile = 1.0;  ///< 1: the max over the runs; else in (0, 1)

  /// c = statistic / limit − 1 (≤ 0: met).
  double Normalized(double statistic) const { return statistic / limit - 1.0; }
};

/// "peak_after_start", … (the names of the header comment).
std::string_view ConstraintMetricName(ConstraintMetric metric);
/// The metric's unit ("N·m", "-").
std::string_view ConstraintMetricUnit(ConstraintMetric metric);
/// Parses a metric name; returns an error naming `option`, the value and the allowed names.
std::string ParseConstraintMetric(const std::string& name, const std::string& option,
                                  ConstraintMetric* out);
/// Parses the text form into *out (a finite limit); returns an error (what is allowed) or empty.
std::string ParseDeploymentConstraint(const std::string& text, DeploymentConstraint* out);
/// The text form ("total_variation<=40@q0.9"; 15 significant digits, or 17 where needed), which
/// the parser reads back to the same constraint.
std::string DeploymentConstraintString(const DeploymentConstraint& c);
/// "max" or "q0.9".
std::string ConstraintStatisticName(const DeploymentConstraint& c);
/// Empty when valid, else a message: the limit must be > 0 (+inf: monitored), the quantile in
/// (0, 1].
std::string ValidateDeploymentConstraint(const DeploymentConstraint& c);

/// True when every constraint with a finite limit has its statistic (`values[i]`) within it
/// (true without constraints).
bool MeetsConstraints(std::span<const DeploymentConstraint> constraints,
                      std::span<const double> values);

/// m_r of one run (largest over the drives).
double RunConstraintMetric(const RunResult& run, ConstraintMetric metric);
/// The constraint's statistic s over the runs (0 for no runs).
double ConstraintStatistic(std::span<const RunResult> runs, const DeploymentConstraint& c);

}  // namespace adrc
