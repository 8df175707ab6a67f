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

#include "src/model/mobile_manipulator.h"
#include "src/model/simd_lanes.h"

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

/// The drives' parameters per actuator: τ_max, α = 1 − e^(−h/T) (1 without lag) and ρ h (+inf
/// without a rate limit); ideal drives are τ_max = ρ h = +inf, α = 1, no delay.
template <typename T>
struct DriveParametersOf {
  Vec4<T> torque_limit, alpha, max_change;
  MaskOf<T> delay{};
};

/// The drives' state: the command they work towards, the delayed command and τ_a.
template <typename T>
struct DriveStateOf {
  Vec4<T> command = Vec4<T>::Zero(), pending = Vec4<T>::Zero(), applied = Vec4<T>::Zero();
};

/// A new command (see the header); the saturation flags of the command reaching the drives.
/// Templated on the scalar: one run (double) and K runs (Lanes<K>) the same operations.
template <typename T>
std::array<MaskOf<T>, 4> CommandDrives(const DriveParametersOf<T>& p, const Vec4<T>& torque,
                                       DriveStateOf<T>* s) {
  using std::abs;
  std::array<MaskOf<T>, 4> saturated{};
  for (int i = 0; i < 4; ++i) {
    const T effective = Select(p.delay, s->pending[i], torque[i]);
    const T lim = p.torque_limit[i];
    saturated[static_cast<std::size_t>(i)] = abs(effective) >= lim;
    s->command[i] = Select(effective < -lim, -lim, Select(lim < effective, lim, effective));
  }
  s->pending = torque;
  return saturated;
}

/// One plant step of the drives: τ_a moves towards the command (see the header).
template <typename T>
void StepDrives(const DriveParametersOf<T>& p, DriveStateOf<T>* s) {
  for (int i = 0; i < 4; ++i) {
    const T a = s->applied[i], command = s->command[i], change = p.max_change[i];
    const T next = Select(p.alpha[i] == T(1.0), command, a + p.alpha[i] * (command - a));
    const T low = a - change, high = a + change;
    s->applied[i] = Select(next < low, low, Select(high < next, high, next));
  }
}

/// The drives' state during one run; allocation-free.
class ActuatorModel {
 public:
  ActuatorModel(const ActuatorConfig& config, double plant_step);

  /// A new command from the controller at a control step. Returns the per-actuator saturation
  /// flags of the command that reaches the drives now (the previous one with a computation
  /// delay): |τ_cmd,i| ≥ τ_max,i, at or beyond the limit.
  std::array<bool, 4> Command(const Eigen::Vector4d& torque) {
    if (ideal_) {  // no limit to reach, no delay: the same as CommandDrives for finite τ
      state_.command = torque;
      return {};
    }
    return CommandDrives(parameters_, torque, &state_);
  }
  /// Advances the drives by one plant step and returns τ_a for that step.
  const Eigen::Vector4d& Step() {
    if (ideal_) {
      state_.applied = state_.command;
    } else {
      StepDrives(parameters_, &state_);
    }
    return state_.applied;
  }
  const Eigen::Vector4d& applied() const { return state_.applied; }
  bool ideal() const { return ideal_; }
  const DriveParametersOf<double>& parameters() const { return parameters_; }
  const DriveStateOf<double>& state() const { return state_; }

 private:
  DriveParametersOf<double> parameters_;
  bool ideal_ = true;
  DriveStateOf<double> state_;
};

}  // namespace adrc
