#pragma once
// The simulated robot as its controller meets it: the rigid-body plant (q, v) with its drives
// (ActuatorModel) and sensors (SensorModel), and the wheel angles the wheel encoders count
// (integrated by the trapezoidal rule per plant step, only when the velocities come from the
// encoders). One object per run; allocation-free.

#include <Eigen/Core>
#include <cstdint>

#include "src/sim/actuator_model.h"
#include "src/sim/closed_loop_simulator.h"
#include "src/sim/scenario.h"
#include "src/sim/sensor_model.h"

namespace adrc {

struct RobotPlant {
  /// At the scenario's initial state; the sensor noise from the run's seed.
  RobotPlant(const Scenario& s, std::uint64_t seed);
  /// At a given state.
  RobotPlant(const Scenario& s, std::uint64_t seed, const PlantState& initial);

  /// What the sensors report at control step k.
  const SensorReading& Measure(long k) { return sensors.Measure(k, x.q, x.v, wheel_angle); }

  /// One plant step of length h with the applied torque and the force held.
  void Advance(const ModelParams& p, double h, const Eigen::Vector4d& torque,
               const Eigen::Vector2d& force);
  /// After x has advanced by h from wheel rates `wheel_rate_before`: the wheel angles by the
  /// trapezoidal rule (when the encoders count them).
  void IntegrateWheels(double h, const Eigen::Vector2d& wheel_rate_before) {
    if (integrate_wheels) wheel_angle += 0.5 * h * (wheel_rate_before + x.v.head<2>());
  }

  PlantState x;
  SensorModel sensors;
  ActuatorModel drives;
  bool integrate_wheels;
  Eigen::Vector2d wheel_angle = Eigen::Vector2d::Zero();  ///< [rad]
};

}  // namespace adrc
