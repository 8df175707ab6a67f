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
    : config_(config), ideal_(config.ideal()) {
  for (std::size_t i = 0; i < 4; ++i) {
    alpha_[i] = config.lag[i] > 0 ? -std::expm1(-plant_step / config.lag[i]) : 1.0;
    max_change_[i] = config.rate_limit[i] * plant_step;  // +inf without a rate limit
  }
}

std::array<bool, 4> ActuatorModel::CommandReal(const Eigen::Vector4d& torque) {
  std::array<bool, 4> saturated{};
  const Eigen::Vector4d& effective = config_.computation_delay ? pending_ : torque;
  for (int i = 0; i < 4; ++i) {
    const double lim = config_.torque_limit[static_cast<std::size_t>(i)];
    saturated[static_cast<std::size_t>(i)] = std::abs(effective[i]) >= lim;
    command_[i] = std::clamp(effective[i], -lim, lim);
  }
  pending_ = torque;
  return saturated;
}

const Eigen::Vector4d& ActuatorModel::StepReal() {
  for (int i = 0; i < 4; ++i) {
    const auto j = static_cast<std::size_t>(i);
    const double a = applied_[i];
    const double next = alpha_[j] == 1.0 ? command_[i] : a + alpha_[j] * (command_[i] - a);
    applied_[i] = std::clamp(next, a - max_change_[j], a + max_change_[j]);
  }
  return applied_;
}

}  // namespace adrc
