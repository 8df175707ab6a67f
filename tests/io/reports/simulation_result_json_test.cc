// result.json of `adrc simulate`: the provenance fields as given (null for an absent gains or
// model file), the run and the resolved scenario in their own JSON forms, the scenario's hash,
// and for a replay the replay object and "<runs_file>#<index>" as the scenario file; the
// replay check matches exactly the record of the same result and nothing else.
#include "src/io/reports/simulation_result_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "src/io/inputs/scenario_json.h"
#include "src/io/json/json_writing.h"
#include "src/io/reports/run_result_json.h"

namespace adrc {
namespace {

Scenario PaperScenario() {
  return LoadScenarioFile(
      (std::filesystem::path(ADRC_SOURCE_DIR) / "scenarios/paper.json").string());
}

RunResult SomeResult() {
  RunResult r;
  r.status = RunStatus::kDiverged;
  r.divergence = DivergenceReason::kNonFiniteState;
  r.seed = 17;
  r.steps = 1234;
  r.metrics.channel[1].itae = 0.25;
  r.metrics.sum.rms = 1e-3;
  r.metrics.peak_torque = 40.5;
  return r;
}

TEST(SimulationResultJson, HoldsTheProvenanceTheRunAndTheResolvedScenario) {
  const Scenario scenario = PaperScenario();
  const RunResult result = SomeResult();
  const nlohmann::json j = SimulationResultToJson(
      scenario, result, {"adrc", "scenarios/paper.json", "tuned.json", std::nullopt}, std::nullopt);
  EXPECT_EQ(j["schema"], "adrc.result/1");
  EXPECT_EQ(j["program"], ProgramInfoJson());
  EXPECT_EQ(j["controller"], "adrc");
  EXPECT_EQ(j["scenario_file"], "scenarios/paper.json");
  EXPECT_EQ(j["gains_file"], "tuned.json");
  EXPECT_TRUE(j["model_file"].is_null());
  EXPECT_EQ(j["scenario_hash"], ScenarioHash(scenario));
  EXPECT_EQ(j["run"], RunResultToJson(result));
  EXPECT_EQ(j["run"]["divergence_reason"], "non-finite state");
  EXPECT_EQ(j["scenario"], ScenarioToJson(scenario));
  EXPECT_FALSE(j.contains("replay"));
  EXPECT_EQ(SimulationResultJsonText(scenario, result,
                                     {"adrc", "scenarios/paper.json", "tuned.json", std::nullopt},
                                     std::nullopt),
            DumpJson(j));
}

TEST(SimulationResultJson, AReplayNamesTheRecordedRunAndWhetherItMatched) {
  const Scenario scenario = PaperScenario();
  const ReplayCheck check{"out/rob/runs.json", 3, "ladrc", false};
  const nlohmann::json j =
      SimulationResultToJson(scenario, SomeResult(), {"ladrc", "", std::nullopt, "m.json"}, check);
  EXPECT_EQ(j["scenario_file"], "out/rob/runs.json#3");
  EXPECT_TRUE(j["gains_file"].is_null());
  EXPECT_EQ(j["model_file"], "m.json");
  EXPECT_EQ(j["replay"], (nlohmann::json{{"runs_file", "out/rob/runs.json"},
                                         {"index", 3},
                                         {"controller", "ladrc"},
                                         {"matches_record", false}}));
}

TEST(CheckReplay, MatchesOnlyTheRecordOfTheSameResult) {
  const RunResult result = SomeResult();
  ReplayRun replay;
  replay.runs_file = "runs.json";
  replay.index = 5;
  replay.controller = "adrc";
  replay.record = RunRecordJson(result);
  const ReplayCheck same = CheckReplay(replay, result);
  EXPECT_TRUE(same.matches_record);
  EXPECT_EQ(same.runs_file, "runs.json");
  EXPECT_EQ(same.index, 5u);
  EXPECT_EQ(same.controller, "adrc");
  RunResult other = result;
  other.metrics.channel[1].itae = std::nextafter(0.25, 1.0);  // one ulp off
  EXPECT_FALSE(CheckReplay(replay, other).matches_record);
  other = result;
  other.steps += 1;
  EXPECT_FALSE(CheckReplay(replay, other).matches_record);
}

}  // namespace
}  // namespace adrc
