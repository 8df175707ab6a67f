// `adrc robustness` and `adrc tune` with --perturb-from identified.json, through the built
// binary: the plants come from the file's distribution (the report says so, the runs hold the
// drawn values, m1 not identifiable stays within ±20 % and m0 moves against it), the same bytes
// for --threads 1 and 2; a tune records the distribution in job.json, so --resume needs no other
// file and gives the same gains; bad files and --perturb plant items with it are refused before
// any work (exit 2, the file, the JSON path and what is allowed; no output directory).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/cli_test_util.h"

namespace adrc {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace cli_test;  // NOLINT(build/namespaces)

// scenarios/paper.json shortened to 2 s.
std::string ShortScenario(const TempDir& dir) {
  return Quote(WriteEditedScenario(dir, "scenarios/paper.json", "short.json", [](json& j) {
    j["simulation"]["duration"] = 2.0;
    j["name"] = "short";
  }));
}

// An identified.json in the form adrc identify writes (the keys --perturb-from reads): m0, J0 and
// viscous_1 identified (m0 stands for m0 + m1; viscous_1 at 0 ± 0.01, so about half the draws are
// clipped at 0), m1 not identifiable.
json Identified() {
  return json::parse(R"({
    "schema": "adrc.identification/1",
    "parameters": {
      "m0": {"estimate": 22.5, "std": 0.2, "identifiable": true, "status": "identified",
             "stands_for": "m0 + m1"},
      "m1": {"estimate": 8, "std": null, "identifiable": false, "status": "not_identifiable"},
      "J0": {"estimate": 1.2, "std": 0.03, "identifiable": true, "status": "identified"},
      "viscous_1": {"estimate": 0, "std": 0.01, "identifiable": true, "status": "identified"}},
    "covariance": {"parameters": ["m0", "J0", "viscous_1"],
                   "matrix": [[0.04, -0.003, 0], [-0.003, 0.0009, 0], [0, 0, 0.0001]]},
    "identifiability": {"combinations": [
      {"expression": "m0 + m1", "terms": {"m0": 1, "m1": 1}, "value": 30.5, "std": 0.2}]},
    "model": {}})");
}

std::string WriteIdentified(const TempDir& dir, const json& j, const std::string& name) {
  WriteFile(dir / name, j.dump(2));
  return Quote(dir / name);
}

TEST(PerturbFromCli, RobustnessDrawsThePlantsFromTheFileTheSameAtAnyThreadCount) {
  TempDir dir;
  const std::string args = "robustness " + ShortScenario(dir) +
                           " --controllers fuzzy-adrc,adrc --runs 6 --perturb-from " +
                           WriteIdentified(dir, Identified(), "identified.json") +
                           " --perturb amplitude=2..8 --no-figures --quiet --out " +
                           Quote(dir / "out");
  const auto [one, two] = RunAtOneAndTwoThreads(dir, args, {"out/report.json", "out/runs.json"});
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_TRUE(Contains(one.out, {"plants from", "identified.json (identified) + amplitude=2..8"}));
  const std::string report1 = ReadFile(dir / "out/report.json");
  const std::string runs1 = ReadFile(dir / "out/runs.json");

  EXPECT_TRUE(Contains(ReadFile(dir / "out/report.md"),
                       {"| plants from | the identification", "3 identified parameters",
                        "uniform ±20 % around the file's value: m1"}));
  const json report = json::parse(report1);
  EXPECT_TRUE(Contains(report.at("plants_from"), {"identified.json (FNV-1a "}));
  const json runs = json::parse(runs1);
  EXPECT_EQ(runs.at("parameters"), json::array({"m0", "J0", "viscous_1", "m1"}));
  ASSERT_EQ(runs.at("runs").size(), 6u);
  int frictionless = -1;  // a run whose viscous_1 was clipped at 0
  for (const json& r : runs.at("runs")) {
    const double m0 = r.at("value")[0], j0 = r.at("value")[1], m1 = r.at("value")[3];
    EXPECT_GE(r.at("value")[2], 0.0);
    if (r.at("value")[2] == 0.0) frictionless = r.at("index");
    EXPECT_GE(m1, 0.8 * 8.0);
    EXPECT_LE(m1, 1.2 * 8.0);
    EXPECT_NEAR(m0 + m1, 30.5, 5 * 0.2);  // the combination the data determined
    EXPECT_NEAR(j0, 1.2, 5 * 0.03);
  }
  // A replay rebuilds the drawn plant (a frictionless one too).
  ASSERT_GE(frictionless, 0) << runs1;
  const CommandResult replay = RunAdrc(
      dir, "simulate --replay " +
               Quote((dir / "out/runs.json").string() + "#" + std::to_string(frictionless)) +
               " --controller adrc --no-trace --out " + Quote(dir / "replay"));
  EXPECT_EQ(replay.exit_code, 0) << replay.err;
  EXPECT_TRUE(Contains(replay.out, {"reproduces its record exactly"}));
  // --resume takes the same distribution from another path (the name is provenance), refuses
  // another distribution.
  fs::copy_file(dir / "identified.json", dir / "moved.json");
  std::string resume = args;
  resume.replace(resume.find("identified.json"), 15, "moved.json");
  const CommandResult resumed = RunAdrc(dir, resume + " --resume");
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_TRUE(Contains(resumed.out, {"resuming: 6 of 6 runs finished before"}));
  json other = Identified();
  other["parameters"]["J0"]["estimate"] = 1.25;
  WriteIdentified(dir, other, "moved.json");
  const CommandResult refused = RunAdrc(dir, resume + " --resume");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_TRUE(Contains(refused.err, {"was written by another job: $.perturbation"}));
}

TEST(PerturbFromCli, TuneRecordsTheDistributionSoThatResumeNeedsNoOtherFile) {
  TempDir dir;
  const std::string file = WriteIdentified(dir, Identified(), "identified.json");
  const std::string job = "tune " + ShortScenario(dir) +
                          " --controller ladrc --budget 6 --train-seeds 2 --validate-seeds 2 "
                          "--perturb-from " +
                          file + " --out ";
  const CommandResult a = RunAdrc(dir, job + Quote(dir / "a") + " --threads 1");
  ASSERT_EQ(a.exit_code, 0) << a.err << a.out;
  EXPECT_TRUE(Contains(a.err, {"training runs (plants from", "identified.json (identified))"}));
  const CommandResult b = RunAdrc(dir, job + Quote(dir / "b") + " --threads 2");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const json gains_a = ReadJson(dir / "a/gains.json");
  EXPECT_EQ(gains_a.at("controller"), ReadJson(dir / "b/gains.json").at("controller"));

  const json job_json = ReadJson(dir / "a/job.json");
  EXPECT_EQ(job_json.at("perturbation"), "none");
  EXPECT_EQ(job_json.at("perturb_from").at("covariance"), Identified().at("covariance"));
  fs::remove(dir / "identified.json");
  const CommandResult resumed = RunAdrc(dir, "tune --resume " + Quote(dir / "a"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_TRUE(Contains(resumed.err, {"replaying 6 evaluations"}));
  EXPECT_EQ(ReadJson(dir / "a/gains.json").at("controller"), gains_a.at("controller"));
  EXPECT_EQ(ReadJson(dir / "a/job.json"), job_json);
}

TEST(PerturbFromCli, BadFilesAndPlantItemsWithItAreRefusedBeforeAnyWork) {
  TempDir dir;
  const std::string scenario = ShortScenario(dir);
  json asymmetric = Identified();
  asymmetric["covariance"]["matrix"][1][0] = 0.003;  // [0][1] is -0.003
  json none = Identified();
  none["parameters"]["m0"]["identifiable"] = false;
  none["parameters"]["J0"]["identifiable"] = false;
  none["parameters"]["viscous_1"]["identifiable"] = false;
  none["covariance"] = {{"parameters", json::array()}, {"matrix", json::array()}};
  none["identifiability"]["combinations"] = json::array();
  json coulomb = Identified();
  coulomb["parameters"]["coulomb_1"] = {{"estimate", 0.3}, {"identifiable", false}};
  json not_psd = Identified();
  not_psd["covariance"]["matrix"] = {{0.04, 0.5, 0}, {0.5, 0.0009, 0}, {0, 0, 0.0001}};
  const std::string good = WriteIdentified(dir, Identified(), "good.json");
  const std::pair<std::string, std::string> cases[] = {
      {Quote(dir / "missing.json"), "missing.json: cannot read identified.json"},
      {scenario, "short.json: $.schema = \"adrc.scenario/1\": must be \"adrc.identification/1\""},
      {WriteIdentified(dir, asymmetric, "asym.json"),
       "asym.json: $.covariance.matrix[0][1] = -0.003: must equal covariance.matrix[1][0] = "
       "0.003 (a covariance is symmetric"},
      {WriteIdentified(dir, not_psd, "psd.json"),
       "psd.json: $.covariance.matrix: smallest eigenvalue"},
      {WriteIdentified(dir, none, "none.json"),
       "none.json: $.covariance.parameters = []: no identifiable parameter"},
      {WriteIdentified(dir, coulomb, "coulomb.json"),
       "coulomb.json: $.parameters.coulomb_1: not a parameter of the scenario's plant model"},
      {good + " --perturb masses=10%",
       "--perturb masses=10%: with --perturb-from " + good.substr(1, good.size() - 2) +
           " the plant parameters come from the identification; --perturb may give only "
           "hardware and disturbance items"},
  };
  for (const auto& [arg, message] : cases) {
    for (const std::string command : {"robustness " + scenario + " --runs 2 --no-figures --quiet",
                                      "tune " + scenario + " --controller adrc --budget 2"}) {
      const CommandResult r =
          RunAdrc(dir, command + " --perturb-from " + arg + " --out " + Quote(dir / "out"));
      EXPECT_EQ(r.exit_code, 2) << command << " " << arg << "\n" << r.err;
      EXPECT_TRUE(Contains(r.err, {message})) << command;
      EXPECT_FALSE(fs::exists(dir / "out")) << command << " " << arg;
    }
  }
}

}  // namespace
}  // namespace adrc
