#include "src/sim/scenario.h"

#include <cmath>
#include <sstream>

#include "src/common/number_format.h"

namespace adrc {

Scenario PaperScenario() {
  Scenario s;
  s.name = "paper";
  s.description = "The paper's eq. (15) with r, b, d, duration and initial state chosen here";
  s.trajectory = PaperTrajectory();
  s.nominal = s.plant;
  return s;
}

namespace {

// a / b is a whole number n >= 1 (to 1e-6 in n).
bool IsWholeMultiple(double a, double b) {
  const double n = a / b;
  return n >= 1.0 - 1e-9 && std::abs(n - std::round(n)) < 1e-6;
}

// The sample time against the plant step and the duration (valid steps and duration assumed).
std::string ValidateControllerTiming(const Scenario& s) {
  const double hp = s.simulation.plant_step, hc = s.controller.sample_time;
  const auto num = FormatNumber;
  if (!IsWholeMultiple(hc, hp))
    return "$.controller.sample_time = " + num(hc) +
           ": must be a whole multiple of $.simulation.plant_step = " + num(hp);
  if (!IsWholeMultiple(s.simulation.duration, hc))
    return "$.simulation.duration = " + num(s.simulation.duration) +
           ": must be a whole multiple of $.controller.sample_time = " + num(hc);
  return {};
}

}  // namespace

std::string ValidateScenarioController(const Scenario& s) {
  if (auto e = ValidateControllerConfig(s.controller); !e.empty()) return "$.controller." + e;
  return ValidateControllerTiming(s);
}

std::string ValidateScenario(const Scenario& s) {
  if (auto e = ValidateModelParameters(s.plant); !e.empty()) return "$.plant." + e;
  if (auto e = ValidateModelParameters(s.nominal); !e.empty()) return "$.nominal_model." + e;
  if (auto e = ValidateControllerConfig(s.controller); !e.empty()) return "$.controller." + e;
  const double hp = s.simulation.plant_step;
  const auto num = FormatNumber;
  if (!(std::isfinite(hp) && hp > 0))
    return "$.simulation.plant_step = " + num(hp) + ": must be > 0 [s]";
  if (!(std::isfinite(s.simulation.duration) && s.simulation.duration > 0))
    return "$.simulation.duration = " + num(s.simulation.duration) + ": must be > 0 [s]";
  if (!(s.simulation.divergence_bound > 0))
    return "$.simulation.divergence_bound = " + num(s.simulation.divergence_bound) +
           ": must be > 0 [m]";
  if (auto e = ValidateControllerTiming(s); !e.empty()) return e;
  if (s.disturbance.enabled && !IsWholeMultiple(s.disturbance.hold_interval, hp))
    return "$.disturbance.hold_interval = " + num(s.disturbance.hold_interval) +
           ": must be a whole multiple of $.simulation.plant_step = " + num(hp);
  // The end effector must stay within reach of the platform point C along the whole reference.
  const double dt = std::min(0.01, s.simulation.duration / 100.0);
  for (double t = 0.0; t <= s.simulation.duration + 1e-12; t += dt) {
    const TaskSample r = s.trajectory.Evaluate(t);
    const double reach = std::hypot(r.position[0] - r.position[2], r.position[1] - r.position[3]);
    if (reach > s.plant.l2 * (1.0 + 1e-12)) {
      return "$.trajectory: at t = " + num(t) + " s the end effector is " + num(reach) +
             " m from the platform point C, beyond the arm's reach l2 = " + num(s.plant.l2) +
             " m (|X_a − X_c| must stay <= l2)";
    }
  }
  return {};
}

}  // namespace adrc
