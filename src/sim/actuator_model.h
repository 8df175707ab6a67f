#pragma once
// The robot's actuators, part of the plant (never of a gain set): per actuator
// [τ_l, τ_r, τ1, τ2] a torque limit, an optional rate limit and an optional first-order lag
// (the drive's current loop), applied to whatever the controller commands.
//
// Per plant step of length h (the applied torque τ_a is held over the step):
//   target   = clamp(τ_cmd, −τ_max, τ_max)                       (saturation)
//   Δ        = (1 − e^(−h/T)) (target − τ_a)    (T = lag > 0; Δ = target − τ_a when T = 0)
//   τ_a     += clamp(Δ, −ρ h, ρ h)                                (ρ = rate limit [N·m/s])
// so |τ_a| ≤ τ_max always. τ_a starts at 0 (drives off before the first command). With every
// option off, τ_a = τ_cmd exactly (the paper's ideal actuators).
//
// Optional computation delay: the command computed at control step k reaches the drives at
// step k + 1 (0 during the first period), as on a controller that writes its output at the
// start of the next cycle.

#include <Eigen/Core>
#include <array>
#include <limits>
#include <string>

namespace adrc {

struct ActuatorConfig {
  static constexpr double kNone = std::numeric_limits<double>::infinity();
  std::array<double, 4> torque_limit = {kNone, kNone, kNone, kNone};  ///< τ_max > 0 [N·m]
  std::array<double, 4> rate_limit = {kNone, kNone, kNone, kNone};    ///< ρ > 0 [N·m/s]
  std::array<double, 4> lag = {0, 0, 0, 0};  ///< T ≥ 0: current-loop time constant [s]
  /// The controller clips its command to torque_limit (anti-windup; its ESO then sees the torque
  /// the plant applies, docs/controllers.md#actuator-limits).
  bool known_to_controller = true;
  bool computation_delay = false;  ///< torque applied one control period late

  bool ideal() const;
  /// Empty when valid, else "<field>[i] = <value>: <rule>" relative to the actuators object.
  std::string Validate() const;
};

/// The drives' state during one run; allocation-free.
class ActuatorModel {
 public:
  ActuatorModel(const ActuatorConfig& config, double plant_step);

  /// A new command from the controller at a control step. Returns the per-actuator saturation
  /// flags of the command that reaches the drives now (the previous one with a computation
  /// delay): |τ_cmd,i| ≥ τ_max,i, at or beyond the limit.
  std::array<bool, 4> Command(const Eigen::Vector4d& torque) {
    if (ideal_) {  // no limit to reach, no delay
      command_ = torque;
      return {};
    }
    return CommandReal(torque);
  }
  /// Advances the drives by one plant step and returns τ_a for that step.
  const Eigen::Vector4d& Step() {
    if (ideal_) {
      applied_ = command_;
      return applied_;
    }
    return StepReal();
  }
  const Eigen::Vector4d& applied() const { return applied_; }
  bool ideal() const { return ideal_; }

 private:
  std::array<bool, 4> CommandReal(const Eigen::Vector4d& torque);
  const Eigen::Vector4d& StepReal();

  ActuatorConfig config_;
  std::array<double, 4> alpha_{};  ///< 1 − e^(−h/T), 1 without lag
  std::array<double, 4> max_change_{};
  bool ideal_ = true;
  Eigen::Vector4d command_ = Eigen::Vector4d::Zero();  ///< what the drives work towards
  Eigen::Vector4d pending_ = Eigen::Vector4d::Zero();  ///< the delayed command
  Eigen::Vector4d applied_ = Eigen::Vector4d::Zero();
};

}  // namespace adrc
