#include "optim/identification/motion_excitation.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "src/model/mobile_manipulator.h"

namespace adrc {

std::vector<MotionExcitation> MeasureMotionExcitation(const EquationSampleSet& equations,
                                                      const ModelParams& prior) {
  const std::vector<EquationSample>& eq = equations.data.equations;
  // The platform twist from the wheel rates (and its rate), with the prior kinematics.
  const double r = prior.r, b = prior.b;
  struct Acc {
    double v2 = 0, a2 = 0;
  } acc[4];
  for (const EquationSample& s : eq) {
    const Vec2<double> twist = PlatformTwist(prior, s.v);
    const Vec2<double> twist_rate = PlatformTwist(prior, s.vdot);
    const double vel[4] = {twist[0], twist[1], s.v[2], s.v[3]};
    const double accel[4] = {twist_rate[0], twist_rate[1], s.vdot[2], s.vdot[3]};
    for (int i = 0; i < 4; ++i) {
      acc[i].v2 += vel[i] * vel[i];
      acc[i].a2 += accel[i] * accel[i];
    }
  }
  const char* names[4] = {"platform forward speed", "platform yaw rate", "turret rate theta1_dot",
                          "pitch rate theta2_dot"};
  const char* units[4] = {"m/s", "rad/s", "rad/s", "rad/s"};
  // Noise level of each motion's smoothed velocity and acceleration (from the measurement
  // noise estimate of the wheel and joint rates and the kernel's noise gains): a motion
  // counts as excited when it stands out of its noise.
  const std::array<double, 7>& ns = equations.noise_std;
  const double wheels = std::hypot(ns[3], ns[4]);
  const double motion_noise[4] = {r / 2 * wheels, r / (2 * b) * wheels, ns[5], ns[6]};
  std::vector<MotionExcitation> out;
  for (int i = 0; i < 4; ++i) {
    MotionExcitation e;
    e.name = names[i];
    e.unit = units[i];
    e.rms_velocity = std::sqrt(acc[i].v2 / static_cast<double>(eq.size()));
    e.rms_acceleration = std::sqrt(acc[i].a2 / static_cast<double>(eq.size()));
    e.moving =
        e.rms_velocity > std::max(1e-9, 5.0 * motion_noise[i] * equations.value_noise_gain) ||
        e.rms_acceleration >
            std::max(1e-9, 5.0 * motion_noise[i] * equations.derivative_noise_gain);
    out.push_back(e);
  }
  return out;
}

}  // namespace adrc
