#pragma once
// Closed-loop simulation of one scenario with one controller: fixed-step RK4 on the plant
// state (q, v) with the applied torque held over each plant step and the disturbance force
// held over its own interval.
//
//   plant:       q̇ = S(q) v,  Mr(q) v̇ = τ_a + J_a(q)ᵀ F(t) − h(q, v)     (true parameters)
//   controller:  τ_c,k = controller(q̃_k, ṽ_k, X_d(t_k), Ẋ_d(t_k), Ẍ_d(t_k))  every h_c seconds
//   q̃, ṽ:        what the sensors report (SensorModel: noise, bias, encoders, sampling, latency)
//   τ_a:         what the drives apply of τ_c (ActuatorModel: limits, rate, lag, delay)
// The wheel angles (for encoder velocities) are integrated by the trapezoidal rule per plant step.
//
// A run is a pure function of (scenario, controller config, seed): Run() allocates nothing
// per step and never throws. A non-finite state or an error beyond the divergence bound ends
// the run as kDiverged, a tripped failure criterion (failure_criteria.h) as kFailed, both with
// the metrics so far.

#include <cstdint>
#include <string_view>

#include "src/control/controller.h"
#include "src/sim/plant_step.h"
#include "src/sim/run_metrics.h"
#include "src/sim/scenario.h"

namespace adrc {

enum class RunStatus { kCompleted, kDiverged, kInterrupted, kFailed };
std::string_view RunStatusName(RunStatus status);

/// Why a diverged run stopped.
enum class DivergenceReason { kNone, kNonFiniteState, kErrorBound };
std::string_view DivergenceReasonName(DivergenceReason reason);

/// The plant state (q, v).
using PlantState = PlantStateOf<double>;

/// One control step, as handed to a TraceSink (one trace.csv row).
struct TraceRow {
  double time = 0.0;
  PlantState state;      ///< true state at t_k
  Eigen::Vector4d task;  ///< X(q) true
  TaskSample reference;
  Eigen::Vector4d error;            ///< X_d − X
  ControllerOutput control;         ///< τ_c (the command), u, ESO states, b1, b2, σ_min
  Eigen::Vector2d disturbance;      ///< F at t_k [N]
  SensorReading measured;           ///< what the controller saw at t_k
  Eigen::Vector4d applied_torque;   ///< τ_a over the first plant step of the period [N·m]
  std::array<bool, 4> saturated{};  ///< |τ_c,i| at or beyond the drive's limit
};

/// Receives every control step of a run (for traces). Not called when no sink is given.
class TraceSink {
 public:
  virtual ~TraceSink() = default;
  virtual void Append(const TraceRow& row) = 0;
};

struct RunResult {
  RunStatus status = RunStatus::kCompleted;
  DivergenceReason divergence = DivergenceReason::kNone;
  FailureReason failure = FailureReason::kNone;
  RunMetrics metrics;
  std::uint64_t seed = 0;
  long steps = 0;  ///< control steps completed
  PlantState final_state;
};

/// q0 at rest at X_d(0) (see InitialStateConfig); returns the plant state. With a smooth
/// start X_d^s(0) = X_d(0) and the headings follow the direction of X_d'(0), which the warped
/// reference leaves in (its own velocity is 0 at t = 0).
PlantState InitialStateAtReference(const ModelParams& model, const TaskTrajectory& trajectory,
                                   double heading);
PlantState ResolveInitialState(const Scenario& scenario);

/// Plant derivative: (q̇, v̇) for state (q, v), torque τ and end-effector force F.
void PlantDerivative(const ModelParams& p, const PlantState& x, const Eigen::Vector4d& torque,
                     const Eigen::Vector2d& force, PlantState* dx);

/// One RK4 step of length h with τ and F held.
void Rk4Step(const ModelParams& p, double h, const Eigen::Vector4d& torque,
             const Eigen::Vector2d& force, PlantState* x);

/// Runs one closed loop. `controller` is Reset() first. `stop` (may be null) is polled once per
/// control step; when it becomes true the run ends with Status::kInterrupted.
RunResult RunClosedLoop(const Scenario& scenario, Controller& controller, std::uint64_t seed,
                        TraceSink* trace = nullptr, const volatile bool* stop = nullptr);

}  // namespace adrc
