// Hardware dimensions of a perturbation spec: every draw lies in its range and scales all the
// values of its quantity by one factor (an infinite limit and a zero lag stay so); a latency list
// draws only listed values, evenly under LHS; hardware draws are reproducible and independent of
// the other dimensions (and do not change theirs); a run's controller knows the run's torque
// limits; bad specs are refused with the field, the value and the rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "src/batch/batch_runner.h"
#include "src/batch/plant_perturbation.h"
#include "src/control/controller.h"
#include "src/sim/controller_for_plant.h"

namespace adrc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

PlantHardware RobotHardware() {
  PlantHardware h;
  h.actuators.torque_limit = {20, 20, 15, kInf};
  h.actuators.lag = {0.002, 0.002, 0.0, 0.0};
  h.sensors.q_noise = {1e-4, 1e-4, 1e-3, 0.0, 1e-3};
  h.sensors.v_noise = {1e-3, 1e-3, 1e-3, 1e-3};
  return h;
}

PerturbationSpec HardwareSpec() {
  PerturbationSpec spec;
  spec.hardware.scaled = {{"torque_limit", PerturbationKind::kUniform, 20.0},
                          {"lag", PerturbationKind::kNormal, 10.0},
                          {"q_noise", PerturbationKind::kUniform, 50.0}};
  spec.hardware.latencies = {0.0, 0.001, 0.002};
  return spec;
}

TEST(HardwarePerturbation, DrawsLieInTheirRangesAndScaleAllValuesByOneFactor) {
  const PerturbationSpec spec = HardwareSpec();
  ASSERT_EQ(ValidatePerturbationSpec(spec), "");
  const PlantHardware nominal = RobotHardware();
  const int n = 60;
  const auto runs = SamplePerturbations(spec, ModelParams{}, nominal, n, 5, SamplingMethod::kLhs);
  std::map<double, int> latency_count;
  for (const PerturbationSample& s : runs) {
    ASSERT_TRUE(s.hardware);
    ASSERT_EQ(s.hardware_relative.size(), 3u);
    const double f_tau = 1.0 + s.hardware_relative[0];
    const double f_lag = 1.0 + s.hardware_relative[1];
    const double f_q = 1.0 + s.hardware_relative[2];
    EXPECT_GE(s.hardware_relative[0], -0.2);
    EXPECT_LT(s.hardware_relative[0], 0.2);
    EXPECT_LE(std::abs(s.hardware_relative[1]), 0.1 * kNormalTruncation + 1e-12);
    EXPECT_GE(s.hardware_relative[2], -0.5);
    EXPECT_LT(s.hardware_relative[2], 0.5);
    const ActuatorConfig& a = s.hardware->actuators;
    for (std::size_t i = 0; i < 3; ++i)
      EXPECT_EQ(a.torque_limit[i], nominal.actuators.torque_limit[i] * f_tau);
    EXPECT_EQ(a.torque_limit[3], kInf);  // no limit stays no limit
    EXPECT_EQ(a.lag[0], 0.002 * f_lag);
    EXPECT_EQ(a.lag[1], 0.002 * f_lag);
    EXPECT_EQ(a.lag[2], 0.0);  // a zero lag stays zero
    for (std::size_t j = 0; j < 5; ++j)
      EXPECT_EQ(s.hardware->sensors.q_noise[j], nominal.sensors.q_noise[j] * f_q);
    EXPECT_EQ(s.hardware->sensors.v_noise, nominal.sensors.v_noise);  // not perturbed
    EXPECT_EQ(a.rate_limit, nominal.actuators.rate_limit);
    ASSERT_TRUE(s.latency);
    EXPECT_EQ(s.hardware->sensors.latency, *s.latency);
    ++latency_count[*s.latency];
    EXPECT_EQ(s.plant.m0, ModelParams{}.m0);  // the dynamics are not touched
  }
  // Only listed values, each on a third of the LHS strata.
  ASSERT_EQ(latency_count.size(), 3u);
  for (const double l : spec.hardware.latencies) EXPECT_EQ(latency_count[l], n / 3) << l;
}

TEST(HardwarePerturbation, ALatencyListDrawsOnlyListedValues) {
  PerturbationSpec spec;
  spec.hardware.latencies = {0.002, 0.005};
  const auto runs =
      SamplePerturbations(spec, ModelParams{}, PlantHardware{}, 400, 9, SamplingMethod::kRandom);
  int first = 0;
  for (const PerturbationSample& s : runs) {
    ASSERT_TRUE(s.latency);
    ASSERT_TRUE(*s.latency == 0.002 || *s.latency == 0.005) << *s.latency;
    first += *s.latency == 0.002;
    EXPECT_TRUE(s.hardware_relative.empty());
  }
  EXPECT_GT(first, 150);  // uniform over the two: 200 ± 10 expected
  EXPECT_LT(first, 250);
}

TEST(HardwarePerturbation, OneActuatorsLimitAloneChanges) {
  PerturbationSpec spec;
  spec.hardware.scaled = {{"torque_limit.tau_1", PerturbationKind::kUniform, 30.0}};
  const PlantHardware nominal = RobotHardware();
  const auto runs = SamplePerturbations(spec, ModelParams{}, nominal, 20, 1, SamplingMethod::kLhs);
  for (const PerturbationSample& s : runs) {
    const auto& t = s.hardware->actuators.torque_limit;
    EXPECT_EQ(t[0], 20.0);
    EXPECT_EQ(t[1], 20.0);
    EXPECT_EQ(t[2], 15.0 * (1.0 + s.hardware_relative[0]));
    EXPECT_NE(t[2], 15.0);
    EXPECT_EQ(t[3], kInf);
  }
}

TEST(HardwarePerturbation, DrawsAreReproducibleAndIndependentOfTheOtherDimensions) {
  const PlantHardware nominal = RobotHardware();
  PerturbationSpec masses;
  masses.parameters = {{"m0", PerturbationKind::kUniform, 20.0}};
  PerturbationSpec both = HardwareSpec();
  both.parameters = masses.parameters;
  const auto a = SamplePerturbations(both, ModelParams{}, nominal, 30, 3, SamplingMethod::kLhs);
  const auto b = SamplePerturbations(both, ModelParams{}, nominal, 30, 3, SamplingMethod::kLhs);
  const auto hw =
      SamplePerturbations(HardwareSpec(), ModelParams{}, nominal, 30, 3, SamplingMethod::kLhs);
  const auto m = SamplePerturbations(masses, ModelParams{}, nominal, 30, 3, SamplingMethod::kLhs);
  const auto other = SamplePerturbations(both, ModelParams{}, nominal, 30, 4, SamplingMethod::kLhs);
  EXPECT_NE(a[0].hardware_relative, other[0].hardware_relative);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].hardware_relative, b[i].hardware_relative);
    EXPECT_EQ(a[i].latency, b[i].latency);
    EXPECT_EQ(a[i].hardware_relative, hw[i].hardware_relative);  // masses do not move them
    EXPECT_EQ(a[i].latency, hw[i].latency);
    EXPECT_EQ(a[i].relative, m[i].relative);  // and they do not move the masses
    EXPECT_FALSE(m[i].hardware);              // no hardware dimension: the scenario's stays
  }
}

TEST(HardwarePerturbation, ApplyAndReplayGiveTheSampledHardware) {
  Scenario base = PaperScenario();
  base.hardware = RobotHardware();
  const auto runs =
      SamplePerturbations(HardwareSpec(), base.plant, base.hardware, 4, 2, SamplingMethod::kLhs);
  const Scenario s = ApplyPerturbation(base, runs[2]);
  EXPECT_EQ(s.hardware.actuators.torque_limit, runs[2].hardware->actuators.torque_limit);
  EXPECT_EQ(s.hardware.sensors.latency, *runs[2].latency);
  EXPECT_EQ(ValidateScenario(s), "");
  // A replay rebuilds it from the recorded draws to the same bits.
  const PlantHardware again = PerturbedHardware(HardwareSpec().hardware, base.hardware,
                                                runs[2].hardware_relative, runs[2].latency);
  EXPECT_EQ(again.actuators.torque_limit, s.hardware.actuators.torque_limit);
  EXPECT_EQ(again.actuators.lag, s.hardware.actuators.lag);
  EXPECT_EQ(again.sensors.q_noise, s.hardware.sensors.q_noise);
}

TEST(HardwarePerturbation, ABatchRunsEachRunOnItsOwnLimitsAsASingleRunDoes) {
  Scenario base = PaperScenario();
  base.simulation.duration = 0.3;
  base.hardware.actuators.torque_limit = {20, 20, 15, 15};
  PerturbationSpec spec;
  spec.hardware.scaled = {{"torque_limit", PerturbationKind::kUniform, 60.0}};
  const auto runs =
      SamplePerturbations(spec, base.plant, base.hardware, 3, 1, SamplingMethod::kLhs);
  const BatchRunner runner(1);
  const std::vector<RunResult> batch = runner.Run(base, base.controller, runs);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const Scenario s = ApplyPerturbation(base, runs[i]);
    auto controller = MakeControllerForPlant(s.controller, s.nominal, s.hardware);
    const RunResult single = RunClosedLoop(s, *controller, runs[i].seed);
    EXPECT_EQ(batch[i].metrics.sum.itae, single.metrics.sum.itae) << i;
    for (std::size_t a = 0; a < 4; ++a) {
      EXPECT_LE(batch[i].metrics.deployment.actuator[a].peak_applied,
                s.hardware.actuators.torque_limit[a]);
    }
  }
}

PerturbationSpec Scaled(const std::string& name, double percent,
                        PerturbationKind kind = PerturbationKind::kUniform) {
  PerturbationSpec spec;
  spec.hardware.scaled = {{name, kind, percent}};
  return spec;
}

TEST(HardwarePerturbation, BadSpecsAreRefusedWithThePathTheValueAndTheRule) {
  EXPECT_EQ(ValidatePerturbationSpec(Scaled("torque_limit.tau_2", 90)), "");
  const std::string unknown = ValidatePerturbationSpec(Scaled("torque_limits", 10));
  EXPECT_NE(unknown.find("hardware.scaled[0].name = \"torque_limits\": unknown hardware quantity "
                         "(did you mean \"torque_limit\"?); allowed: torque_limit,"),
            std::string::npos)
      << unknown;
  EXPECT_NE(ValidatePerturbationSpec(Scaled("q_noise.tau_l", 10)).find("unknown"),
            std::string::npos);
  const std::string negative = ValidatePerturbationSpec(Scaled("lag", -5));
  EXPECT_NE(negative.find("hardware.scaled[0].percent = -5: must be in (0, 90]"), std::string::npos)
      << negative;
  EXPECT_NE(ValidatePerturbationSpec(Scaled("v_noise", 40, PerturbationKind::kNormal))
                .find("percent = 40: must be in (0, 30] for a normal perturbation"),
            std::string::npos);
  PerturbationSpec overlap = Scaled("torque_limit", 10);
  overlap.hardware.scaled.push_back({"torque_limit.tau_2", PerturbationKind::kUniform, 5});
  EXPECT_NE(ValidatePerturbationSpec(overlap).find(
                "hardware.scaled[1].name = \"torque_limit.tau_2\": scales a value that "
                "hardware.scaled[0] (\"torque_limit\") scales too"),
            std::string::npos);
  PerturbationSpec latency;
  latency.hardware.latencies = {0.001, -0.001};
  EXPECT_NE(ValidatePerturbationSpec(latency).find("hardware.latency[1] = -0.001: must be >= 0"),
            std::string::npos);
}

TEST(HardwarePerturbation, ASpecTheScenarioCannotTakeIsRefused) {
  Scenario s = PaperScenario();  // ideal hardware, control period 1 ms
  const std::string none = ValidatePerturbationForScenario(Scaled("torque_limit", 10), s);
  EXPECT_NE(none.find("hardware.scaled[0].name = \"torque_limit\": its value in the scenario's "
                      "plant ($.plant.actuators.torque_limit) is none (no limit)"),
            std::string::npos)
      << none;
  EXPECT_NE(ValidatePerturbationForScenario(Scaled("lag.tau_2", 10), s)
                .find("($.plant.actuators.lag[3]) is 0"),
            std::string::npos);
  EXPECT_NE(ValidatePerturbationForScenario(Scaled("q_noise", 10), s)
                .find("($.plant.sensors.q.noise) is 0"),
            std::string::npos);
  s.hardware = RobotHardware();
  EXPECT_EQ(ValidatePerturbationForScenario(HardwareSpec(), s), "");
  PerturbationSpec latency;
  latency.hardware.latencies = {0.001, 0.0015};
  const std::string half = ValidatePerturbationForScenario(latency, s);
  EXPECT_NE(half.find("hardware.latency[1] = 0.0015: must be a whole number of control periods"),
            std::string::npos)
      << half;
  latency.hardware.latencies = {1.0};
  EXPECT_NE(ValidatePerturbationForScenario(latency, s).find("at most 64 control periods"),
            std::string::npos);
}

}  // namespace
}  // namespace adrc
