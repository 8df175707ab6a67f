// The main job, scripts/main-job.sh, end to end on a short robot scenario with tiny budgets: both
// controllers tuned with the same job, the paired study of the two tuned sets with the
// deployment comparison, and exports that carry the robot's torque limits; run again, it
// keeps the finished tunes and gives the same report.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/cli_test_util.h"

namespace adrc {
namespace {

using nlohmann::json;
using namespace cli_test;  // NOLINT(build/namespaces)

TEST(MainJob, TunesBothControllersThePairsThemAndExportsWithTheRobotsLimits) {
  const TempDir dir;
  json robot = ReadJson(SourceDir() / "scenarios/robot.json");
  robot["simulation"]["duration"] = 4;
  WriteFile(dir / "robot.json", robot.dump());
  const std::string job = "bash " + Quote(SourceDir() / "scripts/main-job.sh") + " --scenario " +
                          Quote(dir / "robot.json") + " --out " + Quote(dir / "job") + " --adrc " +
                          AdrcBinary() + " --budget 3 --train-seeds 2 --validate-seeds 2 --runs 6";
  const CommandResult r = RunShell(dir, job);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(Contains(r.out, {"paired on the same runs", "peak torque after 2 s",
                               "torque TV, max drive", "saturation, max drive"}));

  // The same job for both: budget, runs, seeds, perturbation.
  const json a = ReadJson(dir / "job/tune-fuzzy-adrc/job.json");
  const json b = ReadJson(dir / "job/tune-adrc/job.json");
  for (const char* key : {"budget", "train_seeds", "validate_seeds", "seed", "perturbation"}) {
    ASSERT_TRUE(a.contains(key)) << key;
    EXPECT_EQ(a[key], b[key]) << key;
  }
  const json report = ReadJson(dir / "job/robustness/report.json");
  ASSERT_EQ(report["controllers"].size(), 2u);
  const json& adrc = report["controllers"][1];
  EXPECT_EQ(adrc["controller"], "adrc");
  EXPECT_TRUE(Contains(adrc["gains_file"].get<std::string>(), {"tune-adrc/gains.json"}));
  for (const char* m : {"peak_after_start", "total_variation", "saturation"}) {
    EXPECT_EQ(adrc["deployment_vs_reference"][m]["vs_reference"]["n_decided"], 6) << m;
    EXPECT_TRUE(adrc["deployment_vs_reference"][m]["vs_reference"]["ci95"].is_array()) << m;
  }
  // The exports carry the robot's limits, from the scenario the gains run on.
  const std::string yaml = ReadFile(dir / "job/export/adrc.yaml");
  EXPECT_TRUE(Contains(yaml, {"linearization.torque_limit: [10.0, 10.0, 5.0, 15.0]"})) << yaml;
  EXPECT_TRUE(Contains(ReadFile(dir / "job/export/fuzzy-adrc.h"),
                       {"torque_limit[2] = 5.0;", "torque_limit[3] = 15.0;"}));

  // Again: the finished tunes are kept, the study gives the same bytes.
  const std::string before = ReadFile(dir / "job/robustness/report.json");
  const CommandResult again = RunShell(dir, job);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_TRUE(Contains(again.out, {"holds a finished tune"}));
  EXPECT_EQ(ReadFile(dir / "job/robustness/report.json"), before);
}

}  // namespace
}  // namespace adrc
