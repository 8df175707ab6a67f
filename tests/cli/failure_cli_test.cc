// The failed status and the deployment metrics through the built binary (ADRC_BINARY):
// - simulate: the paper scenario with a 5 N·m joint-2 limit in the plant ends `failed` (a
//   saturation or tracking reason), exit code 3, result.json names the reason and keeps the
//   applied torque within the limit, and the summary says which criterion tripped and when;
// - compare: compare.json holds per controller the failed runs and the deployment metrics'
//   mean and worst over the seeds;
// - robustness: a controller stopped by the heading criterion is counted `failed` and loses
//   every paired run; its runs.json records keep the status and reason, so that --resume gives
//   the same bytes and a replay reproduces the record.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/cli_test_util.h"

namespace adrc {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace cli_test;  // NOLINT(build/namespaces)

constexpr double kJoint2Limit = 5.0;  // [N·m]; holding link 2 needs about 6.9 N·m

// scenarios/paper.json with `edit` applied, written to dir/name.
template <typename Edit>
fs::path PaperWith(const TempDir& dir, const std::string& name, Edit edit) {
  return WriteEditedScenario(dir, "scenarios/paper.json", name, edit);
}

fs::path PaperWithJoint2Limit(const TempDir& dir) {
  return PaperWith(dir, "limit5.json", [](json& j) {
    j["plant"]["actuators"] = {{"torque_limit", {nullptr, nullptr, nullptr, kJoint2Limit}}};
  });
}

bool IsSaturationOrTracking(const json& reason) {
  return reason == "torque saturated longer than the failure bound" ||
         reason == "tracking error beyond the failure bound";
}

TEST(FailureCli, AFiveNmJointTwoLimitOnThePaperPathFailsWithExitCode3) {
  const TempDir dir;
  const fs::path scenario = PaperWithJoint2Limit(dir);
  const CommandResult r =
      RunAdrc(dir, "simulate " + Quote(scenario) + " --no-trace --out " + Quote(dir / "S"));
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  const json j = ReadJson(dir / "S/result.json");
  const json& run = j["run"];
  EXPECT_EQ(run["status"], "failed");
  EXPECT_TRUE(IsSaturationOrTracking(run["failure_reason"])) << run["failure_reason"];
  EXPECT_FALSE(run.contains("divergence_reason"));
  EXPECT_LT(run["steps"].get<long>(), 60000);  // stopped before the end of the 60 s
  // The summary names the criterion and when it tripped.
  const std::string reason = run["failure_reason"];
  EXPECT_TRUE(Contains(r.out, {"failed after", "  failed: " + reason, "at t = "}));
  EXPECT_TRUE(Contains(r.out, {"tau_2", "sat [%]", "heading excursion"}));

  // The plant applied at most the limit on joint 2, and saturated there.
  const json& dep = run["metrics"]["deployment"];
  const json& tau2 = dep["actuators"]["tau_2"];
  EXPECT_LE(tau2["peak_applied"].get<double>(), kJoint2Limit);
  EXPECT_LE(tau2["peak_applied_after_start"].get<double>(), kJoint2Limit);
  EXPECT_GT(tau2["saturation_fraction"].get<double>(), 0.0);
  for (const char* a : {"tau_l", "tau_r", "tau_1"}) {
    EXPECT_EQ(dep["actuators"][a]["saturation_fraction"], 0.0) << a;
  }
  if (run["failure_reason"] == "torque saturated longer than the failure bound") {
    EXPECT_GT(dep["longest_saturation"].get<double>(),
              j["scenario"]["simulation"]["failure"]["saturation_time"].get<double>());
  }
  EXPECT_EQ(run["metrics"]["window"]["start"], 1.0);
  EXPECT_GT(run["metrics"]["window"]["itae"].get<double>(), 0.0);
  EXPECT_LE(run["metrics"]["window"]["itae"].get<double>(),
            run["metrics"]["sum"]["itae"].get<double>());
}

TEST(FailureCli, TheIdealPaperRunCompletesWithItsDeploymentMetrics) {
  const TempDir dir;
  const fs::path scenario =
      PaperWith(dir, "short.json", [](json& j) { j["simulation"]["duration"] = 2; });
  const CommandResult r =
      RunAdrc(dir, "simulate " + Quote(scenario) + " --no-trace --out " + Quote(dir / "S"));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const json run = ReadJson(dir / "S/result.json")["run"];
  EXPECT_FALSE(run.contains("failure_reason"));
  EXPECT_FALSE(Contains(r.out, {"failed:"}));
  const json& dep = run["metrics"]["deployment"];
  for (const char* a : {"tau_l", "tau_r", "tau_1", "tau_2"}) {
    const json& m = dep["actuators"][a];
    EXPECT_EQ(m["saturation_fraction"], 0.0) << a;  // no limit in the plant
    // Ideal drives: what was applied is what was demanded; the peak after the start is lower.
    EXPECT_EQ(m["peak_applied"], m["peak_demanded"]) << a;
    EXPECT_LE(m["peak_applied_after_start"].get<double>(), m["peak_applied"].get<double>());
    EXPECT_LE(m["rms_applied"].get<double>(), m["peak_applied"].get<double>());
    EXPECT_GT(m["total_variation"].get<double>(), 0.0);
  }
  // The wheels' start-up peak (tens of N·m) falls before the window.
  EXPECT_LT(dep["actuators"]["tau_l"]["peak_applied_after_start"].get<double>(),
            0.1 * dep["actuators"]["tau_l"]["peak_applied"].get<double>());
  EXPECT_EQ(run["metrics"]["peak_torque"],
            std::max({dep["actuators"]["tau_l"]["peak_demanded"].get<double>(),
                      dep["actuators"]["tau_r"]["peak_demanded"].get<double>(),
                      dep["actuators"]["tau_1"]["peak_demanded"].get<double>(),
                      dep["actuators"]["tau_2"]["peak_demanded"].get<double>()}));
}

TEST(FailureCli, CompareCountsFailedRunsAndSummarizesTheDeploymentOverTheSeeds) {
  const TempDir dir;
  const fs::path scenario = PaperWithJoint2Limit(dir);
  const CommandResult r = RunAdrc(dir, "compare " + Quote(scenario) +
                                           " --controllers fuzzy-adrc,ladrc --seeds 2 "
                                           "--no-figures --out " +
                                           Quote(dir / "C"));
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  EXPECT_TRUE(Contains(r.out, {"failed", "deployment, mean / worst", "peak t >= t_s"}));
  const json j = ReadJson(dir / "C/compare.json");
  ASSERT_EQ(j["controllers"].size(), 2u);
  for (const json& c : j["controllers"]) {
    SCOPED_TRACE(c["controller"].get<std::string>());
    EXPECT_EQ(c["failed_runs"], 2);
    EXPECT_EQ(c["diverged_runs"], 0);
    const json &mean = c["deployment"]["mean"], &worst = c["deployment"]["worst"];
    for (const char* a : {"tau_l", "tau_r", "tau_1", "tau_2"}) {
      for (const char* f : {"saturation_fraction", "peak_demanded", "peak_applied",
                            "peak_applied_after_start", "rms_applied", "total_variation"}) {
        ASSERT_TRUE(worst["actuators"][a][f].is_number()) << a << f;
        EXPECT_GE(worst["actuators"][a][f].get<double>(), mean["actuators"][a][f].get<double>());
      }
    }
    EXPECT_LE(worst["actuators"]["tau_2"]["peak_applied"].get<double>(), kJoint2Limit);
    EXPECT_GT(mean["actuators"]["tau_2"]["saturation_fraction"].get<double>(), 0.0);
    for (const char* f : {"longest_saturation", "heading_excursion", "peak_heading_rate"}) {
      EXPECT_GE(worst[f].get<double>(), mean[f].get<double>()) << f;
    }
    // The worst over the seeds is the largest of the runs' own values.
    double largest = 0.0;
    for (const json& run : c["runs"]) {
      EXPECT_EQ(run["status"], "failed");
      largest = std::max(
          largest,
          run["metrics"]["deployment"]["actuators"]["tau_1"]["total_variation"].get<double>());
    }
    EXPECT_EQ(worst["actuators"]["tau_1"]["total_variation"], largest);
  }
}

// paper.json shortened to 2 s with a heading bound of 5e-5 rad, which ctc-pd's platform exceeds
// early (about 1e-4 rad) and fuzzy-adrc's stays below (about 2e-5 rad).
std::string RobustnessArgs(const TempDir& dir) {
  const fs::path scenario = PaperWith(dir, "heading.json", [](json& j) {
    j["simulation"]["duration"] = 2;
    j["simulation"]["failure"]["heading_change"] = 5e-5;
  });
  return "robustness " + Quote(scenario) +
         " --controllers fuzzy-adrc,ctc-pd --runs 4 --envelope-runs 1 --perturb masses=10% "
         "--no-figures --quiet --out " +
         Quote(dir / "out");
}

TEST(FailureCli, ARobustnessStudyCountsFailedRunsAndPairsThemAsLosses) {
  const TempDir dir;
  const std::string args = RobustnessArgs(dir);
  const CommandResult r = RunAdrc(dir, args);
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  const json report = ReadJson(dir / "out/report.json");
  const json &fuzzy = report["controllers"][0], &ctc = report["controllers"][1];
  EXPECT_EQ(fuzzy["completed"], 4);
  EXPECT_EQ(fuzzy["failed"], 0);
  EXPECT_EQ(ctc["failed"], 4);
  EXPECT_EQ(ctc["diverged"], 0);
  EXPECT_EQ(ctc["completed"], 0);
  const json& paired = ctc["itae_vs_reference"]["sum"];
  EXPECT_EQ(paired["losses"], 4);
  EXPECT_EQ(paired["n_pairs"], 0);
  EXPECT_EQ(paired["win_fraction"], 0.0);
  EXPECT_EQ(ctc["worst_runs"][0]["status"], "failed");
  EXPECT_EQ(ctc["worst_runs"][0]["failure_reason"], "heading change beyond the failure bound");
  EXPECT_EQ(fuzzy["deployment"]["heading_excursion"]["n"], 4);
  EXPECT_LT(fuzzy["deployment"]["heading_excursion"]["max"].get<double>(), 5e-5);
  EXPECT_TRUE(
      fuzzy["deployment"]["actuators"]["tau_2"]["peak_applied_after_start"]["p95"].is_number());
  const std::string md = ReadFile(dir / "out/report.md");
  EXPECT_TRUE(Contains(md, {"| failed |", "## Deployment",
                            "failed (heading change beyond the failure bound at t = "}));

  // --resume from a batch that lost two runs and one record gives the same bytes.
  const std::string runs = ReadFile(dir / "out/runs.json");
  const std::string report_text = ReadFile(dir / "out/report.json");
  json partial = json::parse(runs);
  partial["partial"] = true;
  json kept = json::array();
  for (json& rec : partial["runs"]) {
    if (rec["index"] == 2) continue;
    if (rec["index"] == 3) rec["results"].erase("fuzzy-adrc");
    EXPECT_EQ(rec["results"]["ctc-pd"]["status"], "failed");
    kept.push_back(rec);
  }
  partial["runs"] = kept;
  WriteFile(dir / "out/runs.json", partial.dump());
  const CommandResult resumed = RunAdrc(dir, args + " --resume");
  EXPECT_EQ(resumed.exit_code, 3) << resumed.err;
  EXPECT_EQ(ReadFile(dir / "out/runs.json"), runs);
  EXPECT_EQ(ReadFile(dir / "out/report.json"), report_text);

  // A failed run replays exactly: its record (status, reason, metrics) is reproduced.
  const std::string command = ctc["worst_runs"][0]["replay"];
  const CommandResult replay = RunAdrc(dir, command.substr(std::string("adrc ").size()) +
                                                " --no-trace --out " + Quote(dir / "replay"));
  EXPECT_EQ(replay.exit_code, 3) << replay.out << replay.err;  // failed, and reproduced
  EXPECT_TRUE(Contains(replay.out, {"reproduces its record exactly", "failed: heading change"}));
  EXPECT_EQ(ReadJson(dir / "replay/result.json")["replay"]["matches_record"], true);
}

}  // namespace
}  // namespace adrc
