#pragma once
// What an engineer checks before deploying a gain set, accumulated during a run
// (run_bookkeeping.h). Per actuator i of [τ_l, τ_r, τ1, τ2], with τ_c the command the controller
// sends (sampled at the control steps t_k) and τ_a the torque the drives apply (at the plant
// steps):
//   saturation fraction = #{k : |τ_c,i(t_k)| ≥ τ_max,i} / #steps
//   peak demanded       = max_k |τ_c,i|,   peak applied = max |τ_a,i|,
//   peak after start    = max |τ_a,i| over t ≥ t_s (the evaluation window's start)
//   RMS                 = sqrt(Σ τ_a,i² h_p / T)
//   total variation     = Σ |τ_a,i(t_j) − τ_a,i(t_{j−1})| ≈ ∫|τ̇_a,i| dt  [N·m] (noise
//                         amplification and chatter; from the first applied torque, so the
//                         switch-on from 0 does not count)
// and of the platform heading φ (true, unwrapped):
//   heading excursion   = max_k |φ(t_k) − φ(0)| [rad],  peak heading rate = max_k |φ̇| [rad/s]
//   longest saturation  = the longest stretch of steps with some actuator saturated [s].

#include <array>

namespace adrc {

struct ActuatorMetrics {
  double saturation_fraction = 0.0;       ///< [-]
  double peak_demanded = 0.0;             ///< [N·m]
  double peak_applied = 0.0;              ///< [N·m]
  double peak_applied_after_start = 0.0;  ///< [N·m]
  double rms_applied = 0.0;               ///< [N·m]
  double total_variation = 0.0;           ///< [N·m]
};

struct DeploymentMetrics {
  std::array<ActuatorMetrics, 4> actuator;
  double longest_saturation = 0.0;  ///< [s]
  double heading_excursion = 0.0;   ///< [rad]
  double peak_heading_rate = 0.0;   ///< [rad/s]
};

}  // namespace adrc
