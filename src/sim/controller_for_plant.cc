#include "src/sim/controller_for_plant.h"

namespace adrc {

ControllerConfig ControllerForPlant(const ControllerConfig& config, const PlantHardware& hardware) {
  ControllerConfig c = config;
  if (hardware.actuators.known_to_controller) {
    c.linearization.torque_limit = hardware.actuators.torque_limit;
  } else {
    c.linearization.torque_limit.fill(ActuatorConfig::kNone);
  }
  return c;
}

std::unique_ptr<Controller> MakeControllerForPlant(const ControllerConfig& config,
                                                   const ModelParams& nominal,
                                                   const PlantHardware& hardware) {
  return MakeController(ControllerForPlant(config, hardware), nominal);
}

}  // namespace adrc
