#include "src/sim/closed_loop_run.h"

#include <cmath>
#include <limits>

namespace adrc {

namespace {

long RoundToLong(double x) { return std::lround(x); }

// Ends the run as diverged or failed when a bound is crossed at this control step.
bool StopsHere(const SimulationConfig& sim, const Eigen::Vector4d& error,
               const DeploymentMetricsAccumulator& deployment, RunResult* result) {
  const double worst = error.cwiseAbs().maxCoeff();
  if (worst > sim.divergence_bound) {
    result->status = RunStatus::kDiverged;
    result->divergence = DivergenceReason::kErrorBound;
  } else if (worst > sim.failure.tracking_error) {
    result->failure = FailureReason::kTrackingError;
  } else if (deployment.saturated_run() > sim.failure.saturation_time) {
    result->failure = FailureReason::kSaturation;
  } else if (deployment.heading_change() > sim.failure.heading_change) {
    result->failure = FailureReason::kHeading;
  } else {
    return false;
  }
  if (result->failure != FailureReason::kNone) result->status = RunStatus::kFailed;
  return true;
}

ControllerOutput NoControllerOutputYet() {
  ControllerOutput out;
  out.eso_state.setConstant(std::numeric_limits<double>::quiet_NaN());
  out.b1.setConstant(std::numeric_limits<double>::quiet_NaN());
  out.b2.setConstant(std::numeric_limits<double>::quiet_NaN());
  return out;
}

void FillTraceRow(double t, const PlantState& x, const Eigen::Vector4d& task,
                  const ControllerInput& in, const Eigen::Vector4d& error,
                  const ControllerOutput& out, const Eigen::Vector2d& force,
                  const Eigen::Vector4d& applied, const std::array<bool, 4>& saturated,
                  TraceRow* row) {
  row->time = t;
  row->state = x;
  row->task = task;
  row->reference = in.reference;
  row->error = error;
  row->control = out;
  row->disturbance = force;
  row->measured.q = in.q;
  row->measured.v = in.v;
  row->applied_torque = applied;
  row->saturated = saturated;
}

}  // namespace

ClosedLoopRun::ClosedLoopRun(const Scenario& scenario, Controller& controller, std::uint64_t seed)
    : scenario_(scenario),
      controller_(controller),
      prepared_(AsPreparedPointLaw(controller)),
      hp_(scenario.simulation.plant_step),
      hc_(scenario.controller.sample_time),
      substeps_(std::max(1L, RoundToLong(hc_ / hp_))),
      control_steps_(RoundToLong(scenario.simulation.duration / hc_)),
      force_(scenario.disturbance, hp_, seed),
      plant_(scenario, seed),
      metrics_(hc_, scenario.simulation.evaluation_start),
      deployment_(hc_, hp_, scenario.simulation.evaluation_start),
      out_(NoControllerOutputYet()) {
  result_.seed = seed;
}

bool ClosedLoopRun::BeginControlStep(const volatile bool* stop, const TaskSample* reference) {
  if (k_ >= control_steps_) return false;
  if (stop != nullptr && *stop) {
    result_.status = RunStatus::kInterrupted;
    return false;
  }
  const double t = next_time();
  in_.time = t;
  in_.reference = reference != nullptr ? *reference : scenario_.trajectory.Evaluate(t);
  const SensorReading& reading = plant_.Measure(k_);
  in_.q = reading.q;
  in_.v = reading.v;
  return true;
}

bool ClosedLoopRun::FinishControlStep(const LinearizationPoint* point, TraceSink* trace) {
  if (k_ == 0) controller_.Reset(in_);
  if (point != nullptr && prepared_ != nullptr) {
    prepared_->ComputeAt(in_, *point, &out_);
  } else {
    controller_.Compute(in_, &out_);
  }
  return ApplyControl(trace);
}

bool ClosedLoopRun::ApplyControl(TraceSink* trace) {
  const SimulationConfig& sim = scenario_.simulation;
  const PlantState& x = plant_.x;
  const double t = in_.time;
  const Eigen::Vector4d task = TaskPosition(scenario_.plant, x.q);
  const Eigen::Vector4d error = in_.reference.position - task;
  if (!x.q.allFinite() || !x.v.allFinite() || !out_.torque.allFinite()) {
    result_.status = RunStatus::kDiverged;
    result_.divergence = DivergenceReason::kNonFiniteState;
    return false;
  }
  const std::array<bool, 4> saturated = plant_.drives.Command(out_.torque);
  applied_ = plant_.drives.Step();
  metrics_.Add(t, error, out_.torque, out_.jacobian_sigma_min);
  deployment_.AddControl(t, out_.torque, saturated, x.q[2], PlatformTwist(scenario_.plant, x.v)[1]);
  if (trace != nullptr) {
    TraceRow row;
    FillTraceRow(t, x, task, in_, error, out_, force_.At(k_ * substeps_), applied_, saturated,
                 &row);
    trace->Append(row);
  }
  result_.steps = k_ + 1;
  return !StopsHere(sim, error, deployment_, &result_);
}

void ClosedLoopRun::BeginSubstep(long j, Eigen::Vector4d* torque, Eigen::Vector2d* force) {
  *torque = j == 0 ? applied_ : plant_.drives.Step();
  deployment_.AddApplied(*torque);
  *force = force_.Next();
  wheel_rate_ = plant_.x.v.head<2>();
}

void ClosedLoopRun::EndSubstep() { plant_.IntegrateWheels(hp_, wheel_rate_); }

bool ClosedLoopRun::NextControlStep() { return ++k_ < control_steps_; }

RunResult ClosedLoopRun::Finish() {
  if (result_.status == RunStatus::kCompleted &&
      (!plant_.x.q.allFinite() || !plant_.x.v.allFinite())) {
    result_.status = RunStatus::kDiverged;
    result_.divergence = DivergenceReason::kNonFiniteState;
  }
  result_.metrics = metrics_.Finish();
  result_.metrics.deployment = deployment_.Finish();
  result_.final_state = plant_.x;
  return result_;
}

// The single-run loop: the plant stepped by Rk4Step between the control steps.
RunResult RunClosedLoop(const Scenario& scenario, Controller& controller, std::uint64_t seed,
                        TraceSink* trace, const volatile bool* stop) {
  ClosedLoopRun run(scenario, controller, seed);
  Eigen::Vector4d torque;
  Eigen::Vector2d force;
  while (run.BeginControlStep(stop) && run.FinishControlStep(nullptr, trace)) {
    for (long j = 0; j < run.substeps(); ++j) {
      run.BeginSubstep(j, &torque, &force);
      Rk4Step(run.plant_model(), run.plant_step(), torque, force, &run.state());
      run.EndSubstep();
    }
    if (!run.NextControlStep()) break;
  }
  return run.Finish();
}

}  // namespace adrc
