#pragma once
// Exciting trajectories for identification: `adrc excite` (docs/identification.md §6).
//
// Trajectory. A periodic finite Fourier series (Swevers et al., 1997) per motion, with base
// frequency Ω = 2π/P and harmonics k = 1 … N, faded in and out by a C² envelope e(t) (quintic
// smoothstep over `ramp` seconds at both ends) so that the robot starts and ends at rest:
//
//   platform forward speed   V(t) = e(t) Σ_k a_k sin kΩt + b_k cos kΩt                 [m/s]
//   platform yaw rate        ω(t) = e(t) Σ_k a_k sin kΩt + b_k cos kΩt                 [rad/s]
//   turret, pitch angles     θ_j(t) = c_j + e(t) Σ_k (a_k sin kΩt − b_k cos kΩt) / (kΩ)  [rad]
//
// (a_k, b_k are velocity amplitudes). Wheel-rate references follow from V and ω through the
// nominal r and b: θ̇_l = (V − b ω)/r, θ̇_r = (V + b ω)/r.
//
// Design. The coefficients minimize the condition number of the identification problem
//
//   f(a, b) = log10 κ(W̃) + 10³ · mean_m Σ_i max(0, |y_i(t_m)| / y_i,max − 1)²
//
// where W̃ is the column-equilibrated Jacobian of the equation-error residuals with respect
// to the parameters (the regressor of the model, which is linear in them), stacked over M
// points of one period with rows divided by the torque limits, restricted to the parameters
// that any trajectory can separate (columns that are dependent for the initial design, such
// as m1 next to m0, are left out: no trajectory can fix them); the penalty keeps the speeds,
// the pitch range and the nominal inverse-dynamics torques Mr v̇ + h within their limits.
// NLopt's BOBYQA (bound-constrained, derivative-free) runs from `starts` random initial
// designs (seeded) and the best one is kept.
//
// Data collection. The trajectory is tracked in joint space by computed torque with the
// scenario's nominal model, τ = M̂r (v̇_r + K_d (v_r − v) + K_p e_p) + ĥ (e_p: integrated wheel
// rate errors and the turret and pitch angle errors; K_p = ω_n², K_d = 2 ω_n), clipped to the
// torque limits, on the scenario's plant, disturbance and measurement noise (RK4 with the
// scenario's plant step, torque held over the control period). The log records what a robot
// would: measured q and v, the applied torque and the end-effector force.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "optim/identification/identification_log.h"
#include "src/model/model_parameters.h"
#include "src/sim/scenario.h"

namespace adrc {

struct FourierChannel {
  double center = 0.0;    ///< c_j for the angle channels (unused for V and ω)
  std::vector<double> a;  ///< sine coefficients, size N (velocity amplitudes)
  std::vector<double> b;  ///< cosine coefficients, size N
};

enum ExcitationChannel {
  kExciteSpeed = 0,
  kExciteYawRate = 1,
  kExciteTheta1 = 2,
  kExciteTheta2 = 3
};
inline constexpr const char* kExcitationChannelNames[4] = {"V", "omega", "theta1", "theta2"};

struct ExcitationTrajectory {
  double period = 10.0;    ///< P [s]
  int harmonics = 5;       ///< N
  double ramp = 1.0;       ///< fade-in/out [s]
  double duration = 30.0;  ///< [s]
  std::array<FourierChannel, 4> channel;
};

/// Reference motion at time t.
struct ExcitationReference {
  Eigen::Vector4d v = Eigen::Vector4d::Zero();  ///< [θ̇_l, θ̇_r, θ̇1, θ̇2]
  Eigen::Vector4d vdot = Eigen::Vector4d::Zero();
  double theta1 = 0.0, theta2 = 0.0;
  double speed = 0.0, yaw_rate = 0.0;  ///< V, ω
};

/// `envelope` false evaluates the steady periodic part (e ≡ 1).
ExcitationReference EvaluateExcitation(const ExcitationTrajectory& trajectory,
                                       const ModelParams& nominal, double t, bool envelope = true);

struct ExcitationLimits {
  double max_speed = 0.4;                                    ///< |V| [m/s]
  double max_yaw_rate = 1.2;                                 ///< |ω| [rad/s]
  double max_joint_rate = 1.5;                               ///< |θ̇1|, |θ̇2| [rad/s]
  double theta1_range = 1.5;                                 ///< |θ1 − c1| [rad]
  double theta2_min = -0.35;                                 ///< [rad]
  double theta2_max = 1.2;                                   ///< [rad]
  std::array<double, 4> max_torque = {6.0, 6.0, 6.0, 14.0};  ///< nominal |τ_i| [N·m]
};

/// The longest log `adrc excite` designs and simulates [s] (3.6 M samples at 1 kHz).
inline constexpr double kMaxExcitationDuration = 3600.0;

struct ExcitationDesignOptions {
  double period = 10.0;
  int harmonics = 5;
  double duration = 30.0;
  double ramp = 1.0;
  int budget = 1500;  ///< objective evaluations in total
  int starts = 3;
  int points = 200;  ///< M
  std::uint64_t seed = 1;
  std::vector<int> parameters;  ///< design set; empty = the default identification set
  /// Channels to excite (false: held at zero / the centre). All true by default.
  std::array<bool, 4> enabled = {true, true, true, true};

  /// Empty when valid, otherwise the message naming the first bad field, in this order:
  /// period > 0, harmonics in 1 … 20, duration > 2 ramp, budget ≥ 1, starts ≥ 1, points ≥ 10,
  /// some channel enabled.
  std::string Validate() const;
};

struct ExcitationDesign {
  ExcitationTrajectory trajectory;
  double initial_condition_number = 0.0;  ///< best random start
  double condition_number = 0.0;          ///< optimized, over the design parameter set
  double max_violation = 0.0;             ///< largest relative limit excess (0: feasible)
  int evaluations = 0;
  std::string nlopt_result;
  std::vector<std::string> design_parameters;       ///< separable set used in κ
  std::vector<std::string> inseparable_parameters;  ///< left out of κ (dependent for any design)
};

/// Objective pieces for one trajectory (exposed for tests).
struct ExcitationQuality {
  double condition_number = 0.0;
  double max_violation = 0.0;
  double penalty = 0.0;
};
ExcitationQuality EvaluateExcitationQuality(const ExcitationTrajectory& trajectory,
                                            const ModelParams& nominal,
                                            const ExcitationLimits& limits,
                                            const std::vector<int>& parameters, int points);

/// Runs the NLopt design. Throws InputError for invalid options (options.Validate()) and when no
/// parameter can be excited with the enabled channels.
ExcitationDesign DesignExcitation(const ModelParams& nominal, const ExcitationLimits& limits,
                                  const ExcitationDesignOptions& options);

struct ExcitationRunStats {
  double peak_torque[4] = {0, 0, 0, 0};
  double rms_tracking_error[4] = {0, 0, 0, 0};  ///< per v component [rad/s]
  int saturated_steps = 0;
};

/// Simulates the tracking of `trajectory` on scenario.plant (controller model
/// scenario.nominal, torque limits `limits.max_torque` × 1.5, the scenario's disturbance,
/// noise, plant step and control period) and returns the log rows, one per control step.
/// Throws std::runtime_error if the simulation diverges.
std::vector<LogSample> SimulateExcitation(const Scenario& scenario,
                                          const ExcitationTrajectory& trajectory,
                                          const ExcitationLimits& limits, std::uint64_t seed,
                                          ExcitationRunStats* stats = nullptr,
                                          double natural_frequency = 10.0);

}  // namespace adrc
