#pragma once
// The robot's sensors, part of the plant (never of a gain set): what the controller measures of
// the true state q = [x_c, y_c, φ, θ1, θ2], v = [ω_l, ω_r, θ̇1, θ̇2].
//
// Every `sample_time` seconds (a whole multiple of the control period h_c) the sensors take
// sample m:
//   pose x_c, y_c, φ:  q̃_j = q_j + b_j + σ_j n_j         (an external localisation: noise, bias)
//   joints θ1, θ2:     q̃_j = Q_j(q_j + b_j + σ_j n_j)     Q = the joint encoder's quantizer
//   rates, "measured": ṽ_j = v_j + b_j + σ_j n_j          (the drives' velocity estimate)
//   rates, "encoder":  ṽ_j = (a_j(m) − a_j(m−1)) / h_s + b_j + σ_j n_j,  a = Q(angle) for the
//                      wheels (their angles integrated by the simulator) and the joints (q̃),
//                      ṽ = 0 at the first sample (the robot starts at rest)
// with Q(a) = Δ rint(a · counts / 2π), Δ = 2π / counts (rint: to nearest, ties to even;
// counts = 0: no quantization), and
// n_j = CounterZigguratNormal(noise_key, 9 m + j) for j = 0…4 (q), 5…8 (v) (counter_ziggurat.h), so
// the draws of sample m are a pure function of the run's seed. Between samples the last one is
// held. The controller at control step k sees the output of step k − L (L = latency / h_c
// whole periods; the first sample before that).
//
// With every option off the controller sees q, v exactly (the paper's perfect sensors).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>

namespace adrc {

inline constexpr int kMaxSensorLatencyPeriods = 64;
inline constexpr long long kMaxEncoderCounts = 1LL << 40;

enum class VelocitySource { kMeasured, kEncoder };
/// "measured", "encoder".
const char* VelocitySourceName(VelocitySource source);

struct SensorConfig {
  std::array<double, 5> q_noise = {0, 0, 0, 0, 0};  ///< σ [m, m, rad, rad, rad]
  std::array<double, 5> q_bias = {0, 0, 0, 0, 0};   ///< [m, m, rad, rad, rad]
  std::array<double, 4> v_noise = {0, 0, 0, 0};     ///< σ [rad/s]
  std::array<double, 4> v_bias = {0, 0, 0, 0};      ///< [rad/s]
  /// Encoder counts per revolution [wheel l, wheel r, joint 1, joint 2]; 0 = continuous.
  std::array<long long, 4> encoder_counts = {0, 0, 0, 0};
  VelocitySource velocity_source = VelocitySource::kMeasured;
  double sample_time = 0.0;  ///< [s]; 0 = every control period
  double latency = 0.0;      ///< [s], a whole number (≥ 0) of control periods

  bool ideal() const;
  bool noisy() const;
  /// Empty when valid on its own, else "<field> = <value>: <rule>" relative to the sensors
  /// object. The timing against the control period is checked by ValidateTiming.
  std::string Validate() const;
  /// The sample time and latency against the control period h_c [s].
  std::string ValidateTiming(double control_period) const;
};

/// One measurement handed to the controller.
struct SensorReading {
  Eigen::Matrix<double, 5, 1> q = Eigen::Matrix<double, 5, 1>::Zero();
  Eigen::Vector4d v = Eigen::Vector4d::Zero();
};

/// The sensors' state during one run; allocation-free.
class SensorModel {
 public:
  SensorModel(const SensorConfig& config, double control_period, std::uint64_t noise_key);

  /// The reading the controller gets at control step k (k = 0, 1, … in order) for the true
  /// state (q, v) and the wheel angles [rad].
  const SensorReading& Measure(long k, const Eigen::Matrix<double, 5, 1>& q,
                               const Eigen::Vector4d& v, const Eigen::Vector2d& wheel_angle) {
    if (ideal_) {
      output_.q = q;
      output_.v = v;
      return output_;
    }
    return MeasureReal(k, q, v, wheel_angle);
  }

 private:
  const SensorReading& MeasureReal(long k, const Eigen::Matrix<double, 5, 1>& q,
                                   const Eigen::Vector4d& v, const Eigen::Vector2d& wheel_angle);
  void TakeSample(long m, const Eigen::Matrix<double, 5, 1>& q, const Eigen::Vector4d& v,
                  const Eigen::Vector2d& wheel_angle);

  SensorConfig config_;
  bool ideal_ = true;
  long sample_steps_ = 1;
  long latency_steps_ = 0;
  double sample_time_ = 0.0;
  std::uint64_t noise_key_ = 0;
  std::array<double, 9> sigma_{};  ///< σ of [q, v]
  std::array<int, 9> noisy_{};     ///< the components with σ ≠ 0, ascending
  int noisy_count_ = 0;
  Eigen::Matrix<double, 5, 1> q_bias_ = Eigen::Matrix<double, 5, 1>::Zero();
  Eigen::Vector4d v_bias_ = Eigen::Vector4d::Zero();
  std::array<double, 4> quantum_{};      ///< Δ per encoder, 0 = none
  std::array<double, 4> per_quantum_{};  ///< 1 / Δ
  double per_sample_time_ = 0.0;
  Eigen::Vector4d last_angle_ = Eigen::Vector4d::Zero();
  SensorReading sample_;
  long phase_ = 0;        ///< control steps since the last sample
  long next_sample_ = 0;  ///< index m of the next sample
  long write_ = 0;        ///< the delay line's slot of this step
  std::array<SensorReading, kMaxSensorLatencyPeriods + 1> delay_line_{};
  SensorReading output_;
};

}  // namespace adrc
