// The robustness report files at the io level: report.json carries the statistics of known
// inputs (mean, type-7 quantiles, paired difference and win fraction against the reference);
// report.md puts the figures section where it belongs and names the reference; runs.json reads
// back exactly, and a runs file of another job is refused naming the first field that differs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <tuple>

#include "src/batch/run_record.h"
#include "src/common/atomic_file.h"
#include "src/common/input_error.h"
#include "src/io/inputs/scenario_json.h"
#include "src/io/reports/robustness_report_json.h"
#include "src/io/reports/robustness_report_markdown.h"
#include "src/io/reports/robustness_runs_json.h"

namespace adrc {
namespace {

RunResult Completed(double itae_x) {
  RunResult r;
  r.status = RunStatus::kCompleted;
  r.steps = 100;
  r.metrics.channel[0].itae = itae_x;
  r.metrics.channel[0].max_abs = 0.01 * itae_x;
  r.metrics.duration = 1.0;
  r.metrics.jacobian_sigma_min = 0.5;
  ComputeChannelSum(&r.metrics);
  return r;
}

// Two controllers on five runs: the reference with ITAE 1..5, the other with 2, 1, 4, 3, 10
// (lower on runs 1 and 3: 2 wins of 5; mean difference (1 − 1 + 1 − 1 + 5) / 5 = 1).
RobustnessStudy KnownStudy() {
  RobustnessStudy s;
  s.scenario = LoadScenarioFile("scenarios/paper.json");
  s.scenario_file = "scenarios/paper.json";
  s.base_seed = 40;
  s.bootstrap_resamples = 200;
  s.out_dir = "out/known";
  s.controllers = {{"adrc", s.scenario.controller, ""},
                   {"ctc-pd", s.scenario.controller, "g.json"}};
  s.controllers[1].config.kind = ControllerKind::kCtcPd;
  for (int k = 0; k < 5; ++k) {
    PerturbationSample sample;
    sample.index = k;
    sample.seed = 40 + static_cast<std::uint64_t>(k);
    sample.plant = s.scenario.plant;
    s.samples.push_back(sample);
  }
  s.results = {{Completed(1), Completed(2), Completed(3), Completed(4), Completed(5)},
               {Completed(2), Completed(1), Completed(4), Completed(3), Completed(10)}};
  RobustnessAnalysisOptions options;
  options.worst_runs = 2;
  options.bootstrap_resamples = 200;
  s.analysis = AnalyzeRobustness(s.results, s.samples, s.spec, options);
  return s;
}

// KnownStudy with ctc-pd's runs 0 and 4 failed (saturation after 40 steps, tracking after 20)
// and deployment metrics on every run: peak torque after the start 1 + k on τ2, saturation
// 0.1 k on τ_l, total variation 10 k on τ1, heading excursion 0.01 k (k the run).
RobustnessStudy FailedStudy() {
  RobustnessStudy s = KnownStudy();
  for (auto& runs : s.results) {
    for (std::size_t k = 0; k < runs.size(); ++k) {
      DeploymentMetrics& d = runs[k].metrics.deployment;
      const double x = static_cast<double>(k);
      d.actuator[3].peak_applied_after_start = 1 + x;
      d.actuator[0].saturation_fraction = 0.1 * x;
      d.actuator[2].total_variation = 10 * x;
      d.actuator[1].peak_demanded = 99;  // not recorded, not reported
      d.heading_excursion = 0.01 * x;
    }
  }
  for (const auto& [k, reason, steps] :
       {std::tuple{0, FailureReason::kSaturation, 40L}, {4, FailureReason::kTrackingError, 20L}}) {
    RunResult& r = s.results[1][static_cast<std::size_t>(k)];
    r.status = RunStatus::kFailed;
    r.failure = reason;
    r.steps = steps;
    r.metrics.duration = 0.01 * static_cast<double>(steps);
  }
  RobustnessAnalysisOptions options;
  options.worst_runs = 3;
  options.bootstrap_resamples = 200;
  s.analysis = AnalyzeRobustness(s.results, s.samples, s.spec, options);
  return s;
}

TEST(RobustnessReportJson, CountsFailedRunsPairsThemAsLossesAndSummarizesTheDeployment) {
  const nlohmann::ordered_json j = RobustnessReportJson(FailedStudy());
  const auto& c = j["controllers"][1];
  EXPECT_EQ(c["completed"], 3);
  EXPECT_EQ(c["diverged"], 0);
  EXPECT_EQ(c["failed"], 2);
  EXPECT_EQ(j["controllers"][0]["failed"], 0);
  // Completed runs 1, 2, 3 (ITAE 1, 4, 3 against 2, 3, 4): 2 wins; runs 0 and 4 failed: losses.
  const auto& cmp = c["itae_vs_reference"]["sum"];
  EXPECT_EQ(cmp["n_pairs"], 3);
  EXPECT_EQ(cmp["wins"], 2);
  EXPECT_EQ(cmp["losses"], 3);
  EXPECT_DOUBLE_EQ(cmp["win_fraction"].get<double>(), 0.4);
  // The earlier failure first, with its reason.
  EXPECT_EQ(c["worst_runs"][0]["index"], 4);
  EXPECT_EQ(c["worst_runs"][0]["status"], "failed");
  EXPECT_EQ(c["worst_runs"][0]["failure_reason"], "tracking error beyond the failure bound");
  EXPECT_EQ(c["worst_runs"][1]["failure_reason"], "torque saturated longer than the failure bound");
  EXPECT_FALSE(c["worst_runs"][2].contains("failure_reason"));
  // Statistics over the completed runs 1, 2, 3.
  const auto& dep = c["deployment"];
  EXPECT_EQ(dep["actuators"]["tau_2"]["peak_applied_after_start"]["n"], 3);
  EXPECT_DOUBLE_EQ(dep["actuators"]["tau_2"]["peak_applied_after_start"]["max"].get<double>(), 4);
  EXPECT_DOUBLE_EQ(dep["actuators"]["tau_2"]["peak_applied_after_start"]["mean"].get<double>(), 3);
  EXPECT_DOUBLE_EQ(dep["actuators"]["tau_l"]["saturation_fraction"]["max"].get<double>(), 0.3);
  EXPECT_DOUBLE_EQ(dep["actuators"]["tau_1"]["total_variation"]["p50"].get<double>(), 20);
  EXPECT_DOUBLE_EQ(dep["heading_excursion"]["min"].get<double>(), 0.01);
  const auto& ref = j["controllers"][0]["deployment"];
  EXPECT_DOUBLE_EQ(ref["heading_excursion"]["max"].get<double>(), 0.04);

  const std::string md = RobustnessReportMarkdown(FailedStudy(), "");
  EXPECT_NE(md.find("| `ctc-pd` | 3 | 0 | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("failed (tracking error beyond the failure bound at t = 0.2 s)"),
            std::string::npos);
  EXPECT_NE(md.find("## Deployment"), std::string::npos);
  EXPECT_NE(md.find("| `ctc-pd` | tau_2 | 3 | 3.9 | 4 |"), std::string::npos) << md;
  EXPECT_NE(RobustnessSummaryText(FailedStudy()).find("fail"), std::string::npos);
}

TEST(RobustnessReportJson, HoldsTheStatisticsOfKnownInputs) {
  const nlohmann::ordered_json j = RobustnessReportJson(KnownStudy());
  EXPECT_EQ(j["schema"], kRobustnessReportSchema);
  EXPECT_EQ(j["reference"], "adrc");
  const auto& ref = j["controllers"][0];
  const auto& sum = ref["metrics"]["itae"]["sum"];
  EXPECT_EQ(sum["n"], 5);
  EXPECT_DOUBLE_EQ(sum["mean"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(sum["std"].get<double>(), std::sqrt(2.5));
  EXPECT_DOUBLE_EQ(sum["p5"].get<double>(), 1.2);  // 1 + 0.05 · 4 · (2 − 1)
  EXPECT_DOUBLE_EQ(sum["p50"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(sum["p95"].get<double>(), 4.8);
  EXPECT_DOUBLE_EQ(sum["max"].get<double>(), 5.0);
  EXPECT_EQ(ref["gains_file"], "scenario");
  const auto& other = j["controllers"][1];
  EXPECT_EQ(other["gains_file"], "g.json");
  const auto& cmp = other["itae_vs_reference"]["sum"];
  EXPECT_EQ(cmp["n_pairs"], 5);
  EXPECT_DOUBLE_EQ(cmp["mean_difference"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(cmp["relative_difference"].get<double>(), 1.0 / 3.0);
  EXPECT_EQ(cmp["wins"], 2);
  EXPECT_EQ(cmp["losses"], 3);
  EXPECT_DOUBLE_EQ(cmp["win_fraction"].get<double>(), 0.4);
  // The worst run of ctc-pd is run 4 (ITAE 10), with its replay command.
  EXPECT_EQ(other["worst_runs"][0]["index"], 4);
  EXPECT_EQ(other["worst_runs"][0]["replay"],
            "adrc simulate --replay out/known/runs.json#4 --controller ctc-pd");
}

TEST(RobustnessReportMarkdown, PutsTheFiguresSectionAfterTheSummary) {
  const RobustnessStudy study = KnownStudy();
  const std::string md = RobustnessReportMarkdown(study, "## Figures\n\nFIGURES HERE\n\n");
  const std::size_t summary = md.find("## Summary"), figures = md.find("FIGURES HERE"),
                    sensitivity = md.find("## Sensitivity");
  ASSERT_NE(figures, std::string::npos);
  EXPECT_LT(summary, figures);
  EXPECT_LT(figures, sensitivity);
  EXPECT_NE(md.find("| reference | `adrc` |"), std::string::npos);
  // completed, diverged, failed, mean
  EXPECT_NE(md.find("| `ctc-pd` | 5 | 0 | 0 | 4 |"), std::string::npos);
  const std::string text = RobustnessSummaryText(study);
  EXPECT_NE(text.find("vs adrc"), std::string::npos);
  EXPECT_NE(text.find("+33.3 %"), std::string::npos);
  EXPECT_NE(text.find("40.0 %"), std::string::npos);
}

class RobustnessRunsFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("robustness_runs_file_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    file_ = (dir_ / "runs.json").string();
    WriteFileAtomically(file_, RobustnessRunsJsonText(KnownStudy()));
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
  std::string file_;
};

TEST_F(RobustnessRunsFile, ReadsBackEveryFinishedRunExactly) {
  const RobustnessStudy study = KnownStudy();
  const auto results = LoadFinishedRuns(file_, study);
  ASSERT_EQ(results.size(), 2u);
  for (std::size_t c = 0; c < 2; ++c) {
    for (std::size_t i = 0; i < 5; ++i) {
      EXPECT_TRUE(SameRecord(results[c][i], study.results[c][i])) << c << " " << i;
      EXPECT_EQ(results[c][i].metrics.sum.itae, study.results[c][i].metrics.sum.itae);
    }
  }
}

TEST_F(RobustnessRunsFile, AFailedRunReadsBackWithItsReasonAndGivesTheSameBytes) {
  const RobustnessStudy study = FailedStudy();
  const std::string text = RobustnessRunsJsonText(study);
  WriteFileAtomically(file_, text);
  RobustnessStudy resumed = study;
  resumed.results = LoadFinishedRuns(file_, study);
  for (std::size_t c = 0; c < 2; ++c) {
    for (std::size_t i = 0; i < 5; ++i) {
      EXPECT_TRUE(SameRecord(resumed.results[c][i], study.results[c][i])) << c << " " << i;
    }
  }
  const RunResult& failed = resumed.results[1][0];
  EXPECT_EQ(failed.status, RunStatus::kFailed);
  EXPECT_EQ(failed.failure, FailureReason::kSaturation);
  EXPECT_EQ(failed.metrics.deployment.actuator[3].peak_applied_after_start, 1.0);
  EXPECT_EQ(resumed.results[1][4].failure, FailureReason::kTrackingError);
  EXPECT_EQ(RobustnessRunsJsonText(resumed), text);
  // The record holds the reason and only the recorded deployment fields.
  const nlohmann::json record = RunRecordJson(study.results[1][0]);
  EXPECT_EQ(record["failure_reason"], "torque saturated longer than the failure bound");
  EXPECT_EQ(record["peak_applied_after_start"], nlohmann::json::array({0.0, 0.0, 0.0, 1.0}));
  EXPECT_FALSE(record.contains("peak_demanded"));
  EXPECT_FALSE(record.contains("divergence_reason"));
}

TEST_F(RobustnessRunsFile, AnUnknownFailureReasonIsAMalformedRecord) {
  RobustnessStudy study = FailedStudy();
  std::string text = RobustnessRunsJsonText(study);
  const std::string reason = "torque saturated longer than the failure bound";
  text.replace(text.find(reason), reason.size(), "gremlins");
  WriteFileAtomically(file_, text);
  try {
    LoadFinishedRuns(file_, study);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown failure_reason \"gremlins\""), std::string::npos)
        << e.what();
  }
}

std::string RefusalOf(const std::string& file, const RobustnessStudy& study) {
  try {
    LoadFinishedRuns(file, study);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A tampered record is refused with what is wrong in words, never the JSON library's text.
TEST_F(RobustnessRunsFile, RefusesATamperedRecordSayingWhatIsWrong) {
  const RobustnessStudy study = KnownStudy();
  const nlohmann::json original = nlohmann::json::parse(RobustnessRunsJsonText(study));
  const std::string controller = study.controllers[0].name;
  struct Case {
    const char* what;
    std::function<void(nlohmann::json&)> tamper;
    const char* expected;
  };
  const std::vector<Case> cases = {
      {"no seed", [](nlohmann::json& j) { j["runs"][0].erase("seed"); },
       "$.runs[0]: malformed run record (missing required key \"seed\")"},
      {"run twice", [](nlohmann::json& j) { j["runs"].push_back(j["runs"][0]); },
       "$.runs[5]: malformed run record (index 0: run listed twice)"},
      {"negative duration",
       [&](nlohmann::json& j) { j["runs"][1]["results"][controller]["duration"] = -1.0; },
       "$.runs[1]: malformed run record (duration = -1: must be >= 0)"},
      {"steps as text",
       [&](nlohmann::json& j) { j["runs"][2]["results"][controller]["steps"] = "many"; },
       "$.runs[2]: malformed run record (steps = \"many\": must be an integer >= 0)"},
      {"index out of range", [](nlohmann::json& j) { j["runs"][0]["index"] = 99; },
       "$.runs[0]: malformed run record (index 99 out of range [0, 5))"},
  };
  for (const Case& c : cases) {
    nlohmann::json j = original;
    c.tamper(j);
    WriteFileAtomically(file_, j.dump(2) + "\n");
    const std::string message = RefusalOf(file_, study);
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.what << ": " << message;
    EXPECT_EQ(message.find("json.exception"), std::string::npos) << c.what << ": " << message;
  }
}

TEST_F(RobustnessRunsFile, RefusesTheFileOfAnotherJobNamingTheField) {
  RobustnessStudy other_seed = KnownStudy();
  other_seed.base_seed = 41;
  const std::string seed = RefusalOf(file_, other_seed);
  EXPECT_NE(seed.find("was written by another job: $.base_seed = 40, this job has 41"),
            std::string::npos)
      << seed;
  RobustnessStudy other_sampling = KnownStudy();
  other_sampling.sampling = SamplingMethod::kRandom;
  EXPECT_NE(RefusalOf(file_, other_sampling).find("$.sampling"), std::string::npos);
  RobustnessStudy other_controllers = KnownStudy();
  other_controllers.controllers[1].config.kind = ControllerKind::kLadrc;
  EXPECT_NE(RefusalOf(file_, other_controllers).find("$.controllers differs"), std::string::npos);
  // Paths and gain-set file names may differ: the same job reached another way.
  RobustnessStudy moved = KnownStudy();
  moved.scenario_file = "elsewhere/paper.json";
  moved.controllers[1].gains_file = "copy-of-g.json";
  EXPECT_EQ(RefusalOf(file_, moved), "");
}

TEST_F(RobustnessRunsFile, RefusesAFileThatIsNotARunsFile) {
  WriteFileAtomically(file_, "{\"schema\": \"adrc.robustness/1\"}\n");
  EXPECT_NE(RefusalOf(file_, KnownStudy()).find("not a runs file of adrc robustness"),
            std::string::npos);
}

TEST_F(RobustnessRunsFile, LoadsOneRunForReplayAndRefusesAnUnknownController) {
  const ReplayRun run = LoadReplayRun(file_ + "#3", std::string("ctc-pd"));
  EXPECT_EQ(run.index, 3u);
  EXPECT_EQ(run.seed, 43u);
  EXPECT_EQ(run.controller, "ctc-pd");
  EXPECT_EQ(run.scenario.controller.kind, ControllerKind::kCtcPd);
  EXPECT_EQ(run.record, RunRecordJson(KnownStudy().results[1][3]));
  EXPECT_THROW(LoadReplayRun(file_ + "#3", std::nullopt), InputError);  // two controllers
  EXPECT_THROW(LoadReplayRun(file_ + "#3", std::string("ladrc")), InputError);
  EXPECT_THROW(LoadReplayRun(file_ + "#9", std::string("adrc")), InputError);
}

}  // namespace
}  // namespace adrc
