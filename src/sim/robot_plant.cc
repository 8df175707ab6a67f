#include "src/sim/robot_plant.h"

#include "src/sim/counter_random.h"

namespace adrc {

RobotPlant::RobotPlant(const Scenario& s, std::uint64_t seed)
    : RobotPlant(s, seed, ResolveInitialState(s)) {}

RobotPlant::RobotPlant(const Scenario& s, std::uint64_t seed, const PlantState& initial)
    : x(initial),
      sensors(s.hardware.sensors, s.controller.sample_time, Mix64(seed ^ kNoiseStream)),
      drives(s.hardware.actuators, s.simulation.plant_step),
      integrate_wheels(s.hardware.sensors.velocity_source == VelocitySource::kEncoder) {}

void RobotPlant::Advance(const ModelParams& p, double h, const Eigen::Vector4d& torque,
                         const Eigen::Vector2d& force) {
  const Eigen::Vector2d wheel_rate = x.v.head<2>();
  Rk4Step(p, h, torque, force, &x);
  IntegrateWheels(h, wheel_rate);
}

}  // namespace adrc
