#pragma once
// The deployment metrics (src/sim/deployment_metrics.h) of several runs summarized field by
// field, as `adrc compare` and the tuner's validation report them. For every field f (per
// actuator: saturation fraction, peak demanded, peak applied, peak applied after the start
// window, RMS applied, total variation; longest saturation, heading excursion, peak heading
// rate), over the runs r = 1 … N (every status, as compare averages ITAE):
//   mean  = (1/N) Σ_r f_r         worst = max_r f_r        (all fields: larger is worse)
// Both are 0 for N = 0. Units as in DeploymentMetrics.

#include <array>
#include <span>

#include "src/sim/closed_loop_simulator.h"

namespace adrc {

/// The per-actuator fields of ActuatorMetrics, in declaration order.
inline constexpr std::array<double ActuatorMetrics::*, 6> kActuatorMetricFields = {
    &ActuatorMetrics::saturation_fraction, &ActuatorMetrics::peak_demanded,
    &ActuatorMetrics::peak_applied,        &ActuatorMetrics::peak_applied_after_start,
    &ActuatorMetrics::rms_applied,         &ActuatorMetrics::total_variation};
/// The scalar fields of DeploymentMetrics, in declaration order.
inline constexpr std::array<double DeploymentMetrics::*, 3> kDeploymentScalarFields = {
    &DeploymentMetrics::longest_saturation, &DeploymentMetrics::heading_excursion,
    &DeploymentMetrics::peak_heading_rate};

struct DeploymentSummary {
  DeploymentMetrics mean;   ///< field-wise mean over the runs
  DeploymentMetrics worst;  ///< field-wise maximum over the runs
};

DeploymentSummary SummarizeDeployment(std::span<const RunResult> runs);

}  // namespace adrc
