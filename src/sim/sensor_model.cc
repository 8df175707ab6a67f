#include "src/sim/sensor_model.h"

#include <cmath>
#include <numbers>

#include "src/common/number_format.h"
#include "src/sim/counter_ziggurat.h"
#include "src/sim/scenario.h"  // IsWholeMultiple

namespace adrc {

const char* VelocitySourceName(VelocitySource source) {
  return source == VelocitySource::kEncoder ? "encoder" : "measured";
}

bool SensorConfig::noisy() const {
  for (double s : q_noise)
    if (s != 0.0) return true;
  for (double s : v_noise)
    if (s != 0.0) return true;
  return false;
}

bool SensorConfig::ideal() const {
  for (double b : q_bias)
    if (b != 0.0) return false;
  for (double b : v_bias)
    if (b != 0.0) return false;
  for (long long c : encoder_counts)
    if (c != 0) return false;
  return !noisy() && velocity_source == VelocitySource::kMeasured && sample_time == 0.0 &&
         latency == 0.0;
}

namespace {

template <std::size_t N>
std::string CheckArray(const char* field, const std::array<double, N>& a, bool sigma) {
  for (std::size_t i = 0; i < N; ++i) {
    if (!std::isfinite(a[i]) || (sigma && a[i] < 0)) {
      return std::string(field) + "[" + std::to_string(i) + "] = " + FormatNumber(a[i]) +
             (sigma ? ": must be >= 0 (a standard deviation)" : ": must be finite");
    }
  }
  return {};
}

}  // namespace

std::string SensorConfig::Validate() const {
  if (auto e = CheckArray("q.noise", q_noise, true); !e.empty()) return e;
  if (auto e = CheckArray("q.bias", q_bias, false); !e.empty()) return e;
  if (auto e = CheckArray("v.noise", v_noise, true); !e.empty()) return e;
  if (auto e = CheckArray("v.bias", v_bias, false); !e.empty()) return e;
  for (std::size_t i = 0; i < 4; ++i) {
    if (encoder_counts[i] < 0 || encoder_counts[i] > kMaxEncoderCounts)
      return "encoder_counts[" + std::to_string(i) + "] = " + std::to_string(encoder_counts[i]) +
             ": must be a whole number in [0, 2^40] counts per revolution (0 = continuous)";
  }
  if (!(sample_time >= 0) || !std::isfinite(sample_time))
    return "sample_time = " + FormatNumber(sample_time) +
           ": must be >= 0 [s] (0 = every control period)";
  if (!(latency >= 0) || !std::isfinite(latency))
    return "latency = " + FormatNumber(latency) + ": must be >= 0 [s]";
  return {};
}

std::string SensorConfig::ValidateTiming(double h) const {
  // The scenario's one whole-multiple rule (IsWholeMultiple), with 0 allowed here.
  if (latency != 0.0 && !IsWholeMultiple(latency, h))
    return "latency = " + FormatNumber(latency) +
           ": must be a whole number of control periods (0, " + FormatNumber(h) + ", " +
           FormatNumber(2 * h) + ", … s)";
  if (std::round(latency / h) > kMaxSensorLatencyPeriods)
    return "latency = " + FormatNumber(latency) + ": must be at most " +
           std::to_string(kMaxSensorLatencyPeriods) + " control periods (" +
           FormatNumber(kMaxSensorLatencyPeriods * h) + " s)";
  if (sample_time != 0.0 && !IsWholeMultiple(sample_time, h))
    return "sample_time = " + FormatNumber(sample_time) +
           ": must be a whole multiple (>= 1) of the control period " + FormatNumber(h) + " s";
  return {};
}

SensorModel::SensorModel(const SensorConfig& config, double control_period, std::uint64_t noise_key)
    : config_(config), ideal_(config.ideal()), noise_key_(noise_key) {
  if (config.sample_time > 0)
    sample_steps_ = std::max(1L, std::lround(config.sample_time / control_period));
  latency_steps_ = std::lround(config.latency / control_period);
  sample_time_ = static_cast<double>(sample_steps_) * control_period;
  per_sample_time_ = 1.0 / sample_time_;
  for (int j = 0; j < 9; ++j) {
    const double sigma = j < 5 ? config.q_noise[static_cast<std::size_t>(j)]
                               : config.v_noise[static_cast<std::size_t>(j - 5)];
    sigma_[static_cast<std::size_t>(j)] = sigma;
    if (sigma != 0.0) noisy_[static_cast<std::size_t>(noisy_count_++)] = j;
  }
  for (int j = 0; j < 5; ++j) q_bias_[j] = config.q_bias[static_cast<std::size_t>(j)];
  for (int j = 0; j < 4; ++j) v_bias_[j] = config.v_bias[static_cast<std::size_t>(j)];
  for (std::size_t i = 0; i < 4; ++i) {
    const long long c = config.encoder_counts[i];
    quantum_[i] = c > 0 ? 2.0 * std::numbers::pi / static_cast<double>(c) : 0.0;
    per_quantum_[i] = c > 0 ? static_cast<double>(c) / (2.0 * std::numbers::pi) : 0.0;
  }
}

namespace {

// Round to nearest, ties to even, without a libm call: exact for |x| < 2⁵¹ (1.5 · 2⁵² pushes the
// fraction out of the mantissa); beyond, nearbyint.
double RoundToInteger(double x) {
  constexpr double kShift = 6755399441055744.0;
  return std::abs(x) < 0x1p51 ? (x + kShift) - kShift : std::nearbyint(x);
}

double Quantize(double a, double quantum, double per_quantum) {
  return quantum > 0 ? quantum * RoundToInteger(a * per_quantum) : a;
}

}  // namespace

void SensorModel::TakeSample(long m, const Eigen::Matrix<double, 5, 1>& q, const Eigen::Vector4d& v,
                             const Eigen::Vector2d& wheel_angle) {
  const auto base = static_cast<std::uint64_t>(m) * 9;
  Eigen::Matrix<double, 5, 1> value = q + q_bias_;
  for (int n = 0; n < noisy_count_; ++n) {  // components j < 5 of q, j ≥ 5 of v
    const int j = noisy_[static_cast<std::size_t>(n)];
    if (j >= 5) break;
    value[j] += sigma_[static_cast<std::size_t>(j)] *
                CounterZigguratNormal(noise_key_, base + static_cast<std::uint64_t>(j));
  }
  if (quantum_[2] > 0) value[3] = Quantize(value[3], quantum_[2], per_quantum_[2]);
  if (quantum_[3] > 0) value[4] = Quantize(value[4], quantum_[3], per_quantum_[3]);
  sample_.q = value;
  if (config_.velocity_source == VelocitySource::kEncoder) {
    const Eigen::Vector4d angle(Quantize(wheel_angle[0], quantum_[0], per_quantum_[0]),
                                Quantize(wheel_angle[1], quantum_[1], per_quantum_[1]), value[3],
                                value[4]);
    sample_.v = m == 0 ? v_bias_ : ((angle - last_angle_) * per_sample_time_ + v_bias_).eval();
    last_angle_ = angle;
  } else {
    sample_.v = v + v_bias_;
  }
  for (int n = 0; n < noisy_count_; ++n) {
    const int j = noisy_[static_cast<std::size_t>(n)];
    if (j < 5) continue;
    sample_.v[j - 5] += sigma_[static_cast<std::size_t>(j)] *
                        CounterZigguratNormal(noise_key_, base + static_cast<std::uint64_t>(j));
  }
}

const SensorReading& SensorModel::MeasureReal(long k, const Eigen::Matrix<double, 5, 1>& q,
                                              const Eigen::Vector4d& v,
                                              const Eigen::Vector2d& wheel_angle) {
  // Counters instead of k % sample_steps and k % slots (the steps come in order).
  if (k == 0) {
    phase_ = 0;
    next_sample_ = 0;
    write_ = 0;
  }
  if (phase_ == 0) TakeSample(next_sample_++, q, v, wheel_angle);
  if (++phase_ == sample_steps_) phase_ = 0;
  if (latency_steps_ == 0) return sample_;
  const long slots = latency_steps_ + 1;
  if (k == 0) {
    for (long i = 0; i < slots; ++i) delay_line_[static_cast<std::size_t>(i)] = sample_;
  }
  delay_line_[static_cast<std::size_t>(write_)] = sample_;
  write_ = write_ + 1 == slots ? 0 : write_ + 1;  // the oldest slot: written at step k − L
  return delay_line_[static_cast<std::size_t>(write_)];
}

}  // namespace adrc
