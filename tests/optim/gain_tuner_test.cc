// The tuner: finds a known optimum through the same code path, improves a real closed loop
// without hurting held-out runs, resumes to the same result, and refuses bad settings.
#include "optim/tuner/gain_tuner.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "src/io/inputs/gain_set_json.h"
#include "src/io/inputs/scenario_json.h"
#include "src/io/inputs/search_space_json.h"

namespace adrc {
namespace {

// A shifted quadratic on the unit cube with its minimum at c.
TuningFunction Quadratic(std::vector<double> c, int* calls = nullptr) {
  return [c, calls](const std::vector<double>& x, const volatile bool*) {
    if (calls) ++*calls;
    TuningObjective::Evaluation e;
    for (std::size_t i = 0; i < x.size(); ++i)
      e.objective += (x[i] - c[i]) * (x[i] - c[i]) * (1.0 + i);
    e.objective += 0.5;
    return e;
  };
}

TEST(GainTuner, FindsTheKnownOptimumOfAQuadratic) {
  const std::vector<double> c = {0.3, 0.72, 0.15, 0.55};
  for (const char* global : {"GN_CRS2_LM", "GN_ISRES", "GN_DIRECT_L", "GN_ESCH", "G_MLSL_LDS"}) {
    TunerOptions o;
    o.global_algorithm = global;
    o.budget = 600;
    ASSERT_EQ(ValidateTunerOptions(o), "");
    GainTuner tuner(Quadratic(c), o);
    const TuningSummary s = tuner.Run({0.9, 0.1, 0.9, 0.1});
    ASSERT_EQ(s.best_x.size(), c.size()) << global;
    for (std::size_t i = 0; i < c.size(); ++i) EXPECT_NEAR(s.best_x[i], c[i], 1e-3) << global;
    EXPECT_NEAR(s.final_objective, 0.5, 1e-5) << global;
    EXPECT_LE(s.evaluations, o.budget) << global;
    EXPECT_LT(s.final_objective, s.initial_objective);
  }
}

TEST(GainTuner, ResumingACheckpointGivesTheSameResultAsAnUninterruptedJob) {
  const std::vector<double> c = {0.3, 0.72, 0.15};
  TunerOptions o;
  o.budget = 80;
  o.seed = 7;
  GainTuner full(Quadratic(c), o);
  const TuningSummary a = full.Run({0.5, 0.5, 0.5});

  // Interrupt after 30 evaluations, keep the history (the checkpoint), resume.
  volatile bool stop = false;
  GainTuner first(Quadratic(c), o);
  first.SetStopFlag(&stop);
  first.SetObserver([&](const TuningRecord&, const std::vector<TuningRecord>& h) {
    if (h.size() == 30) stop = true;
  });
  const TuningSummary interrupted = first.Run({0.5, 0.5, 0.5});
  EXPECT_EQ(interrupted.termination, TuningTermination::kInterrupted);
  EXPECT_EQ(interrupted.evaluations, 30);

  int calls = 0;
  GainTuner resumed(Quadratic(c, &calls), o);
  resumed.SetReplayHistory(first.history());
  const TuningSummary b = resumed.Run({0.5, 0.5, 0.5});
  EXPECT_EQ(b.replayed_evaluations, 30);
  EXPECT_EQ(calls, a.evaluations - 30);  // the replayed ones were not evaluated again
  EXPECT_EQ(b.evaluations, a.evaluations);
  EXPECT_EQ(b.best_x, a.best_x);  // bitwise
  EXPECT_EQ(b.final_objective, a.final_objective);
  ASSERT_EQ(resumed.history().size(), full.history().size());
  for (std::size_t i = 0; i < full.history().size(); ++i) {
    EXPECT_EQ(resumed.history()[i].x, full.history()[i].x) << i;
  }
}

TEST(GainTuner, ShortTuneOnThePaperScenarioImprovesTrainingAndNotValidation) {
  Scenario s = LoadScenarioFile("scenarios/paper-ahead.json");
  s.simulation.duration = 10.0;
  s.controller.kind = ControllerKind::kLadrc;
  const SearchSpace space = LoadSearchSpaceFile(DefaultSearchSpacePath(ControllerKind::kLadrc));
  PerturbationSpec perturb;
  perturb.parameters.push_back({"m0", PerturbationKind::kUniform, 20.0});
  perturb.parameters.push_back({"m2", PerturbationKind::kUniform, 20.0});
  const BatchRunner runner(2);
  const ObjectiveOptions obj;
  const TuningObjective train(
      s, space, SamplePerturbations(perturb, s.plant, s.hardware, 3, 1, SamplingMethod::kLhs), obj,
      runner);
  const TuningObjective validation(
      s, space, SamplePerturbations(perturb, s.plant, s.hardware, 4, 1000001, SamplingMethod::kLhs),
      obj, runner);
  TunerOptions o;
  o.budget = 25;
  GainTuner tuner(train, o);
  const std::vector<double> x0 = space.StartPoint(s.controller);
  const TuningSummary r = tuner.Run(x0);
  EXPECT_LT(r.final_objective, r.initial_objective);
  const double before = validation.Evaluate(x0).objective;
  const double after = validation.Evaluate(r.best_x).objective;
  EXPECT_LE(after, before);
}

// The stages in order: the start point, ⌊global_fraction · (budget − 1)⌋ global evaluations at
// most, then the local stage up to the budget; a stage set to "none" is skipped and gives no
// line in the message.
TEST(GainTuner, RunsTheStartGlobalAndLocalStagesInOrderWithinTheirBudgets) {
  TunerOptions o;
  o.budget = 31;
  o.global_fraction = 0.5;
  GainTuner tuner(Quadratic({0.3, 0.72, 0.15}), o);
  const TuningSummary s = tuner.Run({0.5, 0.5, 0.5});
  const std::vector<TuningRecord>& h = tuner.history();
  ASSERT_EQ(static_cast<int>(h.size()), s.evaluations);
  ASSERT_LE(s.evaluations, o.budget);
  EXPECT_EQ(h.front().stage, "start");
  const auto first_local =
      std::find_if(h.begin(), h.end(), [](const TuningRecord& r) { return r.stage == "local"; });
  ASSERT_NE(first_local, h.end());
  const auto globals =
      std::count_if(h.begin(), h.end(), [](const TuningRecord& r) { return r.stage == "global"; });
  EXPECT_GT(globals, 0);
  EXPECT_LE(globals, 15);
  EXPECT_EQ(first_local - h.begin(), 1 + globals);  // every global record before every local one
  EXPECT_TRUE(
      std::all_of(first_local, h.end(), [](const TuningRecord& r) { return r.stage == "local"; }));
  EXPECT_EQ(s.message.find("global stage (GN_CRS2_LM): "), 0u) << s.message;
  EXPECT_NE(s.message.find(". local stage (LN_BOBYQA): "), std::string::npos) << s.message;
  EXPECT_EQ(s.message.back(), '.');
  EXPECT_EQ(s.final_objective,
            std::min_element(h.begin(), h.end(), [](const TuningRecord& a, const TuningRecord& b) {
              return a.objective < b.objective;
            })->objective);

  o.global_algorithm = "none";
  GainTuner local_only(Quadratic({0.3, 0.72, 0.15}), o);
  const TuningSummary l = local_only.Run({0.5, 0.5, 0.5});
  EXPECT_EQ(l.message.find("local stage (LN_BOBYQA): "), 0u) << l.message;
  EXPECT_EQ(l.message.find("global"), std::string::npos) << l.message;
  EXPECT_TRUE(std::none_of(local_only.history().begin(), local_only.history().end(),
                           [](const TuningRecord& r) { return r.stage == "global"; }));
}

TEST(GainTuner, RejectsBadSettingsBeforeAnyWork) {
  TunerOptions o;
  o.global_algorithm = "GN_CRS3";
  EXPECT_NE(ValidateTunerOptions(o).find("unknown NLopt algorithm"), std::string::npos);
  o = TunerOptions{};
  o.local_algorithm = "LD_LBFGS";
  EXPECT_NE(ValidateTunerOptions(o).find("derivative-free"), std::string::npos);
  o = TunerOptions{};
  o.global_algorithm = "LN_BOBYQA";
  EXPECT_NE(ValidateTunerOptions(o).find("not a global algorithm"), std::string::npos);
  o = TunerOptions{};
  o.budget = 0;
  EXPECT_NE(ValidateTunerOptions(o).find("--budget = 0"), std::string::npos);
}

// A person reads the value as it was given: the shortest text that reads back as the same
// double, not std::to_string's "-0.350000" nor %.17g's "-0.34999999999999998".
TEST(GainTuner, MessagesPrintNumbersInTheirShortestRoundTripForm) {
  TunerOptions o;
  o.time_limit = -0.35;
  EXPECT_EQ(ValidateTunerOptions(o), "--time-limit = -0.35: must be >= 0 (0 = none)");
  o = TunerOptions{};
  o.global_fraction = 1.0 + 1e-12;
  EXPECT_EQ(ValidateTunerOptions(o), "global fraction = 1.000000000001: must be in [0, 1]");
}

TEST(GainSetFile, RoundTripsUnchangedAndRefusesAnotherControllerOrVersion) {
  GainSet g;
  g.controller.kind = ControllerKind::kFuzzyAdrc;
  g.controller.adrc.feedback[1].b1 = 123.456789012345678;
  g.controller.adrc.fuzzy[3].kec = 0.1 + 0.2;
  g.provenance = {{"note", "test"}};
  const nlohmann::json j = GainSetToJson(g);
  const GainSet back = GainSetFromJson(nlohmann::json::parse(j.dump()), "g.json");
  EXPECT_EQ(GainSetToJson(back).dump(), j.dump());
  EXPECT_EQ(back.controller.adrc.feedback[1].b1, g.controller.adrc.feedback[1].b1);

  Scenario s = PaperScenario();
  try {
    ApplyGainSet(back, ControllerKind::kLadrc, &s);
    FAIL() << "expected a refusal";
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("for fuzzy-adrc, not for the requested controller \"ladrc\""),
        std::string::npos)
        << e.what();
  }
  nlohmann::json old = j;
  old["schema"] = "adrc.gains/0";
  try {
    GainSetFromJson(old, "old.json");
    FAIL() << "expected a refusal";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unsupported gain-set schema"), std::string::npos);
  }
}

}  // namespace
}  // namespace adrc
