#include "optim/tuner/tune_diagnostics.h"

#include <algorithm>
#include <cmath>

namespace adrc {

std::optional<std::string> IdealHardwareWarning(const PlantHardware& hardware) {
  const SensorConfig& s = hardware.sensors;
  const bool exact_sensors =
      !s.noisy() &&
      std::all_of(s.q_bias.begin(), s.q_bias.end(), [](double b) { return b == 0; }) &&
      std::all_of(s.v_bias.begin(), s.v_bias.end(), [](double b) { return b == 0; }) &&
      std::all_of(s.encoder_counts.begin(), s.encoder_counts.end(),
                  [](long long n) { return n == 0; });
  const auto& limit = hardware.actuators.torque_limit;
  const bool unlimited =
      std::all_of(limit.begin(), limit.end(), [](double t) { return std::isinf(t); });
  if (!exact_sensors || !unlimited) return std::nullopt;
  return "the scenario's robot has ideal hardware (exact sensors, no torque limit): high gains "
         "cost nothing there, so the optimum will sit at the bounds of the search space with "
         "torques no robot has; give the plant its sensors and drives (plant.sensors, "
         "plant.actuators; scenarios/robot.json) before tuning for a robot";
}

std::vector<BoundContact> DimensionsAtBounds(const SearchSpace& space,
                                             const std::vector<double>& best_x, double tolerance) {
  std::vector<BoundContact> out;
  const int n = std::min(space.size(), static_cast<int>(best_x.size()));
  for (int d = 0; d < n; ++d) {
    const double x = best_x[static_cast<std::size_t>(d)];
    const bool lower = x <= tolerance, upper = x >= 1.0 - tolerance;
    if (!lower && !upper) continue;
    const SearchDimension& dim = space.dimensions[static_cast<std::size_t>(d)];
    out.push_back({dim.Label(), upper, space.ToValue(d, x), upper ? dim.upper : dim.lower, x});
  }
  return out;
}

}  // namespace adrc
