#pragma once
// JSON forms of run results (docs/output-format.md). Deterministic: no wall-clock values, so
// the same inputs and seed give the same bytes.

#include <nlohmann/json.hpp>

#include "src/sim/closed_loop_simulator.h"

namespace adrc {

/// The actuators in torque order [τ_l, τ_r, τ1, τ2] (keys of "deployment.actuators").
inline constexpr const char* kActuatorNames[4] = {"tau_l", "tau_r", "tau_1", "tau_2"};

/// {"itae", "iae", "ise", "rms", "max_abs"}.
nlohmann::json ChannelMetricsToJson(const ChannelMetrics& metrics);
/// {"actuators": {"tau_l": {"saturation_fraction", "peak_demanded", "peak_applied",
///  "peak_applied_after_start", "rms_applied", "total_variation"}, …}, "longest_saturation",
///  "heading_excursion", "peak_heading_rate"}.
nlohmann::json DeploymentMetricsToJson(const DeploymentMetrics& deployment);
/// {"channels": {"x_a": {…}, …}, "sum": {…}, "window": {"start", "itae", …} (channel sums over
///  t ≥ start), "deployment": {…}, "control_effort", "peak_torque", "jacobian_sigma_min",
///  "duration"}.
nlohmann::json RunMetricsToJson(const RunMetrics& metrics);
/// {"status", "divergence_reason" (if diverged), "failure_reason" (if failed), "seed", "steps",
///  "metrics"}.
nlohmann::json RunResultToJson(const RunResult& result);

}  // namespace adrc
