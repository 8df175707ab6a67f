#include "src/batch/hardware_perturbation.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace adrc {

namespace {

constexpr std::array<std::string_view, 4> kActuatorNames = {"tau_l", "tau_r", "tau_1", "tau_2"};
constexpr std::array<std::string_view, 3> kActuatorQuantities = {"torque_limit", "rate_limit",
                                                                 "lag"};
constexpr std::array<std::string_view, 2> kSensorQuantities = {"q_noise", "v_noise"};

// "torque_limit.tau_2" → {"torque_limit", 3}; "lag" → {"lag", nullopt}; a bad actuator → -1.
struct ParsedName {
  std::string_view quantity;
  std::optional<int> actuator;
};

ParsedName Parse(std::string_view name) {
  const std::size_t dot = name.find('.');
  if (dot == std::string_view::npos) return {name, std::nullopt};
  const std::string_view suffix = name.substr(dot + 1);
  const auto it = std::find(kActuatorNames.begin(), kActuatorNames.end(), suffix);
  return {name.substr(0, dot),
          it == kActuatorNames.end() ? -1 : static_cast<int>(it - kActuatorNames.begin())};
}

std::array<double, 4>* ActuatorArray(std::string_view quantity, ActuatorConfig* a) {
  if (quantity == "torque_limit") return &a->torque_limit;
  if (quantity == "rate_limit") return &a->rate_limit;
  if (quantity == "lag") return &a->lag;
  return nullptr;
}

// The values `name` stands for in *h (empty for an unknown name).
std::vector<double*> Targets(std::string_view name, PlantHardware* h) {
  const ParsedName p = Parse(name);
  std::vector<double*> out;
  if (std::array<double, 4>* four = ActuatorArray(p.quantity, &h->actuators)) {
    if (!p.actuator) {
      for (double& x : *four) out.push_back(&x);
    } else if (*p.actuator >= 0) {
      out.push_back(&(*four)[static_cast<std::size_t>(*p.actuator)]);
    }
  } else if (!p.actuator && p.quantity == "q_noise") {
    for (double& x : h->sensors.q_noise) out.push_back(&x);
  } else if (!p.actuator && p.quantity == "v_noise") {
    for (double& x : h->sensors.v_noise) out.push_back(&x);
  }
  return out;
}

std::string JsonPath(std::string_view quantity) {
  if (quantity == "q_noise") return "$.plant.sensors.q.noise";
  if (quantity == "v_noise") return "$.plant.sensors.v.noise";
  return "$.plant.actuators." + std::string(quantity);
}

}  // namespace

std::vector<std::string> HardwareScaleNames() {
  std::vector<std::string> names;
  for (std::string_view q : kActuatorQuantities) {
    names.emplace_back(q);
    for (std::string_view a : kActuatorNames) {
      std::string name(q);
      name.append(".").append(a);
      names.push_back(std::move(name));
    }
  }
  for (std::string_view q : kSensorQuantities) names.emplace_back(q);
  return names;
}

bool IsHardwareScaleName(std::string_view name) {
  PlantHardware h;
  return !Targets(name, &h).empty();
}

bool HardwareScalesOverlap(std::string_view a, std::string_view b) {
  PlantHardware h;
  const std::vector<double*> ta = Targets(a, &h), tb = Targets(b, &h);
  return std::any_of(ta.begin(), ta.end(),
                     [&](double* x) { return std::find(tb.begin(), tb.end(), x) != tb.end(); });
}

void ScaleHardware(std::string_view name, double factor, PlantHardware* hardware) {
  for (double* x : Targets(name, hardware)) *x = *x * factor;
}

std::string CheckHardwareScalable(std::string_view name, const PlantHardware& hardware) {
  PlantHardware copy = hardware;
  const std::vector<double*> values = Targets(name, &copy);
  if (std::any_of(values.begin(), values.end(),
                  [](const double* x) { return std::isfinite(*x) && *x > 0.0; })) {
    return {};
  }
  const ParsedName p = Parse(name);
  const bool limit = p.quantity == "torque_limit" || p.quantity == "rate_limit";
  std::string path = JsonPath(p.quantity);
  if (p.actuator) path.append("[").append(std::to_string(*p.actuator)).append("]");
  return "its value in the scenario's plant (" + path + ") is " +
         (limit ? "none (no limit)" : "0") + ", so scaling it would change nothing";
}

}  // namespace adrc
