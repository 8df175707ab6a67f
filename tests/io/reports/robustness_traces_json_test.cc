// envelope-traces.json: the traces of the finished envelope runs of an interrupted study read back
// exactly (so the resumed envelope is the same to the bit); a file of another job, another
// decimation or a malformed one is not used (its runs are simulated again).
#include "src/io/reports/robustness_traces_json.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "src/io/inputs/scenario_json.h"

namespace adrc {
namespace {

namespace fs = std::filesystem;

RobustnessStudyOptions Options() {
  RobustnessStudyOptions o{.runs = 4, .threads = 1, .envelope_runs = 10, .bootstrap = 100};
  o.spec.parameters.push_back({"m0", PerturbationKind::kUniform, 20.0});
  return o;
}

RobustnessStudy Plan(const RobustnessStudyOptions& o) {
  Scenario base = LoadScenarioFile("scenarios/paper.json");
  base.simulation.duration = 0.5;
  std::vector<RobustnessController> controllers(2);
  controllers[0] = {"adrc", base.controller, ""};
  controllers[0].config.kind = ControllerKind::kAdrc;
  controllers[1] = {"ladrc", base.controller, ""};
  controllers[1].config.kind = ControllerKind::kLadrc;
  return PlanRobustnessStudy(base, controllers, o);
}

class TracesFile : public ::testing::Test {
 protected:
  void SetUp() override {
    file_ = fs::temp_directory_path() / ("adrc_traces_" + std::to_string(::getpid()) + ".json");
  }
  void TearDown() override { fs::remove(file_); }
  void Write(const std::string& text) { std::ofstream(file_) << text; }
  fs::path file_;
};

// A study stopped after its first three runs (threads 1: run-major, so runs 0 and 1 of both
// controllers and run 2 of the first).
RobustnessStudy Interrupted(const RobustnessStudyOptions& o) {
  RobustnessStudy study = Plan(o);
  volatile bool stop = false;
  RobustnessStudyHooks hooks;
  hooks.stop = &stop;
  hooks.progress = [&stop](const BatchProgress& p) { stop = stop || p.done == 5; };
  RunRobustnessStudy(o, {}, hooks, &study);
  return study;
}

TEST_F(TracesFile, TheTracesOfTheCompletedRunsReadBackExactly) {
  const RobustnessStudyOptions o = Options();
  const RobustnessStudy study = Interrupted(o);
  ASSERT_TRUE(study.partial);
  std::ostringstream text;
  WriteRobustnessTracesJson(text, study);
  Write(text.str());

  RobustnessStudy resumed = Plan(o);
  std::string why;
  EXPECT_EQ(LoadEnvelopeTraces(file_.string(), &resumed, &why), 5u) << why;
  for (std::size_t c = 0; c < 2; ++c) {
    for (std::size_t i = 0; i < 4; ++i) {
      const bool completed = study.results[c][i].status == RunStatus::kCompleted;
      const auto& have = resumed.envelope_traces[c];
      if (!completed) {
        EXPECT_TRUE(i >= have.size() || have[i].time().empty()) << c << " run " << i;
        continue;
      }
      ASSERT_LT(i, have.size());
      EXPECT_EQ(have[i].time(), study.envelope_traces[c][i].time());
      EXPECT_EQ(have[i].end_effector(), study.envelope_traces[c][i].end_effector());
      EXPECT_EQ(have[i].platform(), study.envelope_traces[c][i].platform());
    }
  }
}

TEST_F(TracesFile, AFileOfAnotherJobOrAMalformedOneIsNotUsed) {
  const RobustnessStudyOptions o = Options();
  std::ostringstream text;
  WriteRobustnessTracesJson(text, Interrupted(o));
  RobustnessStudyOptions other = o;
  other.base_seed = 9;
  for (const auto& [file_text, options, reason] :
       {std::tuple{text.str(), other, "another job"},
        {std::string("{\"schema\": \"adrc.gains/1\"}"), o, "not a traces file"},
        {text.str().substr(0, text.str().size() / 2), o, "malformed"}}) {
    Write(file_text);
    RobustnessStudy study = Plan(options);
    std::string why;
    EXPECT_EQ(LoadEnvelopeTraces(file_.string(), &study, &why), 0u);
    EXPECT_NE(why.find(reason), std::string::npos) << why;
    EXPECT_TRUE(study.envelope_traces.empty());
  }
}

}  // namespace
}  // namespace adrc
