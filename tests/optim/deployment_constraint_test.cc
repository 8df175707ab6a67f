// Deployment constraints: the text form parses and prints back, bad forms are refused with what
// is allowed, the statistic is the max or the ⌈qN⌉-th smallest run, and the tuner solves a
// constrained problem with a known solution (with COBYLA, ISRES then COBYLA, and BOBYQA inside
// AUGLAG), returns the best feasible point, and replays a constrained history exactly.
#include "optim/tuner/deployment_constraint.h"

#include <gtest/gtest.h>

#include <limits>

#include "optim/tuner/gain_tuner.h"

namespace adrc {
namespace {

TEST(DeploymentConstraint, ParsesAndPrintsTheTextForm) {
  DeploymentConstraint c;
  ASSERT_EQ(ParseDeploymentConstraint("peak_after_start<=8", &c), "");
  EXPECT_EQ(c.metric, ConstraintMetric::kPeakAfterStart);
  EXPECT_EQ(c.limit, 8.0);
  EXPECT_EQ(c.quantile, 1.0);
  EXPECT_EQ(DeploymentConstraintString(c), "peak_after_start<=8@max");
  ASSERT_EQ(ParseDeploymentConstraint("total_variation<=40.5@q0.9", &c), "");
  EXPECT_EQ(c.metric, ConstraintMetric::kTotalVariation);
  EXPECT_EQ(c.quantile, 0.9);
  EXPECT_EQ(DeploymentConstraintString(c), "total_variation<=40.5@q0.9");
  DeploymentConstraint back;
  ASSERT_EQ(ParseDeploymentConstraint(DeploymentConstraintString(c), &back), "");
  EXPECT_EQ(back.limit, c.limit);
  EXPECT_EQ(back.quantile, c.quantile);
  ASSERT_EQ(ParseDeploymentConstraint("saturation<=0.05@max", &c), "");
  EXPECT_EQ(c.metric, ConstraintMetric::kSaturation);
  ASSERT_EQ(ParseDeploymentConstraint("rms_torque<=3", &c), "");
  EXPECT_EQ(c.metric, ConstraintMetric::kRmsTorque);
}

TEST(DeploymentConstraint, RefusesBadFormsWithWhatIsAllowed) {
  DeploymentConstraint c;
  const auto error = [&](const std::string& text) { return ParseDeploymentConstraint(text, &c); };
  EXPECT_EQ(error("torque<=8"),
            "--constraint = \"torque<=8\": unknown metric \"torque\"; allowed: peak_after_start, "
            "saturation, total_variation, rms_torque");
  EXPECT_NE(error("peak_after_start=8").find("no \"<=\" (syntax METRIC<=LIMIT[@STAT]"),
            std::string::npos);
  EXPECT_NE(error("peak_after_start<=abc").find("the limit \"abc\" is not a number"),
            std::string::npos);
  EXPECT_EQ(error("peak_after_start<=0"),
            "--constraint = \"peak_after_start<=0\": the limit 0 must be > 0");
  EXPECT_EQ(error("peak_after_start<=-3"),
            "--constraint = \"peak_after_start<=-3\": the limit -3 must be > 0");
  EXPECT_NE(error("peak_after_start<=inf").find("must be finite"), std::string::npos);
  EXPECT_NE(error("saturation<=0.1@mean").find("unknown statistic \"mean\"; allowed: max, or qQ"),
            std::string::npos);
  EXPECT_NE(error("saturation<=0.1@q1").find("the quantile 1 must be in (0, 1)"),
            std::string::npos);
  EXPECT_NE(error("saturation<=0.1@q0").find("the quantile 0 must be in (0, 1)"),
            std::string::npos);
  EXPECT_NE(error("saturation<=0.1@q").find("unknown statistic"), std::string::npos);
}

std::vector<RunResult> RunsWithPeaks(const std::vector<double>& peaks) {
  std::vector<RunResult> runs(peaks.size());
  for (std::size_t i = 0; i < peaks.size(); ++i) {
    runs[i].metrics.deployment.actuator[i % 4].peak_applied_after_start = peaks[i];
    runs[i].metrics.deployment.actuator[(i + 1) % 4].peak_applied_after_start = peaks[i] / 2;
  }
  return runs;
}

TEST(DeploymentConstraint, TheStatisticIsTheMaxOrTheCeilQNthSmallestRun) {
  const std::vector<RunResult> runs = RunsWithPeaks({5, 1, 4, 2, 3});
  EXPECT_EQ(RunConstraintMetric(runs[0], ConstraintMetric::kPeakAfterStart), 5.0);
  DeploymentConstraint c;
  c.limit = 4.5;
  EXPECT_EQ(ConstraintStatistic(runs, c), 5.0);
  c.quantile = 0.8;  // ⌈4⌉ = 4th smallest
  EXPECT_EQ(ConstraintStatistic(runs, c), 4.0);
  c.quantile = 0.5;  // ⌈2.5⌉ = 3rd
  EXPECT_EQ(ConstraintStatistic(runs, c), 3.0);
  c.quantile = 0.01;
  EXPECT_EQ(ConstraintStatistic(runs, c), 1.0);
  EXPECT_DOUBLE_EQ(c.Normalized(ConstraintStatistic(runs, c)), 1.0 / 4.5 - 1.0);
}

TEST(DeploymentConstraint, MeetsConstraintsChecksOnlyFiniteLimits) {
  DeploymentConstraint a, monitored;
  a.limit = 2.0;
  monitored.limit = std::numeric_limits<double>::infinity();
  const std::vector<DeploymentConstraint> cs = {a, monitored};
  EXPECT_TRUE(MeetsConstraints(cs, std::vector<double>{2.0, 1e9}));
  EXPECT_FALSE(MeetsConstraints(cs, std::vector<double>{2.0000001, 0.0}));
  EXPECT_FALSE(MeetsConstraints(cs, std::vector<double>{}));  // no values: not known to be met
  EXPECT_TRUE(MeetsConstraints({}, std::vector<double>{}));
}

// min Σ (1 + i)(x_i − c_i)² subject to s(x) = 1 + x_0 ≤ 1.2, c_0 = 0.3: the solution has
// x_0 = 0.2 (the constraint active) and x_i = c_i otherwise.
TuningFunction ConstrainedQuadratic(int* calls = nullptr) {
  return [calls](const std::vector<double>& x, const volatile bool*) {
    if (calls) ++*calls;
    const std::vector<double> c = {0.3, 0.72, 0.15};
    TuningObjective::Evaluation e;
    for (std::size_t i = 0; i < x.size(); ++i)
      e.objective += (x[i] - c[i]) * (x[i] - c[i]) * (1.0 + static_cast<double>(i));
    e.constraint_values = {1.0 + x[0]};
    return e;
  };
}

std::vector<DeploymentConstraint> Limit(double limit) {
  DeploymentConstraint c;
  c.limit = limit;
  return {c};
}

TEST(GainTunerConstraints, SolvesAConstrainedQuadraticWithTheConstraintActive) {
  for (const char* algorithms : {"none,LN_COBYLA", "GN_ISRES,LN_COBYLA", "none,LN_BOBYQA"}) {
    TunerOptions o;
    const std::string a = algorithms;
    o.global_algorithm = a.substr(0, a.find(','));
    o.local_algorithm = a.substr(a.find(',') + 1);
    o.budget = 600;
    ASSERT_EQ(ValidateTunerOptions(o), "");
    ASSERT_EQ(ValidateConstrainedTunerOptions(o), "");
    GainTuner tuner(ConstrainedQuadratic(), o);
    tuner.SetConstraints(Limit(1.2));
    const TuningSummary s = tuner.Run({0.9, 0.1, 0.9});
    EXPECT_TRUE(s.feasible) << algorithms;
    EXPECT_NEAR(s.best_x[0], 0.2, 2e-3) << algorithms;
    EXPECT_NEAR(s.best_x[1], 0.72, 2e-2) << algorithms;
    ASSERT_EQ(s.best_constraints.size(), 1u);
    EXPECT_LE(s.best_constraints[0], 1.2) << algorithms;
    // The best is the lowest feasible objective, although infeasible points scored lower.
    for (const TuningRecord& r : tuner.history()) {
      if (r.constraints[0] <= 1.2) EXPECT_GE(r.objective, s.final_objective) << algorithms;
    }
    EXPECT_TRUE(std::any_of(tuner.history().begin(), tuner.history().end(),
                            [&](const TuningRecord& r) { return r.objective < s.final_objective; }))
        << algorithms;
  }
}

TEST(GainTunerConstraints, WithoutAFeasiblePointTheBestIsTheLeastInfeasible) {
  TunerOptions o;
  o.global_algorithm = "none";
  o.local_algorithm = "LN_COBYLA";
  o.budget = 200;
  GainTuner tuner(ConstrainedQuadratic(), o);
  tuner.SetConstraints(Limit(0.9));  // 1 + x_0 ≥ 1 > 0.9 everywhere
  const TuningSummary s = tuner.Run({0.9, 0.1, 0.9});
  EXPECT_FALSE(s.feasible);
  EXPECT_NEAR(s.best_x[0], 0.0, 1e-3);
  for (const TuningRecord& r : tuner.history()) EXPECT_GE(r.constraints[0], s.best_constraints[0]);
}

TEST(GainTunerConstraints, AResumedConstrainedRunReplaysTheConstraintsAndEndsTheSame) {
  TunerOptions o;
  o.global_algorithm = "GN_ISRES";
  o.local_algorithm = "LN_COBYLA";
  o.budget = 120;
  o.seed = 4;
  GainTuner full(ConstrainedQuadratic(), o);
  full.SetConstraints(Limit(1.2));
  const TuningSummary a = full.Run({0.5, 0.5, 0.5});
  ASSERT_EQ(a.evaluations, 120);

  volatile bool stop = false;
  GainTuner first(ConstrainedQuadratic(), o);
  first.SetConstraints(Limit(1.2));
  first.SetStopFlag(&stop);
  first.SetObserver([&](const TuningRecord&, const std::vector<TuningRecord>& h) {
    if (h.size() == 90) stop = true;  // in the local stage
  });
  ASSERT_EQ(first.Run({0.5, 0.5, 0.5}).termination, TuningTermination::kInterrupted);

  int calls = 0;
  GainTuner resumed(ConstrainedQuadratic(&calls), o);
  resumed.SetConstraints(Limit(1.2));
  resumed.SetReplayHistory(first.history());
  const TuningSummary b = resumed.Run({0.5, 0.5, 0.5});
  EXPECT_EQ(b.replayed_evaluations, 90);
  EXPECT_EQ(calls, 120 - 90);
  EXPECT_EQ(b.best_x, a.best_x);
  EXPECT_EQ(b.best_constraints, a.best_constraints);
  ASSERT_EQ(resumed.history().size(), full.history().size());
  for (std::size_t i = 0; i < full.history().size(); ++i) {
    EXPECT_EQ(resumed.history()[i].x, full.history()[i].x) << i;
    EXPECT_EQ(resumed.history()[i].constraints, full.history()[i].constraints) << i;
  }
}

TEST(GainTunerConstraints, AGlobalAlgorithmThatCannotTakeConstraintsIsRefused) {
  TunerOptions o;  // GN_CRS2_LM
  EXPECT_EQ(ValidateConstrainedTunerOptions(o),
            "--algorithm global = \"GN_CRS2_LM\": cannot take the --constraint inequality "
            "constraints; global algorithms that can: GN_ISRES, GN_ORIG_DIRECT, "
            "GN_ORIG_DIRECT_L, or none (a local algorithm other than LN_COBYLA runs inside "
            "AUGLAG)");
  o.global_algorithm = "GN_ORIG_DIRECT_L";
  EXPECT_EQ(ValidateConstrainedTunerOptions(o), "");
}

}  // namespace
}  // namespace adrc
