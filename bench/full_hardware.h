#pragma once
// The plant hardware the closed-loop benchmarks run with (closed_loop_bench.cc, lane_bench.cc).

#include "src/sim/scenario.h"

namespace adrc {

// Every option of the drives and sensors on, as a robot of this size has them: limited, lagging
// drives with a computation delay; the pose from a localisation (noise and bias on x_c, y_c, φ),
// the joints and wheels on encoders, the rates differenced from the counts; one period latency.
inline PlantHardware FullHardware() {
  PlantHardware h;
  h.actuators.torque_limit = {60, 60, 25, 25};
  h.actuators.rate_limit = {2e4, 2e4, 1e4, 1e4};
  h.actuators.lag = {5e-4, 5e-4, 5e-4, 5e-4};
  h.actuators.computation_delay = true;
  h.sensors.q_noise = {1e-5, 1e-5, 1e-5, 0, 0};
  h.sensors.q_bias = {1e-5, 0, 0, 0, 0};
  h.sensors.encoder_counts = {1 << 16, 1 << 16, 1 << 18, 1 << 18};
  h.sensors.velocity_source = VelocitySource::kEncoder;
  h.sensors.latency = 1e-3;
  return h;
}

}  // namespace adrc
