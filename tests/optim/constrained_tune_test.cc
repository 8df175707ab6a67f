// A constrained tune job on a short scenario with realistic hardware (torque limits, drive lag,
// sensor noise, encoders): the unconstrained optimum of the job violates a bound on the torque
// total variation, the constrained job meets it on its training runs and, what matters, on the
// held-out validation runs; a constrained job resumed from a checkpoint ends exactly as the
// uninterrupted one (history with its constraint values, best gains, validation).
#include <gtest/gtest.h>

#include "optim/tuner/constraint_report.h"
#include "tests/optim/tune_test_util.h"

namespace adrc {
namespace {

TuneJob ConstrainedJob(double tv_limit) {
  TuneJob job = tune_test::RobotLikeLadrcJob(4.0, 40, 3, 6);
  job.tuner.global_algorithm = "GN_ISRES";
  DeploymentConstraint tv;
  tv.metric = ConstraintMetric::kTotalVariation;
  tv.limit = tv_limit;
  job.objective.constraints.push_back(tv);
  return job;
}

TuneRunOptions TwoThreads() {
  TuneRunOptions run;
  run.threads = 2;
  return run;
}

TEST(ConstrainedTune, MeetsItsConstraintOnTheHeldOutRunsWhereTheUnconstrainedOptimumDoesNot) {
  const double limit = 6000.0;  // N·m of ∫|τ̇|dt, on the drive that varies most
  TuneJob free_job = ConstrainedJob(limit);
  free_job.objective.constraints.front().limit = std::numeric_limits<double>::infinity();
  ASSERT_EQ(free_job.Validate(), "");
  const TuneJobResult free = RunTuneJob(free_job, TwoThreads());
  ASSERT_TRUE(free.validation.has_value());
  // Monitored only: the unconstrained optimum exceeds the limit on training and held-out runs.
  EXPECT_GT(free.summary.best_constraints.at(0), limit);
  EXPECT_GT(free.validation->best.constraint_values.at(0), limit);

  const TuneJob job = ConstrainedJob(limit);
  ASSERT_EQ(job.Validate(), "");
  const TuneJobResult r = RunTuneJob(job, TwoThreads());
  ASSERT_TRUE(r.validation.has_value());
  EXPECT_TRUE(r.summary.feasible);
  const std::vector<ConstraintReport> reports = ReportConstraints(job, r);
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_TRUE(reports[0].met_on_training()) << reports[0].training;
  EXPECT_TRUE(reports[0].met_on_validation()) << *reports[0].validation;
  // It costs ITAE: the constrained optimum is worse than the free one, on training.
  EXPECT_GT(r.summary.final_objective, free.summary.final_objective);
  // The constraint binds: the optimum sits near the limit.
  EXPECT_GT(reports[0].training, 0.8 * limit);
}

TEST(ConstrainedTune, AResumedConstrainedJobEndsExactlyAsTheUninterruptedOne) {
  const TuneJob job = ConstrainedJob(6000.0);
  const TuneJobResult full = RunTuneJob(job, TwoThreads());
  volatile bool stop = false;
  std::vector<TuningRecord> checkpoint;
  TuneRunOptions first = TwoThreads();
  first.stop = &stop;
  first.checkpoint = [&](const std::vector<TuningRecord>& h) { checkpoint = h; };
  first.progress = [&](const TuningRecord&, const std::vector<TuningRecord>& h) {
    if (h.size() == 30) stop = true;  // in the local (COBYLA) stage
  };
  ASSERT_TRUE(RunTuneJob(job, first).interrupted());
  ASSERT_EQ(checkpoint.size(), 30u);
  ASSERT_FALSE(checkpoint.back().constraints.empty());

  TuneRunOptions again = TwoThreads();
  again.replay = checkpoint;
  const TuneJobResult resumed = RunTuneJob(job, again);
  EXPECT_EQ(resumed.summary.replayed_evaluations, 30);
  ASSERT_EQ(resumed.history.size(), full.history.size());
  for (std::size_t i = 0; i < full.history.size(); ++i) {
    EXPECT_EQ(resumed.history[i].x, full.history[i].x) << i;
    EXPECT_EQ(resumed.history[i].objective, full.history[i].objective) << i;
    EXPECT_EQ(resumed.history[i].constraints, full.history[i].constraints) << i;
  }
  EXPECT_EQ(resumed.summary.best_x, full.summary.best_x);
  EXPECT_EQ(resumed.summary.best_constraints, full.summary.best_constraints);
  ASSERT_TRUE(resumed.validation.has_value());
  EXPECT_EQ(resumed.validation->best.constraint_values, full.validation->best.constraint_values);
  EXPECT_EQ(resumed.validation->best.objective, full.validation->best.objective);
}

}  // namespace
}  // namespace adrc
