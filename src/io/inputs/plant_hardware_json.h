#pragma once
// JSON of the robot's hardware (the scenario's `plant.actuators`, `plant.sensors`) and of the
// run's failure criteria (`simulation.failure`); docs/scenario-format.md#hardware.

#include <nlohmann/json.hpp>

#include "src/io/json/json_reader.h"
#include "src/sim/scenario.h"

namespace adrc {

/// Reads `plant.actuators` and `plant.sensors` (absent: ideal). Throws InputError naming the
/// JSON path, the value and the rule.
PlantHardware ReadPlantHardware(JsonObjectReader& plant);
FailureCriteria ReadFailureCriteria(JsonObjectReader obj);

nlohmann::json ActuatorsToJson(const ActuatorConfig& a);
nlohmann::json SensorsToJson(const SensorConfig& s);
nlohmann::json FailureCriteriaToJson(const FailureCriteria& f);

/// A one-line summary of the hardware for messages and provenance, e.g.
/// "torque limits 20/20/15/15 N·m, lag 2 ms, encoders 4096 counts/rev, latency 1 ms".
std::string HardwareSummary(const PlantHardware& hardware);
/// FNV-1a-64 (hex) of the hardware's JSON: equal hardware, equal hash.
std::string HardwareHash(const PlantHardware& hardware);

}  // namespace adrc
