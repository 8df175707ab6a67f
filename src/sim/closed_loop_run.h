#pragma once
// One closed-loop run as a state stepped from outside, so that the single-run loop
// (RunClosedLoop) and the batched loop (lane_simulator.h, K runs in lockstep) execute the same
// code per run and give the same bits. The loop, per control step k (closed_loop_simulator.h
// has the equations):
//
//   BeginControlStep(stop)        stop check, X_d(t_k), the sensors at k   (false: run ended)
//   FinishControlStep(point, ..)  τ_c from the controller (at a prepared nominal point when
//                                 given), X, error, drives, metrics, the bounds (false: ended);
//                                 or output() written from outside, then ApplyControl(..)
//   for j < substeps():           BeginSubstep(j) → τ_a, F;   x ← Rk4 step;   EndSubstep()
//   NextControlStep()             k + 1 (false: every step done)
//   Finish()                      the RunResult
//
// Allocation-free per step; never throws.

#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "src/control/controller.h"
#include "src/control/prepared_point_law.h"
#include "src/sim/closed_loop_simulator.h"
#include "src/sim/deployment_metrics.h"
#include "src/sim/disturbance_force.h"
#include "src/sim/robot_plant.h"
#include "src/sim/run_metrics.h"

namespace adrc {

class ClosedLoopRun {
 public:
  /// `scenario` and `controller` must outlive the run; the controller is Reset() at k = 0.
  ClosedLoopRun(const Scenario& scenario, Controller& controller, std::uint64_t seed);

  /// Starts control step k; false when the run has ended (stopped, or no step left).
  /// `reference` (may be null) is X_d at next_time() when it was evaluated outside from a
  /// trajectory equal to the scenario's (lanes at the same time share one evaluation).
  bool BeginControlStep(const volatile bool* stop, const TaskSample* reference = nullptr);
  /// t_k of the next control step [s].
  double next_time() const { return static_cast<double>(k_) * hc_; }
  /// What the controller sees at this step (after BeginControlStep).
  const ControllerInput& input() const { return in_; }
  /// Ends control step k; `point` (may be null) is the controller's nominal point at the
  /// measured (q, v) when it was prepared outside (used when the controller is a
  /// PreparedPointLaw). False when the run has ended here.
  bool FinishControlStep(const LinearizationPoint* point, TraceSink* trace);
  /// The rest of FinishControlStep once the controller's output for this step has been
  /// written to output() from outside (the batched loop's law for K runs): drives, X, error,
  /// metrics, the bounds. Without a trace it reads only torque and jacobian_sigma_min.
  bool ApplyControl(TraceSink* trace);
  /// Control step k (0 at the first).
  long step() const { return k_; }
  ControllerOutput& output() { return out_; }

  long substeps() const { return substeps_; }
  double plant_step() const { return hp_; }
  /// The applied torque and the force for plant substep j of this control step.
  void BeginSubstep(long j, Eigen::Vector4d* torque, Eigen::Vector2d* force);
  /// After the plant state has advanced by one substep (state()).
  void EndSubstep();
  /// k + 1; false when every control step is done.
  bool NextControlStep();

  PlantState& state() { return plant_.x; }
  const ModelParams& plant_model() const { return scenario_.plant; }
  Controller& controller() { return controller_; }

  RunResult Finish();

 private:
  const Scenario& scenario_;
  Controller& controller_;
  PreparedPointLaw* prepared_;  // the controller's, or null: FinishControlStep's point unused
  double hp_, hc_;
  long substeps_, control_steps_;
  DisturbanceForce force_;
  RobotPlant plant_;
  MetricsAccumulator metrics_;
  DeploymentMetricsAccumulator deployment_;
  RunResult result_;
  ControllerInput in_;
  ControllerOutput out_;
  Eigen::Vector4d applied_ = Eigen::Vector4d::Zero();
  Eigen::Vector2d wheel_rate_ = Eigen::Vector2d::Zero();
  long k_ = 0;
};

}  // namespace adrc
