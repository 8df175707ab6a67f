#include "src/io/inputs/hardware_provenance.h"

#include <cmath>
#include <limits>

#include "src/io/inputs/plant_hardware_json.h"
#include "src/io/json/json_reader.h"
#include "src/io/json/json_writing.h"

namespace adrc {

namespace {

// provenance.hardware, if it is an object.
const nlohmann::json* HardwareRecord(const GainSet& gains) {
  const auto it = gains.provenance.find("hardware");
  if (it == gains.provenance.end() || !it->is_object()) return nullptr;
  return &*it;
}

}  // namespace

nlohmann::json HardwareProvenanceJson(const PlantHardware& hardware) {
  nlohmann::json limits = nlohmann::json::array();
  for (const double x : hardware.actuators.torque_limit) {
    limits.push_back(NumberOrNull(x));
  }
  return {{"hash", HardwareHash(hardware)},
          {"summary", HardwareSummary(hardware)},
          {"torque_limit", limits},
          {"known_to_controller", hardware.actuators.known_to_controller}};
}

std::string TunedOnOtherHardwareWarning(const GainSet& gains, const PlantHardware& hardware) {
  const nlohmann::json* record = HardwareRecord(gains);
  if (record == nullptr || !record->contains("hash") || !record->at("hash").is_string()) return {};
  if (record->at("hash").get<std::string>() == HardwareHash(hardware)) return {};
  return "warning: " + gains.source + " was tuned on other hardware (" +
         ProvenanceHardwareSummary(gains) + "); this scenario's plant has " +
         HardwareSummary(hardware);
}

std::string ProvenanceHardwareSummary(const GainSet& gains) {
  const nlohmann::json* record = HardwareRecord(gains);
  if (record == nullptr) return "unknown hardware";
  for (const char* key : {"summary", "hash"}) {
    const auto it = record->find(key);
    if (it != record->end() && it->is_string())
      return (key[0] == 'h' ? "hash " : "") + it->get<std::string>();
  }
  return "unknown hardware";
}

std::optional<std::array<double, 4>> ProvenanceTorqueLimits(const GainSet& gains) {
  const nlohmann::json* record = HardwareRecord(gains);
  if (record == nullptr || !record->contains("torque_limit")) return std::nullopt;
  // Tuned with a controller that did not know the limits: it is deployed the same way.
  if (const auto known = record->find("known_to_controller");
      known != record->end() && known->is_boolean() && !known->get<bool>()) {
    std::array<double, 4> none;
    none.fill(std::numeric_limits<double>::infinity());
    return none;
  }
  const JsonNode node(record->at("torque_limit"), "$.provenance.hardware.torque_limit",
                      gains.source);
  return node.Numbers<4>(NumberRange::Positive(), ArrayForm::kArrayOnly,
                         std::numeric_limits<double>::infinity());
}

}  // namespace adrc
