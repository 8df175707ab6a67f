#pragma once
// What an engineer checks before deploying a gain set, accumulated during a run (no
// allocation). Per actuator i of [τ_l, τ_r, τ1, τ2], with τ_c the command the controller sends
// (sampled at the control steps t_k) and τ_a the torque the drives apply (at the plant steps):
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

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>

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

class DeploymentMetricsAccumulator {
 public:
  DeploymentMetricsAccumulator(double control_period, double plant_step, double window_start)
      : hc_(control_period), hp_(plant_step), window_start_(window_start) {}

  /// One control step: the command, its saturation flags and the heading.
  void AddControl(double t, const Eigen::Vector4d& command, const std::array<bool, 4>& saturated,
                  double phi, double phi_rate) {
    peak_demanded_ = peak_demanded_.cwiseMax(command.cwiseAbs());
    const bool any = saturated[0] || saturated[1] || saturated[2] || saturated[3];
    if (any) {
      for (int i = 0; i < 4; ++i) saturated_count_[i] += saturated[static_cast<std::size_t>(i)];
    }
    saturated_steps_ = any ? saturated_steps_ + 1 : 0;
    longest_saturated_steps_ = std::max(longest_saturated_steps_, saturated_steps_);
    if (steps_ == 0) phi0_ = phi;
    heading_change_ = std::abs(phi - phi0_);
    heading_excursion_ = std::max(heading_excursion_, heading_change_);
    peak_heading_rate_ = std::max(peak_heading_rate_, std::abs(phi_rate));
    ++steps_;
    after_start_ = t >= window_start_;
  }

  /// One plant step of the current control period with the applied torque.
  void AddApplied(const Eigen::Vector4d& applied) {
    const Eigen::Vector4d magnitude = applied.cwiseAbs();
    peak_applied_ = peak_applied_.cwiseMax(magnitude);
    if (after_start_) peak_after_start_ = peak_after_start_.cwiseMax(magnitude);
    sum_squares_.array() += applied.array().square() * hp_;
    if (plant_steps_ == 0) last_ = applied;  // the switch-on from 0 does not count
    total_variation_ += (applied - last_).cwiseAbs();
    last_ = applied;
    ++plant_steps_;
  }

  /// The stretch of saturated steps ending at the last control step [s].
  double saturated_run() const { return static_cast<double>(saturated_steps_) * hc_; }
  /// |φ − φ(0)| at the last control step [rad].
  double heading_change() const { return heading_change_; }

  DeploymentMetrics Finish() const {
    DeploymentMetrics out;
    const double duration = static_cast<double>(plant_steps_) * hp_;
    for (int i = 0; i < 4; ++i) {
      ActuatorMetrics& a = out.actuator[static_cast<std::size_t>(i)];
      a.saturation_fraction =
          steps_ > 0 ? static_cast<double>(saturated_count_[i]) / static_cast<double>(steps_) : 0;
      a.peak_demanded = peak_demanded_[i];
      a.peak_applied = peak_applied_[i];
      a.peak_applied_after_start = peak_after_start_[i];
      a.rms_applied = duration > 0 ? std::sqrt(sum_squares_[i] / duration) : 0.0;
      a.total_variation = total_variation_[i];
    }
    out.longest_saturation = static_cast<double>(longest_saturated_steps_) * hc_;
    out.heading_excursion = heading_excursion_;
    out.peak_heading_rate = peak_heading_rate_;
    return out;
  }

 private:
  double hc_, hp_, window_start_;
  long steps_ = 0;
  long plant_steps_ = 0;
  bool after_start_ = false;
  double phi0_ = 0.0;
  double heading_change_ = 0.0;
  double heading_excursion_ = 0.0;
  double peak_heading_rate_ = 0.0;
  long saturated_steps_ = 0;
  long longest_saturated_steps_ = 0;
  Eigen::Matrix<long, 4, 1> saturated_count_ = Eigen::Matrix<long, 4, 1>::Zero();
  Eigen::Vector4d peak_demanded_ = Eigen::Vector4d::Zero();
  Eigen::Vector4d peak_applied_ = Eigen::Vector4d::Zero();
  Eigen::Vector4d peak_after_start_ = Eigen::Vector4d::Zero();
  Eigen::Vector4d sum_squares_ = Eigen::Vector4d::Zero();
  Eigen::Vector4d total_variation_ = Eigen::Vector4d::Zero();
  Eigen::Vector4d last_ = Eigen::Vector4d::Zero();
};

}  // namespace adrc
