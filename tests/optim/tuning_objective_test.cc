// The tuning objective: the robust aggregates (mean, mean_std, cvar, worst) of known per-run
// costs, the per-run cost (channel weights, constraint penalties, the divergence penalty that
// grows the earlier a run diverges), gains the controller rejects, the objective's text form,
// and on real runs the peak-torque penalty beside the unpenalized ITAE.
#include "optim/tuner/tuning_objective.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "src/io/inputs/scenario_json.h"
#include "src/io/inputs/search_space_json.h"

namespace adrc {
namespace {

ObjectiveOptions Kind(ObjectiveKind kind, double parameter = 0.0) {
  ObjectiveOptions o;
  o.kind = kind;
  if (kind == ObjectiveKind::kMeanStd) o.k = parameter;
  if (kind == ObjectiveKind::kCvar) o.alpha = parameter;
  return o;
}

TEST(TuningObjective, AggregatesKnownCostsWhateverTheirOrder) {
  const std::vector<double> c = {3, 1, 4, 1, 5, 9, 2, 6};  // sorted: 9 6 5 4 3 2 1 1
  double ss = 0.0;
  for (double v : c) ss += (v - 3.875) * (v - 3.875);
  const double sample_std = std::sqrt(ss / 7.0);
  std::vector<double> reversed(c.rbegin(), c.rend());
  for (const std::vector<double>& costs : {c, reversed}) {
    EXPECT_DOUBLE_EQ(AggregateCosts(costs, Kind(ObjectiveKind::kMean)), 31.0 / 8.0);
    EXPECT_DOUBLE_EQ(AggregateCosts(costs, Kind(ObjectiveKind::kWorst)), 9.0);
    EXPECT_DOUBLE_EQ(AggregateCosts(costs, Kind(ObjectiveKind::kMeanStd, 2.0)),
                     3.875 + 2.0 * sample_std);
    // cvar:α is the mean of the worst ⌈(1 − α) N⌉ runs.
    EXPECT_DOUBLE_EQ(AggregateCosts(costs, Kind(ObjectiveKind::kCvar, 0.75)), (9.0 + 6.0) / 2.0);
    EXPECT_DOUBLE_EQ(AggregateCosts(costs, Kind(ObjectiveKind::kCvar, 0.5)), 24.0 / 4.0);
    EXPECT_DOUBLE_EQ(AggregateCosts(costs, Kind(ObjectiveKind::kCvar, 0.875)), 9.0);  // exactly 1
    EXPECT_DOUBLE_EQ(AggregateCosts(costs, Kind(ObjectiveKind::kCvar, 0.99)), 9.0);   // at least 1
    EXPECT_DOUBLE_EQ(AggregateCosts(costs, Kind(ObjectiveKind::kCvar, 0.01)), 31.0 / 8.0);
  }
  // One run has no spread; no run costs nothing.
  EXPECT_DOUBLE_EQ(AggregateCosts({2.5}, Kind(ObjectiveKind::kMeanStd, 3.0)), 2.5);
  EXPECT_EQ(AggregateCosts({}, Kind(ObjectiveKind::kWorst)), 0.0);
}

RunResult CompletedRun(double itae_xa, double itae_ya, double itae_xc, double itae_yc) {
  RunResult r;
  r.metrics.channel[0].itae = itae_xa;
  r.metrics.channel[1].itae = itae_ya;
  r.metrics.channel[2].itae = itae_xc;
  r.metrics.channel[3].itae = itae_yc;
  r.metrics.duration = 60.0;
  return r;
}

TEST(TuningObjective, RunCostWeightsTheChannelsAndPenalizesExceededLimits) {
  ObjectiveOptions o;
  o.weight_end_effector = 2.0;
  o.weight_platform = 0.5;
  RunResult r = CompletedRun(1, 2, 3, 4);
  r.metrics.peak_torque = 75.0;
  r.metrics.control_effort = 30.0;
  EXPECT_DOUBLE_EQ(RunCost(r, 60.0, o), 2.0 * 3.0 + 0.5 * 7.0);
  o.peak_torque_limit = 100.0;  // not reached: no penalty
  EXPECT_DOUBLE_EQ(RunCost(r, 60.0, o), 9.5);
  o.peak_torque_limit = 50.0;  // exceeded by half: + ρ · 0.5
  EXPECT_DOUBLE_EQ(RunCost(r, 60.0, o), 9.5 + 10.0 * 0.5);
  o.effort_limit = 20.0;  // exceeded by half too
  EXPECT_DOUBLE_EQ(RunCost(r, 60.0, o), 9.5 + 10.0 * 0.5 + 10.0 * 0.5);
  // A non-finite cost counts as diverged at t = 0.
  EXPECT_EQ(RunCost(CompletedRun(1, std::nan(""), 0, 0), 60.0, ObjectiveOptions{}), 2000.0);
}

TEST(TuningObjective, DivergedRunsCostMoreTheEarlierTheyDiverge) {
  ObjectiveOptions o;
  o.diverged_penalty = 50.0;
  RunResult r = CompletedRun(1, 1, 1, 1);
  r.status = RunStatus::kDiverged;
  double previous = 0.0;
  for (double t : {60.0, 45.0, 30.0, 15.0, 0.0}) {
    r.metrics.duration = t;
    const double cost = RunCost(r, 60.0, o);
    EXPECT_DOUBLE_EQ(cost, 50.0 * (2.0 - t / 60.0)) << t;
    EXPECT_GT(cost, previous) << t;
    previous = cost;
  }
  // The time is clamped to the scenario's duration: a diverged run never costs less than P.
  r.metrics.duration = 90.0;
  EXPECT_DOUBLE_EQ(RunCost(r, 60.0, o), 50.0);
}

TEST(TuningObjective, GainsTheControllerRejectsCostTwiceThePenaltyForEveryRun) {
  const Scenario s = PaperScenario();
  const SearchSpace space = LoadSearchSpaceFile(DefaultSearchSpacePath(ControllerKind::kAdrc));
  const BatchRunner runner(1);
  const auto runs = SamplePerturbations({}, s.plant, s.hardware, 3, 1, SamplingMethod::kLhs);
  ObjectiveOptions o;
  o.diverged_penalty = 7.0;
  const TuningObjective objective(s, space, runs, o, runner);
  ControllerConfig bad = s.controller;
  bad.adrc.eso[1].gamma1 = -1.0;
  ASSERT_NE(ValidateControllerConfig(bad), "");
  const TuningObjective::Evaluation e = objective.EvaluateConfig(bad);
  EXPECT_TRUE(e.rejected);
  EXPECT_EQ(e.diverged, 3);
  EXPECT_EQ(e.objective, 14.0);
  EXPECT_EQ(e.itae, 14.0);
}

TEST(TuningObjective, TextFormRoundTripsAndBadSpecsAreRefused) {
  // The text form (job.json) reads back to the same objective, bit for bit.
  for (const char* spec : {"mean", "worst", "mean_std:1.5", "cvar:0.9", "cvar:0.1"}) {
    ObjectiveOptions o, back;
    ASSERT_EQ(ParseObjectiveKind(spec, &o), "") << spec;
    ASSERT_EQ(ParseObjectiveKind(ObjectiveKindString(o), &back), "") << spec;
    EXPECT_EQ(back.kind, o.kind) << spec;
    EXPECT_EQ(back.k, o.k) << spec;
    EXPECT_EQ(back.alpha, o.alpha) << spec;
  }
  ObjectiveOptions mean_std;
  ASSERT_EQ(ParseObjectiveKind("mean_std:1.5", &mean_std), "");
  EXPECT_EQ(ObjectiveKindString(mean_std), "mean_std:1.5");
  ObjectiveOptions o;
  EXPECT_NE(ParseObjectiveKind("cvar:1.5", &o).find("must be in (0, 1)"), std::string::npos);
  EXPECT_NE(ParseObjectiveKind("mean_std:-1", &o).find("K must be >= 0"), std::string::npos);
  EXPECT_NE(ParseObjectiveKind("median", &o).find("unknown objective"), std::string::npos);
  EXPECT_NE(ParseObjectiveKind("cvar:", &o).find("unknown objective"), std::string::npos);
  o = ObjectiveOptions{};
  o.weight_end_effector = 0.0;
  o.weight_platform = 0.0;
  EXPECT_NE(ValidateObjectiveOptions(o).find("weights = 0,0"), std::string::npos);
}

TEST(TuningObjective, AggregatesRobustlyAndPenalizesDivergence) {
  ObjectiveOptions o;
  const std::vector<double> c = {1, 2, 3, 4, 10};
  EXPECT_DOUBLE_EQ(AggregateCosts(c, o), 4.0);
  o.kind = ObjectiveKind::kWorst;
  EXPECT_DOUBLE_EQ(AggregateCosts(c, o), 10.0);
  o.kind = ObjectiveKind::kCvar;
  o.alpha = 0.6;  // worst ⌈0.4·5⌉ = 2 runs
  EXPECT_DOUBLE_EQ(AggregateCosts(c, o), 7.0);
  o.kind = ObjectiveKind::kMeanStd;
  o.k = 1.0;
  EXPECT_NEAR(AggregateCosts(c, o), 4.0 + std::sqrt(12.5), 1e-12);
  RunResult diverged;
  diverged.status = RunStatus::kDiverged;
  diverged.metrics.duration = 15.0;
  const ObjectiveOptions d;
  EXPECT_DOUBLE_EQ(RunCost(diverged, 60.0, d), 1000.0 * 1.75);
}

// A scenario shortened to 2 s, the fuzzy-adrc search space and two nominal runs.
struct ShortRunSet {
  explicit ShortRunSet(const char* file)
      : s(LoadScenarioFile(file)),
        space(LoadSearchSpaceFile(DefaultSearchSpacePath(ControllerKind::kFuzzyAdrc))),
        runner(2) {
    s.simulation.duration = 2.0;
    runs = SamplePerturbations({}, s.plant, s.hardware, 2, 1, SamplingMethod::kLhs);
  }
  Scenario s;
  SearchSpace space;
  BatchRunner runner;
  std::vector<PerturbationSample> runs;
};

TEST(TuningObjective, PeakTorqueLimitPenalizesAndTheItaePartIsReportedApart) {
  ShortRunSet set("scenarios/paper-ahead.json");
  const Scenario& s = set.s;
  const SearchSpace& space = set.space;
  const BatchRunner& runner = set.runner;
  const auto& runs = set.runs;
  const ObjectiveOptions free_options;
  const TuningObjective unconstrained(s, space, runs, free_options, runner);
  const TuningObjective::Evaluation a = unconstrained.EvaluateConfig(s.controller);
  EXPECT_EQ(a.itae, a.objective);
  EXPECT_GT(a.peak_torque, 1.0);
  // Per run the results are those of RunClosedLoop: the largest peak torque is one of them.
  const std::vector<RunResult> results = runner.Run(s, s.controller, runs);
  double peak = 0.0;
  for (const RunResult& r : results) peak = std::max(peak, r.metrics.peak_torque);
  EXPECT_EQ(a.peak_torque, peak);

  ObjectiveOptions limited = free_options;
  limited.peak_torque_limit = 0.5 * a.peak_torque;  // every run exceeds it by up to 2x
  const TuningObjective constrained(s, space, runs, limited, runner);
  const TuningObjective::Evaluation b = constrained.EvaluateConfig(s.controller);
  EXPECT_EQ(b.itae, a.itae);            // the ITAE part is unchanged
  EXPECT_GT(b.objective, a.objective);  // the penalty ρ·(peak/τ_max − 1) is added
  EXPECT_LE(b.objective, a.objective + limited.constraint_penalty * 1.0 + 1e-12);
}

TEST(TuningObjective, CountsFailedRunsAndKeepsTheWorstDeploymentMetrics) {
  ShortRunSet set("scenarios/paper.json");
  Scenario& s = set.s;
  const SearchSpace& space = set.space;
  const BatchRunner& runner = set.runner;
  const auto& runs = set.runs;
  const TuningObjective::Evaluation ok =
      TuningObjective(s, space, runs, {}, runner).EvaluateConfig(s.controller);
  EXPECT_EQ(ok.failed, 0);
  // The worst deployment metrics are the largest of the runs' own.
  const std::vector<RunResult> results = runner.Run(s, s.controller, runs);
  for (std::size_t i = 0; i < 4; ++i) {
    double tv = 0.0;
    for (const RunResult& r : results) {
      tv = std::max(tv, r.metrics.deployment.actuator[i].total_variation);
    }
    EXPECT_EQ(ok.worst_deployment.actuator[i].total_variation, tv);
  }
  // A heading bound below what the platform turns makes every run fail, at the penalty.
  s.simulation.failure.heading_change = 0.1 * ok.worst_deployment.heading_excursion;
  const TuningObjective::Evaluation stopped =
      TuningObjective(s, space, runs, {}, runner).EvaluateConfig(s.controller);
  EXPECT_EQ(stopped.failed, 2);
  EXPECT_EQ(stopped.diverged, 0);
  EXPECT_GT(stopped.objective, ObjectiveOptions{}.diverged_penalty);
}

}  // namespace
}  // namespace adrc

namespace adrc {
namespace {

// Numbers a person reads are the shortest text that reads back (0.35, not 0.34999999999999998).
TEST(TuningObjectiveMessages, PrintNumbersInTheirShortestForm) {
  ObjectiveOptions o;
  o.kind = ObjectiveKind::kMeanStd;
  o.k = -0.35;
  EXPECT_NE(ValidateObjectiveOptions(o).find("K = -0.35:"), std::string::npos)
      << ValidateObjectiveOptions(o);
  o.k = 0.35;
  EXPECT_EQ(ObjectiveKindString(o), "mean_std:0.35");
  o.kind = ObjectiveKind::kCvar;
  o.alpha = 1.1;
  EXPECT_NE(ValidateObjectiveOptions(o).find("ALPHA = 1.1:"), std::string::npos);
}

}  // namespace
}  // namespace adrc
