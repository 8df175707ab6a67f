// The sensors: a known signal through noise, bias, encoders, sampling and latency gives the
// exact values the model documents (src/sim/sensor_model.h).

#include "src/sim/sensor_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "src/sim/counter_ziggurat.h"

namespace adrc {
namespace {

constexpr double kH = 1e-3;  // control period [s]
using Vec5 = Eigen::Matrix<double, 5, 1>;

// q(t) = [t, 2t, 0.1 t, sin t, 0.5 + t], v = [10 t, …]: every step gives a new value.
Vec5 Q(long k) {
  const double t = static_cast<double>(k) * kH;
  return (Vec5() << t, 2 * t, 0.1 * t, std::sin(t), 0.5 + t).finished();
}
Eigen::Vector4d V(long k) {
  const double t = static_cast<double>(k) * kH;
  return Eigen::Vector4d(10 * t, -10 * t, 1 + t, 2 + t);
}

TEST(SensorModel, IdealSensorsReportTheTrueState) {
  SensorModel s(SensorConfig{}, kH, 7);
  for (long k = 0; k < 5; ++k) {
    const SensorReading& r = s.Measure(k, Q(k), V(k), Eigen::Vector2d::Zero());
    EXPECT_EQ(r.q, Q(k));
    EXPECT_EQ(r.v, V(k));
  }
}

TEST(SensorModel, BiasQuantizationSamplingAndLatencyGiveTheExactValues) {
  SensorConfig c;
  c.q_bias = {0.01, 0, 0, 0, -0.002};
  c.v_bias = {0, 0, 0.5, 0};
  c.encoder_counts = {0, 0, 1000, 4096};
  c.sample_time = 3 * kH;  // a sample every 3 periods
  c.latency = 2 * kH;      // seen 2 periods later
  SensorModel s(c, kH, 7);
  const double dq3 = 2 * std::numbers::pi / 1000, dq4 = 2 * std::numbers::pi / 4096;
  for (long k = 0; k < 20; ++k) {
    const SensorReading r = s.Measure(k, Q(k), V(k), Eigen::Vector2d::Zero());
    // The sample the controller sees: taken at the last multiple of 3 at or before k − 2.
    const long m = k < 2 ? 0 : (k - 2) / 3 * 3;
    const Vec5 q = Q(m);
    EXPECT_EQ(r.q[0], q[0] + 0.01) << k;
    EXPECT_EQ(r.q[1], q[1]) << k;
    EXPECT_EQ(r.q[3], dq3 * std::nearbyint(q[3] * (1000 / (2 * std::numbers::pi)))) << k;
    EXPECT_EQ(r.q[4], dq4 * std::nearbyint((q[4] - 0.002) * (4096 / (2 * std::numbers::pi)))) << k;
    EXPECT_EQ(r.v[2], V(m)[2] + 0.5) << k;
    EXPECT_EQ(r.v[0], V(m)[0]) << k;
  }
}

TEST(SensorModel, EncoderVelocitiesAreBackwardDifferencesOfTheCounts) {
  SensorConfig c;
  c.encoder_counts = {2048, 2048, 1000, 1000};
  c.velocity_source = VelocitySource::kEncoder;
  SensorModel s(c, kH, 7);
  const double d = 2 * std::numbers::pi / 2048, dj = 2 * std::numbers::pi / 1000;
  Eigen::Vector2d wheel_prev(0, 0);
  Vec5 q_prev = Q(0);
  for (long k = 0; k < 10; ++k) {
    const Eigen::Vector2d wheel(0.37 * k, -0.011 * k * k);
    const SensorReading r = s.Measure(k, Q(k), V(k), wheel);
    if (k == 0) {
      EXPECT_EQ(r.v, Eigen::Vector4d::Zero());
    } else {
      const double cw = 2048 / (2 * std::numbers::pi), cj = 1000 / (2 * std::numbers::pi);
      auto count = [](double a, double c) { return std::nearbyint(a * c); };
      EXPECT_EQ(r.v[0], (d * count(wheel[0], cw) - d * count(wheel_prev[0], cw)) * (1 / kH));
      EXPECT_EQ(r.v[1], (d * count(wheel[1], cw) - d * count(wheel_prev[1], cw)) * (1 / kH));
      EXPECT_EQ(r.v[2], (dj * count(Q(k)[3], cj) - dj * count(q_prev[3], cj)) * (1 / kH));
    }
    wheel_prev = wheel;
    q_prev = Q(k);
  }
}

TEST(SensorModel, NoiseIsTheDocumentedCounterStreamAndRepeatsPerSeed) {
  SensorConfig c;
  c.q_noise = {1e-3, 0, 0, 0, 0};
  c.v_noise = {0, 0, 0, 2e-2};
  SensorModel a(c, kH, 11), b(c, kH, 11);
  for (long k = 0; k < 50; ++k) {
    const SensorReading ra = a.Measure(k, Q(k), V(k), Eigen::Vector2d::Zero());
    const SensorReading rb = b.Measure(k, Q(k), V(k), Eigen::Vector2d::Zero());
    EXPECT_EQ(ra.q, rb.q);
    const auto base = static_cast<std::uint64_t>(k) * 9;
    EXPECT_EQ(ra.q[0], Q(k)[0] + 1e-3 * CounterZigguratNormal(11, base + 0));
    EXPECT_EQ(ra.q[1], Q(k)[1]);
    EXPECT_EQ(ra.v[3], V(k)[3] + 2e-2 * CounterZigguratNormal(11, base + 8));
  }
}

TEST(SensorModel, ValidateRefusesBadValuesNamingThem) {
  SensorConfig c;
  c.encoder_counts[1] = -4096;
  EXPECT_EQ(c.Validate(),
            "encoder_counts[1] = -4096: must be a whole number in [0, 2^40] counts per revolution "
            "(0 = continuous)");
  c = SensorConfig{};
  c.q_noise[2] = -1;
  EXPECT_EQ(c.Validate(), "q.noise[2] = -1: must be >= 0 (a standard deviation)");
  c = SensorConfig{};
  c.latency = 0.0015;
  EXPECT_EQ(c.ValidateTiming(kH),
            "latency = 0.0015: must be a whole number of control periods (0, 0.001, 0.002, … s)");
  c.latency = 0.1;
  EXPECT_EQ(c.ValidateTiming(kH), "latency = 0.1: must be at most 64 control periods (0.064 s)");
  c.latency = 0;
  c.sample_time = 0.0025;
  EXPECT_EQ(c.ValidateTiming(kH),
            "sample_time = 0.0025: must be a whole multiple (>= 1) of the control period 0.001 s");
}

TEST(CounterZigguratNormal, HasTheMomentsAndTailsOfAStandardNormal) {
  constexpr int kN = 400000;
  double sum = 0, sum2 = 0, sum4 = 0;
  int beyond2 = 0, beyond3 = 0;
  for (int n = 0; n < kN; ++n) {
    const double z = CounterZigguratNormal(0x1234, static_cast<std::uint64_t>(n));
    sum += z;
    sum2 += z * z;
    sum4 += z * z * z * z;
    beyond2 += std::abs(z) > 2;
    beyond3 += std::abs(z) > 3;
  }
  EXPECT_NEAR(sum / kN, 0.0, 0.005);
  EXPECT_NEAR(sum2 / kN, 1.0, 0.01);
  EXPECT_NEAR(sum4 / kN, 3.0, 0.06);                  // kurtosis
  EXPECT_NEAR(beyond2 / double(kN), 0.0455, 0.0015);  // P(|z| > 2)
  EXPECT_NEAR(beyond3 / double(kN), 0.0027, 0.0004);  // P(|z| > 3): the tail layer works
  EXPECT_EQ(CounterZigguratNormal(5, 77), CounterZigguratNormal(5, 77));  // pure function
}

}  // namespace
}  // namespace adrc
