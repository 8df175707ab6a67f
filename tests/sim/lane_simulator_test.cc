// The batched loop against single runs: every run's result from the lanes has the bytes of
// RunClosedLoop's (its JSON with shortest round-trip numbers, the final state included), for
// every controller, with the robot scenario's hardware on, for K = 2, 4, 8 on every
// instruction set this CPU has; lanes end at different steps and are refilled; a diverging
// run does not disturb its neighbours; lanes at the same time share one reference sample; a
// stop ends every lane's run as interrupted.
#include "src/sim/lane_simulator.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "src/io/inputs/scenario_json.h"
#include "src/io/json/json_writing.h"
#include "src/io/reports/run_result_json.h"
#include "tests/model/lane_test_util.h"

namespace adrc {
namespace {

// Runs given as scenarios and seeds; one controller per lane and kind.
class VectorSource final : public LaneJobSource {
 public:
  VectorSource(const std::vector<Scenario>& scenarios, int max_lanes) : scenarios_(scenarios) {
    for (int lane = 0; lane < max_lanes; ++lane) {
      controllers_.push_back({});
      for (const Scenario& s : scenarios_) {
        controllers_.back().push_back(MakeController(s.controller, s.nominal));
      }
    }
    results_.resize(scenarios_.size());
  }
  bool Next(int lane, LaneJob* job) override {
    if (next_ == scenarios_.size()) return false;
    job->scenario = &scenarios_[next_];
    job->controller = controllers_[static_cast<std::size_t>(lane)][next_].get();
    job->seed = 100 + next_;
    job->trajectory = &scenarios_.front().trajectory;  // all equal: lanes share the samples
    job->id = next_++;
    return true;
  }
  void Finish(const LaneJob& job, RunResult&& result) override {
    results_[job.id] = DumpJson(RunResultToJson(result));
    ++finished_;
  }
  const std::vector<std::string>& results() const { return results_; }
  std::size_t finished() const { return finished_; }

 private:
  const std::vector<Scenario>& scenarios_;
  std::vector<std::vector<std::unique_ptr<Controller>>> controllers_;
  std::vector<std::string> results_;
  std::size_t next_ = 0, finished_ = 0;
};

std::vector<std::string> SingleRuns(const std::vector<Scenario>& scenarios) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const auto c = MakeController(scenarios[i].controller, scenarios[i].nominal);
    out.push_back(DumpJson(RunResultToJson(RunClosedLoop(scenarios[i], *c, 100 + i))));
  }
  return out;
}

// 13 runs of the robot scenario: each controller, perturbed plants, durations from 0.4 s to
// 1.6 s (so lanes end at different steps), one run that diverges (run 5), one with another
// plant step (run 8: it runs alone), one with two plant steps per control step (run 9), one
// with ideal hardware (run 10), and two that fail: on saturation (run 11, fuzzy-adrc) and on
// the heading (run 12, adrc).
std::vector<Scenario> MixedRuns() {
  const Scenario robot = LoadScenarioFile("scenarios/robot.json");
  const ControllerKind kinds[] = {ControllerKind::kFuzzyAdrc, ControllerKind::kAdrc,
                                  ControllerKind::kLadrc, ControllerKind::kCtcPd};
  std::vector<Scenario> runs;
  for (int i = 0; i < 13; ++i) {
    Scenario s = robot;
    s.controller.kind = i < 11 ? kinds[i % 4] : kinds[i - 11];
    s.simulation.duration = 0.4 + 0.1 * i;
    s.plant.m0 *= 1.0 + 0.03 * (i - 5);
    s.plant.J2 *= 1.0 - 0.02 * i;
    if (i == 5) {  // positive feedback and no failure criteria: it runs until it diverges
      for (NonlinearFeedbackGains& g : s.controller.adrc.feedback) g.b1 = -10.0 * g.b1;
      s.simulation.duration = 20.0;
      s.simulation.failure.tracking_error = s.simulation.failure.saturation_time =
          s.simulation.failure.heading_change = 1e9;
    }
    if (i == 8) s.simulation.plant_step = 0.0005;
    if (i == 9) s.controller.sample_time = 0.002;
    if (i == 10) s.hardware = PlantHardware{};
    if (i == 11) {
      s.hardware.actuators.torque_limit = {0.5, 0.5, 0.5, 0.5};
      s.simulation.failure.saturation_time = 0.05;
    }
    if (i == 12) s.simulation.failure.heading_change = 1e-4;
    runs.push_back(s);
  }
  return runs;
}

TEST(LaneSimulator, EveryRunHasTheBytesOfItsSingleRunForEveryLaneCountAndInstructionSet) {
  const std::vector<Scenario> runs = MixedRuns();
  const std::vector<std::string> expected = SingleRuns(runs);
  ASSERT_NE(expected[5].find("\"diverged\""), std::string::npos) << expected[5];
  ASSERT_NE(expected[11].find("torque saturated"), std::string::npos) << expected[11];
  ASSERT_NE(expected[12].find("heading change beyond"), std::string::npos) << expected[12];
  for (InstructionSet isa : lane_test::SupportedInstructionSets()) {
    for (int lanes : {1, 2, 4, 8}) {
      VectorSource source(runs, lanes);
      LaneOptions options;
      options.isa = isa;
      options.lanes = lanes;
      ASSERT_EQ(options.Validate(), "");
      RunClosedLoopsInLanes(source, options);
      ASSERT_EQ(source.finished(), runs.size());
      for (std::size_t i = 0; i < runs.size(); ++i) {
        EXPECT_EQ(source.results()[i], expected[i])
            << "run " << i << ", " << lanes << " lanes, " << InstructionSetName(isa);
      }
    }
  }
}

TEST(LaneSimulator, AStopEndsEveryRunAsInterrupted) {
  const std::vector<Scenario> runs = MixedRuns();
  VectorSource source(runs, 8);
  const volatile bool stop = true;
  RunClosedLoopsInLanes(source, LaneOptions::ForThisCpu(), &stop);
  ASSERT_EQ(source.finished(), runs.size());
  for (const std::string& r : source.results()) {
    EXPECT_NE(r.find("\"interrupted\""), std::string::npos) << r;
  }
}

TEST(LaneOptions, NamesTheBadField) {
  LaneOptions options;
  options.lanes = 3;
  EXPECT_EQ(options.Validate(),
            "lanes = 3: must be 1, 2, 4 or 8 (0: the instruction set's natural number)");
  options.lanes = 0;
  EXPECT_EQ(options.Validate(), "");
  EXPECT_EQ(LaneOptions::ForThisCpu().Validate(), "");
}

}  // namespace
}  // namespace adrc
