// The closed loop with the robot's hardware in the plant: the drives' limits hold whatever the
// controller asks, a too-weak joint ends the run as failed, the deployment metrics see the start
// apart from the steady tracking, and the heading metrics see a spin.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "src/io/inputs/scenario_json.h"
#include "src/sim/closed_loop_simulator.h"
#include "src/sim/controller_for_plant.h"

namespace adrc {
namespace {

RunResult RunOnce(const Scenario& s, std::uint64_t seed = 1) {
  auto controller = MakeControllerForPlant(s.controller, s.nominal, s.hardware);
  return RunClosedLoop(s, *controller, seed);
}

Scenario Paper(double duration) {
  Scenario s = LoadScenarioFile("scenarios/paper-ahead.json");
  s.simulation.duration = duration;
  return s;
}

TEST(HardwareInTheLoop, TheDrivesLimitTheTorqueWhateverTheControllerAsks) {
  Scenario s = Paper(3.0);
  s.hardware.actuators.torque_limit = {20, 20, 15, 15};
  for (bool known : {false, true}) {
    s.hardware.actuators.known_to_controller = known;
    for (ControllerKind kind : {ControllerKind::kFuzzyAdrc, ControllerKind::kCtcPd}) {
      s.controller.kind = kind;
      const RunResult r = RunOnce(s);
      const DeploymentMetrics& d = r.metrics.deployment;
      for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_LE(d.actuator[i].peak_applied, s.hardware.actuators.torque_limit[i]) << known;
        if (known) EXPECT_LE(d.actuator[i].peak_demanded, s.hardware.actuators.torque_limit[i]);
      }
      // The start-up transient asks for ~40 N·m on the wheels: without knowing the limits the
      // controller demands more than the drives give.
      if (!known) EXPECT_GT(d.actuator[0].peak_demanded, 20.0);
      EXPECT_GT(d.actuator[0].saturation_fraction, 0.0);
    }
  }
}

TEST(HardwareInTheLoop, AJoint2TooWeakToHoldTheArmEndsTheRunAsFailed) {
  // Joint 2 needs about 6.9 N·m to hold link 2 against gravity.
  Scenario s = LoadScenarioFile("scenarios/paper.json");
  s.hardware.actuators.torque_limit = {ActuatorConfig::kNone, ActuatorConfig::kNone,
                                       ActuatorConfig::kNone, 5.0};
  for (ControllerKind kind : {ControllerKind::kFuzzyAdrc, ControllerKind::kAdrc}) {
    s.controller.kind = kind;
    const RunResult r = RunOnce(s);
    EXPECT_EQ(r.status, RunStatus::kFailed);
    EXPECT_TRUE(r.failure == FailureReason::kSaturation ||
                r.failure == FailureReason::kTrackingError);
    EXPECT_LT(r.steps, 60000);
    EXPECT_LE(r.metrics.deployment.actuator[3].peak_applied, 5.0);
  }
  // With every criterion off the same run completes, and shows why it should not have.
  s.simulation.failure = FailureCriteria::Off();
  const RunResult r = RunOnce(s);
  EXPECT_EQ(r.status, RunStatus::kCompleted);
  EXPECT_GT(r.metrics.deployment.actuator[3].saturation_fraction, 0.3);
  EXPECT_GT(r.metrics.sum.max_abs, 0.1);  // the arm droops by more than 10 cm
}

TEST(HardwareInTheLoop, ThePeakAfterTheStartSeesTheSteadyTorqueNotTheStartUpStep) {
  const RunResult r = RunOnce(Paper(10.0));
  const DeploymentMetrics& d = r.metrics.deployment;
  ASSERT_EQ(r.status, RunStatus::kCompleted);
  EXPECT_GT(d.actuator[0].peak_applied, 20.0);             // the start-up step
  EXPECT_LT(d.actuator[0].peak_applied_after_start, 5.0);  // wheels cruising
  EXPECT_GT(d.actuator[3].peak_applied_after_start, 5.0);  // joint 2 holds the arm
  EXPECT_LT(d.actuator[3].peak_applied_after_start, 10.0);
  EXPECT_LT(r.metrics.window.itae, r.metrics.sum.itae);
  EXPECT_GT(r.metrics.window.itae, 0.0);
  for (const ActuatorMetrics& a : d.actuator) {
    EXPECT_EQ(a.saturation_fraction, 0.0);       // no limits
    EXPECT_EQ(a.peak_applied, a.peak_demanded);  // ideal drives
    EXPECT_GT(a.total_variation, 0.0);
  }
}

TEST(HardwareInTheLoop, SensorNoiseRaisesTheTorqueTotalVariation) {
  Scenario s = Paper(5.0);
  s.disturbance.enabled = false;  // else the random force's chatter dominates
  const RunResult quiet = RunOnce(s);
  s.hardware.sensors.q_noise = {1e-4, 1e-4, 1e-4, 1e-4, 1e-4};
  s.hardware.sensors.v_noise = {1e-3, 1e-3, 1e-3, 1e-3};
  const RunResult noisy = RunOnce(s), again = RunOnce(s);
  ASSERT_EQ(noisy.status, RunStatus::kCompleted)
      << FailureReasonName(noisy.failure) << " " << noisy.steps;
  EXPECT_EQ(noisy.metrics.sum.itae, again.metrics.sum.itae);  // a pure function of the seed
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_GT(noisy.metrics.deployment.actuator[i].total_variation,
              2.0 * quiet.metrics.deployment.actuator[i].total_variation);
}

TEST(HardwareInTheLoop, DrivingThePathBackwardsShowsTheSpinAndCanFailOnIt) {
  Scenario s = Paper(8.0);
  s.trajectory.sine[0].slope = -0.5;  // x_a and x_c backwards
  s.trajectory.sine[2].slope = -0.5;
  s.initial_state.heading = 0.0;  // facing +x, the path goes −x
  s.simulation.failure = FailureCriteria::Off();
  const RunResult r = RunOnce(s);
  EXPECT_GT(r.metrics.deployment.heading_excursion, 0.5 * std::numbers::pi);
  EXPECT_GT(r.metrics.deployment.peak_heading_rate, 0.1);
  s.simulation.failure.heading_change = 0.5 * std::numbers::pi;
  const RunResult failed = RunOnce(s);
  EXPECT_EQ(failed.status, RunStatus::kFailed);
  EXPECT_EQ(failed.failure, FailureReason::kHeading);
}

TEST(HardwareInTheLoop, TheFullHardwareModelRunsAndLatencyCostsTracking) {
  Scenario s = Paper(5.0);
  s.hardware.actuators.torque_limit = {20, 20, 15, 15};
  s.hardware.actuators.lag = {0.002, 0.002, 0.002, 0.002};
  s.hardware.actuators.rate_limit = {5000, 5000, 5000, 5000};
  s.hardware.sensors.encoder_counts = {4096, 4096, 16384, 16384};
  s.hardware.sensors.velocity_source = VelocitySource::kEncoder;
  s.hardware.sensors.q_noise = {1e-4, 1e-4, 1e-4, 0, 0};
  const RunResult base = RunOnce(s);
  ASSERT_EQ(base.status, RunStatus::kCompleted) << FailureReasonName(base.failure);
  s.hardware.sensors.latency = 0.003;
  s.hardware.actuators.computation_delay = true;
  const RunResult late = RunOnce(s);
  EXPECT_GT(late.metrics.window.itae, base.metrics.window.itae);
}

}  // namespace
}  // namespace adrc
