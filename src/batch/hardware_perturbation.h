#pragma once
// The hardware dimensions of a perturbation spec (src/batch/plant_perturbation.h,
// docs/robustness.md#hardware): quantities of the scenario's `plant.actuators` and
// `plant.sensors` that a run scales by one factor f = 1 + δ, δ drawn like a plant parameter's
// (uniform ±P % or normal σ = S %, so f ≥ 0.1):
//   torque_limit   the four torque limits τ_max [N·m]      torque_limit.tau_l … .tau_2: one
//   rate_limit     the four rate limits ρ [N·m/s]          rate_limit.tau_l … .tau_2: one
//   lag            the four current-loop time constants T [s]   lag.tau_l … .tau_2: one
//   q_noise        the five noise σ of q [m, m, rad, rad, rad]
//   v_noise        the four noise σ of v [rad/s]
// A value f·x: an infinite limit (none) stays infinite, a zero lag or σ stays zero. The sensor
// latency is discrete: one of a list of whole control periods [s] per run (like the disturbance
// hold interval).

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "src/sim/scenario.h"

namespace adrc {

/// The names of the scaled hardware quantities, in the order messages list them.
std::vector<std::string> HardwareScaleNames();
bool IsHardwareScaleName(std::string_view name);

/// The dimension name of the latency list (its stream key, docs/robustness.md#sampling).
inline constexpr const char* kLatencyDimension = "latency";

/// True when the two names scale a common value ("torque_limit" and "torque_limit.tau_2").
bool HardwareScalesOverlap(std::string_view a, std::string_view b);

/// Multiplies every value `name` stands for by `factor` (> 0). A no-op for an unknown name.
void ScaleHardware(std::string_view name, double factor, PlantHardware* hardware);

/// Empty when scaling `name` changes `hardware`, else why not: "its value in the scenario's
/// plant ($.plant.actuators.lag) is 0, so scaling it would change nothing". Assumes a known
/// name.
std::string CheckHardwareScalable(std::string_view name, const PlantHardware& hardware);

}  // namespace adrc
