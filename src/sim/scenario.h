#pragma once
// A scenario: everything that defines one closed-loop experiment. Filled by the io layer from
// a scenario JSON file (docs/scenario-format.md); the numerical core only reads it.

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "src/control/controller_gains.h"
#include "src/model/model_parameters.h"
#include "src/sim/actuator_model.h"
#include "src/sim/failure_criteria.h"
#include "src/sim/sensor_model.h"
#include "src/trajectory/task_trajectory.h"

namespace adrc {

/// Random force on the end effector: F_x, F_y each uniform in [−amplitude, amplitude] N, held
/// for hold_interval seconds (drawn counter-based from the run's seed, src/sim/counter_random.h).
struct DisturbanceConfig {
  bool enabled = true;
  std::array<double, 2> amplitude = {5.0, 5.0};  ///< [N]
  double hold_interval = 0.01;                   ///< [s], a multiple of the plant step
};

/// Where the run starts. By default at rest at the desired initial position (the paper does
/// not give one): q0 from inverse kinematics of X_d(0) (see InitialStateAtReference), v0 = 0.
struct InitialStateConfig {
  bool from_reference = true;
  std::array<double, 5> q = {0, 0, 0, 0, 0};  ///< used when from_reference is false
  std::array<double, 4> v = {0, 0, 0, 0};
  /// Platform heading φ0 when from_reference; NaN = the direction of the desired platform
  /// velocity at t = 0 (0 rad for the paper).
  double heading = std::numeric_limits<double>::quiet_NaN();
  /// Arm branch when from_reference: θ2 ∈ [0, π/2] ("up", reach in the direction ψ).
  /// At zero reach (the paper's t = 0) ψ points along the desired end-effector velocity
  /// relative to the platform, so the arm leaves the vertical continuously.
};

struct SimulationConfig {
  double duration = 60.0;    ///< [s] (the paper does not say; our choice)
  double plant_step = 1e-3;  ///< RK4 step [s]
  /// A run stops as diverged when any |e_i| exceeds this bound [m] or the state is not finite.
  double divergence_bound = 5.0;
  /// Start of the evaluation window [s]: the window metrics and the peak torque after the start
  /// cover t ≥ evaluation_start (the start-up transient apart).
  double evaluation_start = 1.0;
  FailureCriteria failure;
};

/// The robot's hardware beside its dynamics: drives and sensors. Part of the plant: a gain set
/// never changes it (docs/scenario-format.md#hardware).
struct PlantHardware {
  ActuatorConfig actuators;
  SensorConfig sensors;
};

struct Scenario {
  std::string name;
  std::string description;
  ModelParams plant;       ///< the simulated robot's dynamics
  PlantHardware hardware;  ///< its drives and sensors (ideal in the paper scenarios)
  ModelParams nominal;     ///< the controller's model (may differ from the plant)
  TaskTrajectory trajectory;
  InitialStateConfig initial_state;
  DisturbanceConfig disturbance;
  SimulationConfig simulation;
  ControllerConfig controller;
  std::uint64_t seed = 1;  ///< default disturbance seed
};

/// Limits that keep every run finite (docs/scenario-format.md#limits), checked before any work:
/// the duration [s], the plant steps per control period and the plant steps of a whole run.
inline constexpr double kMaxDuration = 1e5;
inline constexpr double kMaxPlantStepsPerPeriod = 1e4;
inline constexpr double kMaxPlantSteps = 1e9;

/// The one "whole multiple" rule of the scenario's time steps: a / b = n for a whole number
/// n ≥ 1, to within 1e-6 in n (n ≥ 1 − 1e-9). False for non-finite a / b.
bool IsWholeMultiple(double a, double b);

/// Empty when the scenario is consistent, else the first problem as "$.<path> = <value>: …"
/// (docs/scenario-format.md#consistency-rules): the plant, nominal model and controller pass
/// their own validation; plant step, duration and divergence bound are > 0; the control
/// period is a whole multiple of the plant step, the disturbance hold interval too (even when
/// the disturbance is disabled), and the duration a whole multiple of the control period; the
/// trajectory's smooth start is >= 0 and shorter than the duration; the reference stays within
/// the arm's reach of the platform over the whole run; the duration, the plant steps per
/// control period and the run's plant steps are within kMaxDuration, kMaxPlantStepsPerPeriod
/// and kMaxPlantSteps.
std::string ValidateScenario(const Scenario& scenario);

/// The checks of ValidateScenario that involve the controller (its configuration, its sample
/// time against the plant step and the duration), in the same order and words: for a scenario
/// that passed ValidateScenario and then got another controller, this returns exactly what
/// ValidateScenario would, without re-checking the rest (the trajectory's reach, …).
std::string ValidateScenarioController(const Scenario& scenario);

/// The paper's scenario as the struct defaults give it (same as scenarios/paper.json).
Scenario PaperScenario();

}  // namespace adrc
