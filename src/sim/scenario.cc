#include "src/sim/scenario.h"

#include <algorithm>
#include <cmath>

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

bool IsWholeMultiple(double a, double b) {
  const double n = a / b;
  return std::isfinite(n) && n >= 1.0 - 1e-9 && std::abs(n - std::round(n)) < 1e-6;
}

namespace {

std::string NotWholeMultiple(const std::string& what, double a, const std::string& of, double b) {
  return what + " = " + FormatNumber(a) + ": must be a whole multiple (>= 1) of " + of + " = " +
         FormatNumber(b);
}

// The controller's sample time against the plant step (a whole multiple, and at most
// kMaxPlantStepsPerPeriod steps).
std::string CheckSampleTime(const Scenario& s) {
  const double hc = s.controller.sample_time, hp = s.simulation.plant_step;
  if (hc / hp > kMaxPlantStepsPerPeriod * (1.0 + 1e-9))
    return "$.simulation.plant_step = " + FormatNumber(hp) + ": gives " +
           FormatNumber(std::round(hc / hp)) + " plant steps per control period ($.controller." +
           "sample_time = " + FormatNumber(hc) + "); at most " +
           FormatNumber(kMaxPlantStepsPerPeriod) + " are allowed";
  if (!IsWholeMultiple(hc, hp))
    return NotWholeMultiple("$.controller.sample_time", hc, "$.simulation.plant_step", hp);
  return {};
}

// The run's duration against the controller's sample time.
std::string CheckDurationSteps(const Scenario& s) {
  const double t = s.simulation.duration, hp = s.simulation.plant_step;
  if (!IsWholeMultiple(t, s.controller.sample_time))
    return NotWholeMultiple("$.simulation.duration", t, "$.controller.sample_time",
                            s.controller.sample_time);
  if (t / hp > kMaxPlantSteps * (1.0 + 1e-9))
    return "$.simulation.duration = " + FormatNumber(t) + ": gives " +
           FormatNumber(std::round(t / hp)) +
           " plant steps of $.simulation.plant_step = " + FormatNumber(hp) + " s; at most " +
           FormatNumber(kMaxPlantSteps) + " are allowed";
  return {};
}

// Plant step, duration, divergence bound and the whole-multiple rules between the time steps.
std::string CheckSimulationTimes(const Scenario& s) {
  const double hp = s.simulation.plant_step;
  const auto num = FormatNumber;
  if (!(std::isfinite(hp) && hp > 0))
    return "$.simulation.plant_step = " + num(hp) + ": must be > 0 [s]";
  if (!(std::isfinite(s.simulation.duration) && s.simulation.duration > 0))
    return "$.simulation.duration = " + num(s.simulation.duration) + ": must be > 0 [s]";
  if (s.simulation.duration > kMaxDuration)
    return "$.simulation.duration = " + num(s.simulation.duration) +
           ": must be <= " + num(kMaxDuration) + " [s] (the longest run allowed)";
  if (!(s.simulation.divergence_bound > 0))
    return "$.simulation.divergence_bound = " + num(s.simulation.divergence_bound) +
           ": must be > 0 [m]";
  if (auto e = CheckSampleTime(s); !e.empty()) return e;
  if (!IsWholeMultiple(s.disturbance.hold_interval, hp))
    return NotWholeMultiple("$.disturbance.hold_interval", s.disturbance.hold_interval,
                            "$.simulation.plant_step", hp);
  return CheckDurationSteps(s);
}

// The smooth start must end within the run (trajectory.h: the blend lasts smooth_start).
std::string CheckSmoothStart(const Scenario& s) {
  const double t = s.trajectory.smooth_start;
  if (std::isfinite(t) && t >= 0.0 && t < s.simulation.duration) return {};
  return "$.trajectory.smooth_start = " + FormatNumber(t) + ": must be >= 0 and < " +
         "$.simulation.duration = " + FormatNumber(s.simulation.duration) + " [s] (0 = off)";
}

// The end effector must stay within reach of the platform point C along the whole reference.
std::string CheckReach(const Scenario& s) {
  const auto num = FormatNumber;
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

// The drives and sensors on their own.
std::string CheckHardware(const Scenario& s) {
  if (auto e = s.hardware.actuators.Validate(); !e.empty()) return "$.plant.actuators." + e;
  if (auto e = s.hardware.sensors.Validate(); !e.empty()) return "$.plant.sensors." + e;
  return {};
}

// The sensors' sample time and latency against the control period.
std::string CheckSensorTiming(const Scenario& s) {
  if (auto e = s.hardware.sensors.ValidateTiming(s.controller.sample_time); !e.empty())
    return "$.plant.sensors." + e;
  return {};
}

// The evaluation window and the failure criteria.
std::string CheckEvaluation(const Scenario& s) {
  const SimulationConfig& sim = s.simulation;
  if (!(sim.evaluation_start >= 0) || !std::isfinite(sim.evaluation_start))
    return "$.simulation.evaluation_start = " + FormatNumber(sim.evaluation_start) +
           ": must be >= 0 [s] (at or beyond the duration the window is empty)";
  if (auto e = sim.failure.Validate(); !e.empty()) return "$.simulation.failure." + e;
  return {};
}

}  // namespace

std::string ValidateScenarioController(const Scenario& s) {
  if (auto e = ValidateControllerConfig(s.controller); !e.empty()) return "$.controller." + e;
  if (auto e = CheckSampleTime(s); !e.empty()) return e;
  if (auto e = CheckDurationSteps(s); !e.empty()) return e;
  return CheckSensorTiming(s);
}

std::string ValidateScenario(const Scenario& s) {
  if (auto e = ValidateModelParameters(s.plant); !e.empty()) return "$.plant." + e;
  if (auto e = CheckHardware(s); !e.empty()) return e;
  if (auto e = ValidateModelParameters(s.nominal); !e.empty()) return "$.nominal_model." + e;
  if (auto e = ValidateControllerConfig(s.controller); !e.empty()) return "$.controller." + e;
  if (auto e = CheckSimulationTimes(s); !e.empty()) return e;
  if (auto e = CheckSensorTiming(s); !e.empty()) return e;
  if (auto e = CheckEvaluation(s); !e.empty()) return e;
  if (auto e = CheckSmoothStart(s); !e.empty()) return e;
  return CheckReach(s);
}

}  // namespace adrc
