#pragma once
// Where plant and controller meet: the one place that turns a gain set (a ControllerConfig,
// which holds controller parameters only) into the controller that runs on a given robot's
// hardware. Every simulated run, replay and export goes through it.
//
// What the controller takes from the hardware: the drives' torque limits when they are
// known_to_controller (it clips its command to them and feeds its ESO the clipped torque),
// none otherwise. A gain set never carries the limits: they are the plant's.

#include <memory>

#include "src/control/controller.h"
#include "src/sim/scenario.h"

namespace adrc {

/// The controller configuration as it runs on this hardware (see the header comment).
ControllerConfig ControllerForPlant(const ControllerConfig& config, const PlantHardware& hardware);

/// The controller of `config` for this hardware, with the nominal model `nominal`
/// (MakeController of ControllerForPlant). The config must have passed ValidateControllerConfig.
std::unique_ptr<Controller> MakeControllerForPlant(const ControllerConfig& config,
                                                   const ModelParams& nominal,
                                                   const PlantHardware& hardware);

}  // namespace adrc
