#include "src/sim/actuator_model.h"

#include <algorithm>
#include <cmath>

#include "src/common/number_format.h"

namespace adrc {

bool ActuatorConfig::ideal() const {
  for (std::size_t i = 0; i < 4; ++i) {
    if (std::isfinite(torque_limit[i]) || std::isfinite(rate_limit[i]) || lag[i] != 0.0)
      return false;
  }
  return !computation_delay;
}

namespace {

std::string Bad(const char* field, std::size_t i, double value, const char* rule) {
  return std::string(field) + "[" + std::to_string(i) + "] = " + FormatNumber(value) + ": " + rule;
}

}  // namespace

std::string ActuatorConfig::Validate() const {
  for (std::size_t i = 0; i < 4; ++i) {
    if (!(torque_limit[i] > 0) || std::isnan(torque_limit[i]))
      return Bad("torque_limit", i, torque_limit[i], "must be > 0 [N·m] (or null for no limit)");
    if (!(rate_limit[i] > 0) || std::isnan(rate_limit[i]))
      return Bad("rate_limit", i, rate_limit[i], "must be > 0 [N·m/s] (or null for no limit)");
    if (!(lag[i] >= 0) || !std::isfinite(lag[i]))
      return Bad("lag", i, lag[i], "must be >= 0 [s] (0 = no lag)");
  }
  return {};
}

ActuatorModel::ActuatorModel(const ActuatorConfig& config, double plant_step)
    : ideal_(config.ideal()) {
  for (int i = 0; i < 4; ++i) {
    const auto j = static_cast<std::size_t>(i);
    parameters_.torque_limit[i] = config.torque_limit[j];
    parameters_.alpha[i] = config.lag[j] > 0 ? -std::expm1(-plant_step / config.lag[j]) : 1.0;
    parameters_.max_change[i] = config.rate_limit[j] * plant_step;  // +inf without a rate limit
  }
  parameters_.delay = config.computation_delay;
}

}  // namespace adrc
