#pragma once
// Shared by the controller tests: a closed loop on the nominal model (plant = controller's
// model, no disturbance, no noise) that starts off the reference and away from the arm's
// singularities, and a sink that keeps every traced control step.

#include <algorithm>
#include <vector>

#include "src/control/controller.h"
#include "src/model/mobile_manipulator.h"
#include "src/sim/closed_loop_simulator.h"
#include "src/sim/scenario.h"

namespace adrc {

/// The paper's plant and defaults with a reference whose arm stays between θ2 ≈ 44° and 54°
/// (X_a − X_c = (0.2, 0.1 + 0.05 sin 0.5t) m, l2 = 0.35 m), started at rest 1 cm off it
/// (θ1 offset by 0.05 rad), no disturbance.
inline Scenario NominalScenario(ControllerKind kind, double duration = 4.0) {
  Scenario s = PaperScenario();
  s.controller.kind = kind;
  s.disturbance.enabled = false;
  s.simulation.duration = duration;
  s.trajectory.sine[0] = {0.2, 0.5, 0.0, 0.0, 0.0};
  s.trajectory.sine[1] = {0.1, 0.0, 0.05, 0.5, 0.0};
  s.trajectory.sine[2] = {0.0, 0.5, 0.0, 0.0, 0.0};
  s.trajectory.sine[3] = {0.0, 0.0, 0.0, 0.0, 0.0};
  const PlantState at_reference = ResolveInitialState(s);
  s.initial_state.from_reference = false;
  for (int i = 0; i < 5; ++i) s.initial_state.q[static_cast<std::size_t>(i)] = at_reference.q[i];
  s.initial_state.q[kTheta1] += 0.05;
  return s;
}

/// Keeps every row of a run.
class RecordingSink final : public TraceSink {
 public:
  void Append(const TraceRow& row) override { rows.push_back(row); }
  std::vector<TraceRow> rows;
};

/// Runs `controller` (Reset by RunClosedLoop) on `scenario` and returns the trace.
inline std::vector<TraceRow> RecordRun(const Scenario& scenario, Controller& controller) {
  RecordingSink sink;
  RunClosedLoop(scenario, controller, scenario.seed, &sink);
  return sink.rows;
}

/// Largest |X_d − X| over channels and the rows with time in [from, to].
inline double MaxError(const std::vector<TraceRow>& rows, double from, double to) {
  double m = 0.0;
  for (const TraceRow& r : rows) {
    if (r.time >= from && r.time <= to) m = std::max(m, r.error.cwiseAbs().maxCoeff());
  }
  return m;
}

}  // namespace adrc
