#include "src/sim/closed_loop_run.h"

#include <cmath>
#include <limits>

namespace adrc {

namespace {

long RoundToLong(double x) { return std::lround(x); }

RunConstantsOf<double> ConstantsOf(const Scenario& s, double hc, double hp) {
  RunConstantsOf<double> c;
  c.control_period = hc;
  c.plant_step = hp;
  c.window_start = s.simulation.evaluation_start;
  c.divergence_bound = s.simulation.divergence_bound;
  c.tracking_error = s.simulation.failure.tracking_error;
  c.saturation_time = s.simulation.failure.saturation_time;
  c.heading_change = s.simulation.failure.heading_change;
  return c;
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
      hp_(scenario.simulation.plant_step),
      hc_(scenario.controller.sample_time),
      substeps_(std::max(1L, RoundToLong(hc_ / hp_))),
      control_steps_(RoundToLong(scenario.simulation.duration / hc_)),
      force_(scenario.disturbance, hp_, seed),
      plant_(scenario, seed),
      constants_(ConstantsOf(scenario, hc_, hp_)),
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
  if (point != nullptr) {
    controller_.ComputeAt(in_, *point, &out_);
  } else {
    controller_.Compute(in_, &out_);
  }
  return ApplyControl(trace);
}

bool ClosedLoopRun::ApplyControl(TraceSink* trace) {
  const PlantState& x = plant_.x;
  const double t = in_.time;
  const Eigen::Vector4d task = TaskPosition(scenario_.plant, x.q);
  const Eigen::Vector4d error = in_.reference.position - task;
  if (!x.q.allFinite() || !x.v.allFinite() || !out_.torque.allFinite()) return EndNonFinite();
  const std::array<bool, 4> saturated = plant_.drives.Command(out_.torque);
  applied_ = plant_.drives.Step();
  AddTracking(constants_, t, error, out_.torque, out_.jacobian_sigma_min, &sums_);
  AddDeploymentControl(t, out_.torque, saturated, x.q[2], PlatformTwist(scenario_.plant, x.v)[1],
                       &sums_);
  if (trace != nullptr) {
    TraceRow row;
    FillTraceRow(t, x, task, in_, error, out_, force_.At(k_ * substeps_), applied_, saturated,
                 &row);
    trace->Append(row);
  }
  return EndControlStep(StopCode(constants_, error, sums_));
}

bool ClosedLoopRun::EndNonFinite() {
  result_.status = RunStatus::kDiverged;
  result_.divergence = DivergenceReason::kNonFiniteState;
  return false;
}

bool ClosedLoopRun::EndControlStep(double stop_code) {
  result_.steps = k_ + 1;
  if (stop_code == 0.0) return true;
  if (stop_code == 1.0) {
    result_.status = RunStatus::kDiverged;
    result_.divergence = DivergenceReason::kErrorBound;
    return false;
  }
  result_.status = RunStatus::kFailed;
  result_.failure = stop_code == 2.0   ? FailureReason::kTrackingError
                    : stop_code == 3.0 ? FailureReason::kSaturation
                                       : FailureReason::kHeading;
  return false;
}

void ClosedLoopRun::BeginSubstep(long j, Eigen::Vector4d* torque, Eigen::Vector2d* force) {
  *torque = j == 0 ? applied_ : plant_.drives.Step();
  AddAppliedTorque(constants_, *torque, &sums_);
  SubstepForce(force);
}

void ClosedLoopRun::SubstepForce(Eigen::Vector2d* force) {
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
  result_.metrics = FinishRunMetrics(constants_, sums_);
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
