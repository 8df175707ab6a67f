// The tune job at the library level, on a tiny budget and a short scenario: a job resumed from
// the checkpoint of an interrupted one ends exactly as the uninterrupted job (same history,
// best gains and validation), without evaluating the replayed points again; an interrupted job
// skips the validation; checkpoints come every K evaluations and at the end; bad jobs and run
// options are refused naming the field.
#include "optim/tuner/tune_job.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "src/io/inputs/scenario_json.h"
#include "src/io/inputs/search_space_json.h"

namespace adrc {
namespace {

TuneJob TinyJob() {
  TuneJob job;
  job.scenario = LoadScenarioFile("scenarios/paper-ahead.json");
  job.scenario.simulation.duration = 1.0;
  job.scenario.controller.kind = ControllerKind::kLadrc;
  job.space = LoadSearchSpaceFile(DefaultSearchSpacePath(ControllerKind::kLadrc));
  job.tuner.budget = 14;
  job.tuner.seed = 3;
  job.perturbation.parameters.push_back({"m0", PerturbationKind::kUniform, 20.0});
  job.train_seeds = 2;
  job.validate_seeds = 2;
  job.seed = 5;
  return job;
}

TuneRunOptions RecordingRun(std::vector<std::vector<TuningRecord>>* checkpoints,
                            int* new_evaluations) {
  TuneRunOptions run;
  run.threads = 2;
  run.checkpoint_every = 4;
  run.checkpoint = [checkpoints](const std::vector<TuningRecord>& h) { checkpoints->push_back(h); };
  run.progress = [new_evaluations](const TuningRecord&, const std::vector<TuningRecord>&) {
    ++*new_evaluations;
  };
  return run;
}

void ExpectSameEvaluation(const TuningObjective::Evaluation& a,
                          const TuningObjective::Evaluation& b) {
  EXPECT_EQ(a.objective, b.objective);
  EXPECT_EQ(a.itae, b.itae);
  EXPECT_EQ(a.peak_torque, b.peak_torque);
  EXPECT_EQ(a.diverged, b.diverged);
}

TEST(TuneJob, ResumingACheckpointEndsAsTheUninterruptedJob) {
  const TuneJob job = TinyJob();
  ASSERT_EQ(job.Validate(), "");
  std::vector<std::vector<TuningRecord>> full_checkpoints;
  int full_evaluations = 0;
  const TuneJobResult full = RunTuneJob(job, RecordingRun(&full_checkpoints, &full_evaluations));
  ASSERT_EQ(full.summary.termination, TuningTermination::kBudgetExhausted);
  ASSERT_EQ(full.history.size(), 14u);
  EXPECT_EQ(full_evaluations, 14);
  ASSERT_TRUE(full.validation.has_value());
  // Every 4 evaluations and once at the end.
  ASSERT_EQ(full_checkpoints.size(), 4u);
  EXPECT_EQ(full_checkpoints[1].size(), 8u);
  EXPECT_EQ(full_checkpoints.back().size(), 14u);

  // Interrupt after 6 evaluations: the final checkpoint holds them; no validation.
  volatile bool stop = false;
  std::vector<std::vector<TuningRecord>> checkpoints;
  int evaluations = 0;
  TuneRunOptions first = RecordingRun(&checkpoints, &evaluations);
  first.stop = &stop;
  first.progress = [&](const TuningRecord&, const std::vector<TuningRecord>& h) {
    if (h.size() == 6) stop = true;
  };
  const TuneJobResult interrupted = RunTuneJob(job, first);
  EXPECT_TRUE(interrupted.interrupted());
  EXPECT_FALSE(interrupted.validation.has_value());
  ASSERT_EQ(checkpoints.back().size(), 6u);

  int resumed_evaluations = 0;
  std::vector<std::vector<TuningRecord>> resumed_checkpoints;
  TuneRunOptions again = RecordingRun(&resumed_checkpoints, &resumed_evaluations);
  again.replay = checkpoints.back();
  const TuneJobResult resumed = RunTuneJob(job, again);
  EXPECT_EQ(resumed.summary.replayed_evaluations, 6);
  EXPECT_EQ(resumed_evaluations, 14 - 6);  // the replayed points were not evaluated again
  EXPECT_EQ(resumed.summary.termination, full.summary.termination);
  EXPECT_EQ(resumed.summary.best_x, full.summary.best_x);  // bitwise
  EXPECT_EQ(resumed.summary.final_objective, full.summary.final_objective);
  ASSERT_EQ(resumed.history.size(), full.history.size());
  for (std::size_t i = 0; i < full.history.size(); ++i) {
    EXPECT_EQ(resumed.history[i].x, full.history[i].x) << i;
    EXPECT_EQ(resumed.history[i].objective, full.history[i].objective) << i;
  }
  for (int ch = 0; ch < 4; ++ch) {
    const auto k = static_cast<std::size_t>(ch);
    EXPECT_EQ(resumed.best_config.ladrc[k].omega_o, full.best_config.ladrc[k].omega_o);
    EXPECT_EQ(resumed.best_config.ladrc[k].b0, full.best_config.ladrc[k].b0);
  }
  ASSERT_TRUE(resumed.validation.has_value());
  ExpectSameEvaluation(resumed.validation->start, full.validation->start);
  ExpectSameEvaluation(resumed.validation->best, full.validation->best);
  // The held-out runs judge the best gains no worse than the start, on this job.
  EXPECT_LE(full.validation->best.objective, full.validation->start.objective);
}

TEST(TuneJob, RefusesBadJobsAndRunOptionsNamingTheField) {
  TuneJob job = TinyJob();
  job.train_seeds = 0;
  EXPECT_EQ(job.Validate(), "--train-seeds = 0: must be in [1, 100000]");
  job = TinyJob();
  job.validate_seeds = 100001;
  EXPECT_EQ(job.Validate(), "--validate-seeds = 100001: must be in [1, 100000]");
  job = TinyJob();
  job.tuner.budget = 0;
  EXPECT_EQ(job.Validate(), "--budget = 0: must be >= 1");
  job = TinyJob();
  job.scenario.controller.kind = ControllerKind::kAdrc;
  job.space_file = "ladrc.json";
  EXPECT_EQ(job.Validate(),
            "ladrc.json: $.controller = \"ladrc\": this search space is for another controller "
            "than --controller adrc");
  job = TinyJob();
  for (auto& l : job.scenario.controller.ladrc) l.omega_o = 5000.0;
  EXPECT_EQ(job.Validate().rfind("$.dimensions[0] (ladrc.omega_o): the start value", 0), 0u)
      << job.Validate();
  job = TinyJob();
  job.scenario.plant.l1 = 0.0;  // a relative perturbation of 0 would change nothing
  job.perturbation.parameters[0].name = "l1";
  EXPECT_EQ(job.Validate().rfind("--perturb: ", 0), 0u) << job.Validate();
  EXPECT_THROW(RunTuneJob(job, TuneRunOptions{}), std::invalid_argument);

  TuneRunOptions run;
  run.threads = -1;
  EXPECT_EQ(run.Validate(), "--threads = -1: must be >= 1 (or 0 = all cores)");
  run = TuneRunOptions{};
  run.checkpoint_every = 0;
  EXPECT_EQ(run.Validate(), "--checkpoint-every = 0: must be >= 1");
  EXPECT_THROW(RunTuneJob(TinyJob(), run), std::invalid_argument);
}

}  // namespace
}  // namespace adrc
