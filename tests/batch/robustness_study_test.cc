// The robustness study at the library level: the options' Validate() names the bad field; the
// plan has one sample per run with seeds base + k and the same perturbations for the same
// options; the run selection and the merge of a resumed study; a study resumed from a partial
// set of finished runs ends equal to the uninterrupted one (results, statistics, envelopes);
// the worst run is replayed and reproduces its record.
#include "src/batch/robustness_study.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "src/batch/run_record.h"
#include "src/io/inputs/scenario_json.h"

namespace adrc {
namespace {

Scenario ShortScenario(double duration = 1.0) {
  Scenario s = LoadScenarioFile("scenarios/paper.json");
  s.simulation.duration = duration;
  return s;
}

std::vector<RobustnessController> TwoControllers(const Scenario& base) {
  std::vector<RobustnessController> controllers(2);
  controllers[0].name = "fuzzy-adrc";
  controllers[0].config = base.controller;
  controllers[0].config.kind = ControllerKind::kFuzzyAdrc;
  controllers[1].name = "ctc-pd";
  controllers[1].config = base.controller;
  controllers[1].config.kind = ControllerKind::kCtcPd;
  return controllers;
}

RobustnessStudyOptions SmallStudy() {
  RobustnessStudyOptions o;
  o.runs = 6;
  o.base_seed = 40;
  o.threads = 2;
  o.worst = 2;
  o.envelope_runs = 2;
  o.bootstrap = 200;
  for (const char* n : {"m0", "J0", "J1"}) {
    o.spec.parameters.push_back({n, PerturbationKind::kUniform, 20.0});
  }
  return o;
}

RunResult Finished(double itae) {
  RunResult r;
  r.status = RunStatus::kCompleted;
  r.steps = 10;
  r.metrics.sum.itae = itae;
  return r;
}

RunResult NotRun() {
  RunResult r;
  r.status = RunStatus::kInterrupted;
  return r;
}

TEST(RobustnessStudyOptions, ValidateNamesTheBadField) {
  EXPECT_EQ(RobustnessStudyOptions().Validate(), "");
  const auto message = [](auto edit) {
    RobustnessStudyOptions o;
    edit(o);
    return o.Validate();
  };
  EXPECT_EQ(message([](auto& o) { o.runs = 0; }), "runs = 0: must be in [1, 10000000]");
  EXPECT_EQ(message([](auto& o) { o.threads = 0; }), "threads = 0: must be >= 1");
  EXPECT_EQ(message([](auto& o) { o.worst = -1; }), "worst = -1: must be >= 0");
  EXPECT_EQ(message([](auto& o) { o.envelope_runs = -2; }), "envelope_runs = -2: must be >= 0");
  EXPECT_EQ(message([](auto& o) { o.bootstrap = 99; }),
            "bootstrap = 99: must be in [100, 1000000]");
}

TEST(RobustnessStudy, ThePlanHasOneSamplePerRunWithSeedsBasePlusKAndNoResultYet) {
  const Scenario base = ShortScenario();
  const RobustnessStudyOptions o = SmallStudy();
  const RobustnessStudy study = PlanRobustnessStudy(base, TwoControllers(base), o);
  ASSERT_EQ(study.samples.size(), 6u);
  std::set<std::uint64_t> seeds;
  for (std::size_t k = 0; k < study.samples.size(); ++k) {
    EXPECT_EQ(study.samples[k].index, static_cast<int>(k));
    EXPECT_EQ(study.samples[k].seed, o.base_seed + k);
    seeds.insert(study.samples[k].seed);
  }
  EXPECT_EQ(seeds.size(), 6u);  // distinct
  // A study with base seed S + N holds out every seed of this one.
  RobustnessStudyOptions next = o;
  next.base_seed = o.base_seed + static_cast<std::uint64_t>(o.runs);
  for (const PerturbationSample& s :
       PlanRobustnessStudy(base, TwoControllers(base), next).samples) {
    EXPECT_EQ(seeds.count(s.seed), 0u) << s.seed;
  }
  ASSERT_EQ(study.results.size(), 2u);
  for (const auto& per : study.results) {
    ASSERT_EQ(per.size(), 6u);
    for (const RunResult& r : per) EXPECT_EQ(r.status, RunStatus::kInterrupted);
  }
  EXPECT_EQ(study.scenario.controller.kind, ControllerKind::kFuzzyAdrc);
}

TEST(RobustnessStudy, ThePerturbationOfEveryRunIsAPureFunctionOfTheOptions) {
  const Scenario base = ShortScenario();
  const RobustnessStudyOptions o = SmallStudy();
  const RobustnessStudy a = PlanRobustnessStudy(base, TwoControllers(base), o);
  const RobustnessStudy b = PlanRobustnessStudy(base, TwoControllers(base), o);
  RobustnessStudyOptions other = o;
  other.base_seed += 1;
  const RobustnessStudy c = PlanRobustnessStudy(base, TwoControllers(base), other);
  bool any_differs = false;
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    EXPECT_EQ(a.samples[k].relative, b.samples[k].relative);
    EXPECT_EQ(a.samples[k].value, b.samples[k].value);
    ASSERT_EQ(a.samples[k].relative.size(), 3u);
    for (double d : a.samples[k].relative) EXPECT_LE(std::abs(d), 0.2);
    any_differs = any_differs || a.samples[k].relative != c.samples[k].relative;
  }
  EXPECT_TRUE(any_differs);
}

TEST(RobustnessStudy, SelectsTheUnfinishedRunsAndTheEnvelopeRuns) {
  const RunSelection all = SelectRunsToSimulate({}, 5, 2);
  EXPECT_EQ(all.runs, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(all.finished_before, 0u);
  // Run 3 unfinished by the second controller, run 4 by both; runs 0 and 1 make the envelope.
  const std::vector<std::vector<RunResult>> previous = {
      {Finished(1), Finished(2), Finished(3), Finished(4), NotRun()},
      {Finished(1), Finished(2), Finished(3), NotRun(), NotRun()}};
  const RunSelection resumed = SelectRunsToSimulate(previous, 5, 2);
  EXPECT_EQ(resumed.runs, (std::vector<std::size_t>{0, 1, 3, 4}));
  EXPECT_EQ(resumed.finished_before, 3u);
  EXPECT_EQ(resumed.again, 2u);
}

TEST(RobustnessStudy, AnEnvelopeRunWhoseTracesAreKeptIsNotSimulatedAgain) {
  const std::vector<std::vector<RunResult>> previous = {{Finished(1), Finished(2), NotRun()},
                                                        {Finished(1), Finished(2), Finished(3)}};
  // Both controllers' traces of run 0, only the second's of run 1.
  std::vector<std::vector<ErrorNormTrace>> traces(2);
  for (auto& per : traces) per.assign(3, ErrorNormTrace(10));
  traces[0][0] = ErrorNormTrace(10, {0.0}, {1.0}, {2.0});
  traces[1][0] = ErrorNormTrace(10, {0.0}, {1.0}, {2.0});
  traces[1][1] = ErrorNormTrace(10, {0.0}, {1.0}, {2.0});
  const RunSelection s = SelectRunsToSimulate(previous, 3, 100, traces);
  EXPECT_EQ(s.runs, (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(s.finished_before, 2u);
  EXPECT_EQ(s.again, 1u);
  // A diverged run needs no trace (the envelope is over the completed runs).
  std::vector<std::vector<RunResult>> diverged = {{Finished(1)}};
  diverged[0][0].status = RunStatus::kDiverged;
  EXPECT_TRUE(SelectRunsToSimulate(diverged, 1, 100, {}).runs.empty());
}

TEST(RobustnessStudy, TheMergeKeepsAFinishedRecordUnlessItFinishedAgain) {
  std::vector<std::vector<RunResult>> results = {{Finished(1), Finished(2), NotRun()}};
  // Run 0 interrupted this time (the old record stays), run 1 and 2 finished.
  const std::vector<std::vector<RunResult>> fresh = {{NotRun(), Finished(20), Finished(30)}};
  EXPECT_EQ(MergeResumedRuns(fresh, {0, 1, 2}, &results), 2);
  EXPECT_EQ(results[0][0].metrics.sum.itae, 1);
  EXPECT_EQ(results[0][1].metrics.sum.itae, 20);
  EXPECT_EQ(results[0][2].metrics.sum.itae, 30);
  // Positions map fresh results to runs.
  std::vector<std::vector<RunResult>> sparse = {{NotRun(), NotRun(), NotRun()}};
  EXPECT_EQ(MergeResumedRuns({{Finished(5)}}, {2}, &sparse), 1);
  EXPECT_EQ(sparse[0][0].status, RunStatus::kInterrupted);
  EXPECT_EQ(sparse[0][2].metrics.sum.itae, 5);
}

void ExpectSameStudy(const RobustnessStudy& a, const RobustnessStudy& b) {
  ASSERT_EQ(a.results.size(), b.results.size());
  for (std::size_t c = 0; c < a.results.size(); ++c) {
    for (std::size_t i = 0; i < a.results[c].size(); ++i) {
      EXPECT_TRUE(SameRecord(a.results[c][i], b.results[c][i])) << c << " run " << i;
    }
    EXPECT_EQ(a.analysis[c].metrics[4][0].mean, b.analysis[c].metrics[4][0].mean);
    EXPECT_EQ(a.analysis[c].itae_vs_reference[4].ci.low, b.analysis[c].itae_vs_reference[4].ci.low);
    EXPECT_EQ(a.envelopes[c].p50, b.envelopes[c].p50);
    EXPECT_EQ(a.worst_traces[c].end_effector(), b.worst_traces[c].end_effector());
  }
  EXPECT_EQ(a.partial, b.partial);
}

TEST(RobustnessStudy, AStudyResumedFromPartOfItsRunsEqualsTheUninterruptedOne) {
  const Scenario base = ShortScenario();
  const RobustnessStudyOptions o = SmallStudy();
  RobustnessStudy whole = PlanRobustnessStudy(base, TwoControllers(base), o);
  const RobustnessRunSummary full = RunRobustnessStudy(o, {}, {}, &whole);
  EXPECT_FALSE(full.interrupted);
  EXPECT_EQ(full.simulated, 12);
  EXPECT_EQ(full.finished, 12);
  EXPECT_FALSE(whole.partial);
  EXPECT_TRUE(full.not_reproduced.empty());
  ASSERT_FALSE(whole.analysis[0].worst.empty());
  EXPECT_FALSE(whole.worst_traces[0].time().empty());
  EXPECT_EQ(whole.envelopes[0].traces, 2);

  // An earlier batch finished runs 1, 2 and 4 of the first controller and 2 of the second.
  std::vector<std::vector<RunResult>> previous(2, std::vector<RunResult>(6, NotRun()));
  for (std::size_t i : {1, 2, 4}) previous[0][i] = whole.results[0][i];
  previous[1][2] = whole.results[1][2];
  RobustnessStudy resumed = PlanRobustnessStudy(base, TwoControllers(base), o);
  const RobustnessRunSummary rest = RunRobustnessStudy(o, previous, {}, &resumed);
  // Runs 0, 1 (envelope), 3, 4, 5 (unfinished by someone) are simulated; run 2 is not.
  EXPECT_EQ(rest.simulated, 10);
  EXPECT_EQ(rest.finished, 12);
  ExpectSameStudy(whole, resumed);
}

TEST(RobustnessStudy, AResumedStudyWithItsEnvelopeTracesSimulatesOnlyTheMissingRuns) {
  // Every run is an envelope run (runs <= envelope_runs): before, each was simulated again.
  const Scenario base = ShortScenario();
  RobustnessStudyOptions o = SmallStudy();
  o.envelope_runs = 10;
  RobustnessStudy whole = PlanRobustnessStudy(base, TwoControllers(base), o);
  RunRobustnessStudy(o, {}, {}, &whole);
  ASSERT_EQ(whole.envelope_traces.size(), 2u);
  ASSERT_EQ(whole.envelope_traces[0].size(), 6u);
  EXPECT_EQ(whole.envelopes[0].traces, 6);

  std::vector<std::vector<RunResult>> previous(2, std::vector<RunResult>(6, NotRun()));
  RobustnessStudy resumed = PlanRobustnessStudy(base, TwoControllers(base), o);
  resumed.envelope_traces.assign(2, std::vector<ErrorNormTrace>(6, ErrorNormTrace(10)));
  for (std::size_t c = 0; c < 2; ++c) {
    for (std::size_t i : {0, 2, 3}) {
      previous[c][i] = whole.results[c][i];
      resumed.envelope_traces[c][i] = whole.envelope_traces[c][i];
    }
  }
  const RobustnessRunSummary rest = RunRobustnessStudy(o, previous, {}, &resumed);
  EXPECT_EQ(rest.simulated, 6);  // runs 1, 4 and 5 of both controllers
  EXPECT_EQ(rest.finished, 12);
  ExpectSameStudy(whole, resumed);
  EXPECT_EQ(whole.envelopes[1].p95, resumed.envelopes[1].p95);
}

TEST(RobustnessStudy, AStudyInterruptedEarlyIsAnalysedAsOverAllItsPlannedRuns) {
  const Scenario base = ShortScenario();
  RobustnessStudyOptions o = SmallStudy();
  o.runs = 16;
  o.threads = 1;  // run-major: runs 0 of both controllers and 1 of the first finish
  RobustnessStudy study = PlanRobustnessStudy(base, TwoControllers(base), o);
  volatile bool stop = false;
  RobustnessStudyHooks hooks;
  hooks.stop = &stop;
  hooks.progress = [&stop](const BatchProgress& p) { stop = stop || p.done == 3; };
  RunRobustnessStudy(o, {}, hooks, &study);
  ASSERT_TRUE(study.partial);
  RobustnessAnalysisOptions options;
  options.worst_runs = o.worst;
  options.bootstrap_resamples = o.bootstrap;
  options.bootstrap_seed = o.base_seed;
  const auto all = AnalyzeRobustness(study.results, study.samples, o.spec, options);
  for (std::size_t c = 0; c < 2; ++c) {
    const ControllerRobustness &a = study.analysis[c], &b = all[c];
    EXPECT_EQ(a.finished, b.finished);
    ASSERT_EQ(a.worst.size(), b.worst.size());
    for (std::size_t k = 0; k < a.worst.size(); ++k) {
      EXPECT_EQ(a.worst[k].position, b.worst[k].position);
    }
    EXPECT_EQ(a.metrics[4][0].mean, b.metrics[4][0].mean);
    EXPECT_EQ(a.itae_vs_reference[4].n_pairs, b.itae_vs_reference[4].n_pairs);
    EXPECT_EQ(a.itae_vs_reference[4].win_fraction, b.itae_vs_reference[4].win_fraction);
    ASSERT_EQ(a.sensitivity.size(), b.sensitivity.size());
    for (std::size_t d = 0; d < a.sensitivity.size(); ++d) {
      const double x = a.sensitivity[d].spearman_itae, y = b.sensitivity[d].spearman_itae;
      EXPECT_TRUE(x == y || (std::isnan(x) && std::isnan(y))) << x << " " << y;
    }
  }
  EXPECT_EQ(study.analysis[0].finished, 2);
  EXPECT_EQ(study.analysis[1].finished, 1);
  for (const WorstRun& w : study.analysis[0].worst) EXPECT_LE(w.position, 1u);  // mapped back
}

TEST(RobustnessStudy, AStopBeforeTheStartLeavesAPartialStudyWithoutWorstRunReplays) {
  const Scenario base = ShortScenario();
  const RobustnessStudyOptions o = SmallStudy();
  RobustnessStudy study = PlanRobustnessStudy(base, TwoControllers(base), o);
  const volatile bool stop = true;
  RobustnessStudyHooks hooks;
  hooks.stop = &stop;
  const RobustnessRunSummary run = RunRobustnessStudy(o, {}, hooks, &study);
  EXPECT_TRUE(run.interrupted);
  EXPECT_EQ(run.finished, 0);
  EXPECT_TRUE(study.partial);
  ASSERT_EQ(study.worst_traces.size(), 2u);
  EXPECT_TRUE(study.worst_traces[0].time().empty());
}

TEST(SameRecord, ComparesEveryRecordedField) {
  RunResult a = Finished(1.0);
  EXPECT_TRUE(SameRecord(a, a));
  RunResult b = a;
  b.metrics.channel[2].rms = 1e-9;
  EXPECT_FALSE(SameRecord(a, b));
  b = a;
  b.steps += 1;
  EXPECT_FALSE(SameRecord(a, b));
  b = a;
  b.seed += 1;  // not part of the record
  EXPECT_TRUE(SameRecord(a, b));
}

RunResult Stopped(RunStatus status, long steps) {
  RunResult r = Finished(0.0);
  r.status = status;
  r.steps = steps;
  if (status == RunStatus::kFailed) r.failure = FailureReason::kTrackingError;
  r.metrics.deployment.heading_excursion = 100.0;  // never enters a statistic
  return r;
}

TEST(RobustnessAnalysis, AFailedRunIsCountedAndLosesThePairedComparisonLikeADivergedOne) {
  const Scenario base = ShortScenario();
  const auto samples =
      SamplePerturbations({}, base.plant, base.hardware, 5, 1, SamplingMethod::kLhs);
  std::vector<std::vector<RunResult>> results = {
      {Finished(1), Finished(2), Finished(3), Finished(4), Stopped(RunStatus::kDiverged, 3)},
      {Stopped(RunStatus::kFailed, 8), Finished(1), Stopped(RunStatus::kDiverged, 9),
       Stopped(RunStatus::kFailed, 4), Stopped(RunStatus::kFailed, 6)}};
  results[1][1].metrics.deployment.heading_excursion = 0.25;
  RobustnessAnalysisOptions o;
  o.worst_runs = 5;
  o.bootstrap_resamples = 100;
  const auto a = AnalyzeRobustness(results, samples, {}, o);
  EXPECT_EQ(a[1].finished, 5);
  EXPECT_EQ(a[1].completed, 1);
  EXPECT_EQ(a[1].diverged, 1);
  EXPECT_EQ(a[1].failed, 3);
  EXPECT_EQ(a[0].failed, 0);
  // Run 1 won (1 < 2), runs 0, 2 and 3 lost against completed runs, run 4 (failed against
  // diverged) is a tie; the differences cover run 1 only.
  const PairedComparison& p = a[1].itae_vs_reference[4];
  EXPECT_EQ(p.wins, 1);
  EXPECT_EQ(p.losses, 3);
  EXPECT_EQ(p.ties, 1);
  EXPECT_EQ(p.n_pairs, 1);
  EXPECT_DOUBLE_EQ(p.win_fraction, 1.5 / 5.0);
  // Diverged first, then the failed runs, the earliest failure first, then the completed run.
  ASSERT_EQ(a[1].worst.size(), 5u);
  const std::vector<std::size_t> order = {2, 3, 4, 0, 1};
  for (std::size_t k = 0; k < order.size(); ++k) EXPECT_EQ(a[1].worst[k].position, order[k]);
  // The deployment statistics cover the completed run only.
  EXPECT_EQ(a[1].deployment.heading_excursion.n, 1);
  EXPECT_EQ(a[1].deployment.heading_excursion.max, 0.25);
  EXPECT_EQ(a[0].deployment.actuator[0][3].n, 4);
}

TEST(SameRecord, ComparesTheFailureReasonAndTheRecordedDeploymentMetrics) {
  RunResult a = Finished(1.0);
  a.status = RunStatus::kFailed;
  a.failure = FailureReason::kSaturation;
  a.metrics.deployment.actuator[3] = {0.4, 6.0, 5.0, 5.0, 3.0, 80.0};
  a.metrics.deployment.heading_excursion = 0.01;
  EXPECT_TRUE(SameRecord(a, a));
  RunResult b = a;
  b.failure = FailureReason::kTrackingError;
  EXPECT_FALSE(SameRecord(a, b));
  for (double ActuatorMetrics::*field : kRecordedActuatorField) {
    b = a;
    b.metrics.deployment.actuator[3].*field += 1e-12;
    EXPECT_FALSE(SameRecord(a, b));
  }
  b = a;
  b.metrics.deployment.heading_excursion = 0.02;
  EXPECT_FALSE(SameRecord(a, b));
  b = a;
  b.metrics.deployment.actuator[3].peak_demanded = 7.0;  // not recorded
  EXPECT_TRUE(SameRecord(a, b));
}

}  // namespace
}  // namespace adrc
