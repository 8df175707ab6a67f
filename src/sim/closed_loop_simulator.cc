#include "src/sim/closed_loop_simulator.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <numbers>
#include <sstream>

#include "src/model/mobile_manipulator.h"
#include "src/model/small_linear_solve.h"
#include "src/sim/counter_random.h"
#include "src/sim/disturbance_force.h"
#include "src/sim/robot_plant.h"

namespace adrc {

std::string_view RunStatusName(RunStatus status) {
  switch (status) {
    case RunStatus::kCompleted:
      return "completed";
    case RunStatus::kDiverged:
      return "diverged";
    case RunStatus::kInterrupted:
      return "interrupted";
    case RunStatus::kFailed:
      return "failed";
  }
  return "unknown";
}

std::string_view DivergenceReasonName(DivergenceReason reason) {
  switch (reason) {
    case DivergenceReason::kNone:
      return "none";
    case DivergenceReason::kNonFiniteState:
      return "non-finite state";
    case DivergenceReason::kErrorBound:
      return "tracking error beyond the divergence bound";
  }
  return "unknown";
}

PlantState InitialStateAtReference(const ModelParams& model, const TaskTrajectory& trajectory,
                                   double heading) {
  const TaskSample ref = trajectory.Evaluate(0.0);
  // The directions the reference leaves in: with a smooth start Ẋ_d^s(0) = 0, but
  // Ẋ_d^s = X_d'(s) ṡ with ṡ > 0 just after 0, so the direction is that of X_d'(0).
  const Eigen::Vector4d direction =
      trajectory.smooth_start > 0.0 ? trajectory.EvaluateUnwarped(0.0).velocity : ref.velocity;
  PlantState s;
  const Eigen::Vector2d rel(ref.position[kXa] - ref.position[kXcTask],
                            ref.position[kYa] - ref.position[kYcTask]);
  const Eigen::Vector2d rel_velocity(direction[kXa] - direction[kXcTask],
                                     direction[kYa] - direction[kYcTask]);
  double phi = heading;
  if (!std::isfinite(phi)) {
    const double vx = direction[kXcTask], vy = direction[kYcTask];
    phi = (vx == 0.0 && vy == 0.0) ? 0.0 : std::atan2(vy, vx);
  }
  const double reach = rel.norm();
  double psi;
  if (reach > 1e-9 * model.l2) {
    psi = std::atan2(rel.y(), rel.x());
  } else if (rel_velocity.norm() > 0.0) {
    psi = std::atan2(rel_velocity.y(), rel_velocity.x());  // leave the vertical continuously
  } else {
    psi = phi;
  }
  double theta1 = std::remainder(psi - phi, 2.0 * std::numbers::pi);
  const double theta2 = std::acos(std::min(1.0, reach / model.l2));
  s.q << ref.position[kXcTask], ref.position[kYcTask], phi, theta1, theta2;
  s.v.setZero();
  return s;
}

PlantState ResolveInitialState(const Scenario& scenario) {
  const InitialStateConfig& c = scenario.initial_state;
  if (c.from_reference) {
    return InitialStateAtReference(scenario.plant, scenario.trajectory, c.heading);
  }
  PlantState s;
  for (int i = 0; i < 5; ++i) s.q[i] = c.q[static_cast<std::size_t>(i)];
  for (int i = 0; i < 4; ++i) s.v[i] = c.v[static_cast<std::size_t>(i)];
  return s;
}

namespace {

// PlantDerivative with the parameter products of p precomputed (k = ReducedDynamicsConstants(p)).
// Flattened (the dynamics and the solve inlined, the upper triangle of Mr never stored): the
// same operations in the same order, so the same bits.
[[gnu::flatten]] void PlantDerivativeWith(const ModelParams& p,
                                          const ReducedDynamicsConstants<double>& k,
                                          const PlantState& x, const Eigen::Vector4d& torque,
                                          const Eigen::Vector2d& force, PlantState* dx) {
  const ConfigurationTrig<double> trig = ComputeTrig(x.q);
  const double c = trig.cphi, s = trig.sphi;
  const Eigen::Vector2d force_body(c * force[0] + s * force[1], -s * force[0] + c * force[1]);
  Eigen::Vector4d force_torque;
  const ReducedDynamics<double> dyn =
      ComputeReducedDynamics(p, k, trig, x.v, &force_body, &force_torque);
  // q̇ = S(q) v, written out (S is sparse) with the platform twist (V, ω).
  const Eigen::Vector2d twist = PlatformTwist(p, x.v);
  const double V = twist[0], w = twist[1];
  dx->q << V * c - p.d * w * s, V * s + p.d * w * c, w, x.v[2], x.v[3];
  dx->v = SolveSpd4<double>(dyn.mass, torque - dyn.bias + force_torque);
}

}  // namespace

void PlantDerivative(const ModelParams& p, const PlantState& x, const Eigen::Vector4d& torque,
                     const Eigen::Vector2d& force, PlantState* dx) {
  PlantDerivativeWith(p, ReducedDynamicsConstants<double>(p), x, torque, force, dx);
}

// Flattened as well: the four derivatives inlined into one body (no calls, fewer stores).
[[gnu::flatten]] void Rk4Step(const ModelParams& p, double h, const Eigen::Vector4d& torque,
                              const Eigen::Vector2d& force, PlantState* x) {
  const ReducedDynamicsConstants<double> k(p);  // shared by the four derivatives
  PlantState k1, k2, k3, k4, tmp;
  PlantDerivativeWith(p, k, *x, torque, force, &k1);
  tmp.q = x->q + 0.5 * h * k1.q;
  tmp.v = x->v + 0.5 * h * k1.v;
  PlantDerivativeWith(p, k, tmp, torque, force, &k2);
  tmp.q = x->q + 0.5 * h * k2.q;
  tmp.v = x->v + 0.5 * h * k2.v;
  PlantDerivativeWith(p, k, tmp, torque, force, &k3);
  tmp.q = x->q + h * k3.q;
  tmp.v = x->v + h * k3.v;
  PlantDerivativeWith(p, k, tmp, torque, force, &k4);
  x->q += (h / 6.0) * (k1.q + 2.0 * k2.q + 2.0 * k3.q + k4.q);
  x->v += (h / 6.0) * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v);
}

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

RunResult RunClosedLoop(const Scenario& scenario, Controller& controller, std::uint64_t seed,
                        TraceSink* trace, const volatile bool* stop) {
  const SimulationConfig& sim = scenario.simulation;
  const double hp = sim.plant_step;
  const double hc = scenario.controller.sample_time;
  const long substeps = std::max(1L, RoundToLong(hc / hp));
  const long control_steps = RoundToLong(sim.duration / hc);
  DisturbanceForce force(scenario.disturbance, hp, seed);
  RobotPlant plant(scenario, seed);
  MetricsAccumulator metrics(hc, sim.evaluation_start);
  DeploymentMetricsAccumulator deployment(hc, hp, sim.evaluation_start);

  RunResult result;
  result.seed = seed;
  ControllerInput in;
  ControllerOutput out = NoControllerOutputYet();
  TraceRow row;
  for (long k = 0; k < control_steps; ++k) {
    if (stop != nullptr && *stop) {
      result.status = RunStatus::kInterrupted;
      break;
    }
    const PlantState& x = plant.x;
    const double t = static_cast<double>(k) * hc;
    in.time = t;
    in.reference = scenario.trajectory.Evaluate(t);
    const SensorReading& reading = plant.Measure(k);
    in.q = reading.q;
    in.v = reading.v;
    if (k == 0) controller.Reset(in);
    controller.Compute(in, &out);

    const Eigen::Vector4d task = TaskPosition(scenario.plant, x.q);
    const Eigen::Vector4d error = in.reference.position - task;
    if (!x.q.allFinite() || !x.v.allFinite() || !out.torque.allFinite()) {
      result.status = RunStatus::kDiverged;
      result.divergence = DivergenceReason::kNonFiniteState;
      break;
    }
    const std::array<bool, 4> saturated = plant.drives.Command(out.torque);
    const Eigen::Vector4d applied = plant.drives.Step();
    metrics.Add(t, error, out.torque, out.jacobian_sigma_min);
    deployment.AddControl(t, out.torque, saturated, x.q[2], PlatformTwist(scenario.plant, x.v)[1]);
    if (trace != nullptr) {
      FillTraceRow(t, x, task, in, error, out, force.At(k * substeps), applied, saturated, &row);
      trace->Append(row);
    }
    result.steps = k + 1;
    if (StopsHere(sim, error, deployment, &result)) break;
    for (long j = 0; j < substeps; ++j) {
      const Eigen::Vector4d& tau = j == 0 ? applied : plant.drives.Step();
      deployment.AddApplied(tau);
      plant.Advance(scenario.plant, hp, tau, force.Next());
    }
  }
  if (result.status == RunStatus::kCompleted &&
      (!plant.x.q.allFinite() || !plant.x.v.allFinite())) {
    result.status = RunStatus::kDiverged;
    result.divergence = DivergenceReason::kNonFiniteState;
  }
  result.metrics = metrics.Finish();
  result.metrics.deployment = deployment.Finish();
  result.final_state = plant.x;
  return result;
}

}  // namespace adrc
