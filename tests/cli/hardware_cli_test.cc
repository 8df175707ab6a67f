// The hardware stays the plant's whatever the command line: --gains and --model leave
// scenario.plant and scenario.hardware untouched and the run's applied torque within the plant's
// limits; a gain set tuned on other hardware prints exactly one warning line on simulate,
// compare and robustness (none for the same hardware or a gain set without a record); export
// without --scenario takes the limits the gain set was tuned on; a hardware perturbation the
// scenario cannot take is refused by robustness with exit code 2.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "src/cli/cli_common.h"
#include "src/control/controller.h"
#include "src/io/inputs/gain_set_json.h"
#include "src/io/inputs/hardware_provenance.h"
#include "src/io/inputs/model_file_json.h"
#include "src/io/inputs/plant_hardware_json.h"
#include "src/io/inputs/scenario_json.h"
#include "src/sim/controller_for_plant.h"
#include "tests/cli/cli_test_util.h"

namespace adrc {
namespace {

using nlohmann::json;
using namespace cli_test;  // NOLINT(build/namespaces)

// scenarios/paper.json shortened, with 20/20/15/15 N·m limits, a 2 ms wheel lag and noise.
fs::path HardwareScenario(const TempDir& dir, double duration = 0.5) {
  json j = ReadJson(SourceDir() / "scenarios/paper.json");
  j["simulation"]["duration"] = duration;
  j["name"] = "hardware";
  j["plant"]["actuators"] = {{"torque_limit", {20, 20, 15, 15}}, {"lag", {0.002, 0.002, 0, 0}}};
  j["plant"]["sensors"] = {{"q", {{"noise", 1e-4}}}, {"v", {{"noise", 1e-3}}}};
  const fs::path p = dir / "hardware.json";
  WriteFile(p, j.dump(2));
  return p;
}

// An adrc gain set, with a provenance.hardware record of `tuned_on` if given.
fs::path GainFile(const TempDir& dir, const std::string& name,
                  const std::optional<PlantHardware>& tuned_on) {
  GainSet g;
  g.controller = PaperScenario().controller;
  g.controller.kind = ControllerKind::kAdrc;
  if (tuned_on) g.provenance["hardware"] = HardwareProvenanceJson(*tuned_on);
  const fs::path p = dir / name;
  WriteFile(p, GainSetToJson(g).dump(2));
  return p;
}

int Count(const std::string& text, const std::string& part) {
  int n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) {
    ++n;
  }
  return n;
}

TEST(HardwareCli, GainsAndModelNeverChangeThePlantAndItsLimitsHold) {
  TempDir dir;
  const std::string scenario = HardwareScenario(dir, 1.0).string();
  const Scenario plain = LoadScenarioFile(scenario);
  const fs::path gains = GainFile(dir, "gains.json", PlantHardware{});
  ModelParams heavier = plain.nominal;
  heavier.m0 *= 1.3;
  WriteFile(dir / "model.json", ModelFileText(heavier, "heavier"));

  Scenario s = cli::LoadScenarioForRun(scenario, std::string("adrc"), gains.string());
  cli::ApplyModelFile((dir / "model.json").string(), &s);
  EXPECT_EQ(s.controller.kind, ControllerKind::kAdrc);
  EXPECT_EQ(s.nominal.m0, heavier.m0);  // the model did reach the controller
  EXPECT_EQ(HardwareHash(s.hardware), HardwareHash(plain.hardware));
  EXPECT_EQ(ActuatorsToJson(s.hardware.actuators), ActuatorsToJson(plain.hardware.actuators));
  EXPECT_EQ(SensorsToJson(s.hardware.sensors), SensorsToJson(plain.hardware.sensors));
  EXPECT_EQ(ModelParamsToJson(s.plant), ModelParamsToJson(plain.plant));

  auto controller = MakeControllerForPlant(s.controller, s.nominal, s.hardware);
  const RunResult r = RunClosedLoop(s, *controller, s.seed);
  bool saturated = false;
  for (std::size_t i = 0; i < 4; ++i) {
    const ActuatorMetrics& a = r.metrics.deployment.actuator[i];
    EXPECT_LE(a.peak_applied, plain.hardware.actuators.torque_limit[i]) << i;
    saturated = saturated || a.saturation_fraction > 0.0;
  }
  EXPECT_TRUE(saturated);  // not vacuous: the start asks for more than the drives give
}

TEST(HardwareCli, TheWarningAppearsOnceExactlyWhenTheHardwareDiffers) {
  TempDir dir;
  const fs::path scenario = HardwareScenario(dir);
  const Scenario s = LoadScenarioFile(scenario.string());
  const std::string other = Quote(GainFile(dir, "other.json", PlantHardware{}));
  const std::string same = Quote(GainFile(dir, "same.json", s.hardware));
  const std::string none = Quote(GainFile(dir, "none.json", std::nullopt));
  const std::string warning =
      "was tuned on other hardware (ideal (no limits, perfect sensors)); "
      "this scenario's plant has " +
      HardwareSummary(s.hardware);
  const std::string sim =
      "simulate " + Quote(scenario) + " --no-figures --out " + Quote(dir / "sim") + " --gains ";
  const CommandResult r_other = RunAdrc(dir, sim + other);
  ASSERT_EQ(r_other.exit_code, 0) << r_other.err;
  EXPECT_EQ(Count(r_other.err, "warning:"), 1) << r_other.err;
  EXPECT_EQ(Count(r_other.err, warning), 1) << r_other.err;
  EXPECT_NE(r_other.err.find("other.json"), std::string::npos);
  for (const std::string& quiet : {same, none}) {
    const CommandResult r = RunAdrc(dir, sim + quiet);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err.find("tuned on other hardware"), std::string::npos) << r.err;
  }
  const CommandResult compare =
      RunAdrc(dir, "compare " + Quote(scenario) + " --controllers adrc,ladrc --no-figures --out " +
                       Quote(dir / "cmp") + " --gains " + other);
  ASSERT_EQ(compare.exit_code, 0) << compare.err;
  EXPECT_EQ(Count(compare.err, warning), 1) << compare.err;
  const CommandResult robust =
      RunAdrc(dir, "robustness " + Quote(scenario) +
                       " --controllers adrc --runs 2 --quiet --no-figures --out " +
                       Quote(dir / "rob") + " --gains " + other);
  ASSERT_EQ(robust.exit_code, 0) << robust.err;
  EXPECT_EQ(Count(robust.err, warning), 1) << robust.err;
}

TEST(HardwareCli, ExportWithoutAScenarioTakesTheLimitsTheGainsWereTunedOn) {
  TempDir dir;
  const Scenario s = LoadScenarioFile(HardwareScenario(dir).string());
  const std::string gains = Quote(GainFile(dir, "gains.json", s.hardware));
  const CommandResult r = RunAdrc(dir, "export " + gains + " --format cpp-header");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, {"Torque limits: the hardware the gains were tuned on "
                               "($.provenance.hardware of",
                               "torque_limit[2] = 15", "torque_limit[3] = 15"}));
  // --scenario names the robot: its limits win (the paper robot has none).
  const CommandResult paper = RunAdrc(dir, "export " + gains + " --format cpp-header --scenario " +
                                               Quote(SourceDir() / "scenarios/paper.json"));
  ASSERT_EQ(paper.exit_code, 0) << paper.err;
  EXPECT_EQ(paper.out.find("torque_limit[2] = 15"), std::string::npos);
  EXPECT_TRUE(Contains(paper.out, {"$.plant.actuators of"}));
}

TEST(HardwareCli, RobustnessRefusesAHardwarePerturbationTheScenarioCannotTake) {
  TempDir dir;
  const std::string scenario = Quote(HardwareScenario(dir));
  const CommandResult half =
      RunAdrc(dir, "robustness " + scenario + " --runs 2 --perturb latency=0/0.0015 --out " +
                       Quote(dir / "o"));
  EXPECT_EQ(half.exit_code, 2);
  EXPECT_TRUE(Contains(half.err, {"--perturb: hardware.latency[1] = 0.0015: must be a whole "
                                  "number of control periods"}));
  const CommandResult rate =
      RunAdrc(dir, "robustness " + scenario + " --runs 2 --perturb rate_limit=10% --out " +
                       Quote(dir / "o"));
  EXPECT_EQ(rate.exit_code, 2);
  EXPECT_TRUE(Contains(rate.err, {"\"rate_limit\"", "none (no limit)"}));
  EXPECT_FALSE(fs::exists(dir / "o"));
}

}  // namespace
}  // namespace adrc
