#include "optim/identification/motion_excitation.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace adrc {

std::vector<MotionExcitation> MeasureMotionExcitation(const EquationSampleSet& equations,
                                                      const ModelParams& prior) {
  const std::vector<EquationSample>& eq = equations.data.equations;
  // The platform twist from the wheel rates, with the prior kinematics.
  const double r = prior.r, b = prior.b;
  struct Acc {
    double v2 = 0, a2 = 0;
  } acc[4];
  for (const EquationSample& s : eq) {
    const double V = r * (s.v[0] + s.v[1]) / 2, w = r * (s.v[1] - s.v[0]) / (2 * b);
    const double Va = r * (s.vdot[0] + s.vdot[1]) / 2, wa = r * (s.vdot[1] - s.vdot[0]) / (2 * b);
    const double vel[4] = {V, w, s.v[2], s.v[3]}, accel[4] = {Va, wa, s.vdot[2], s.vdot[3]};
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
