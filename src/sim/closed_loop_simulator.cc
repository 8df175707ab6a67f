#include "src/sim/closed_loop_simulator.h"

#include <cmath>
#include <numbers>

#include "src/model/instruction_set.h"
#include "src/model/mobile_manipulator.h"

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

void PlantDerivative(const ModelParams& p, const PlantState& x, const Eigen::Vector4d& torque,
                     const Eigen::Vector2d& force, PlantState* dx) {
  PlantDerivativeOf(p, ReducedDynamicsConstants<double>(p), x, torque, force, dx);
}

// The four derivatives, the dynamics and the solve inlined into one body (no calls, fewer
// stores), compiled for this CPU's instruction set (about 10 % faster with AVX-512 than with
// the baseline's SSE2; the same operations in the same order, so the same bits).
void Rk4Step(const ModelParams& p, double h, const Eigen::Vector4d& torque,
             const Eigen::Vector2d& force, PlantState* x) {
  RunForInstructionSet(ThisCpuInstructionSet(), [&] {
    Rk4StepOf(p, ReducedDynamicsConstants<double>(p), h, torque, force, x);
  });
}

}  // namespace adrc
