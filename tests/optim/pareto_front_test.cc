// The Pareto front: dominated points are marked and the rest are mutually non-dominated, the knee
// is the point farthest from the line joining the extremes (normalized), the ε sweep runs
// geometrically between its ends, and bad --pareto / --points are refused with what is allowed;
// a real sweep (ladrc, short robot-like scenario) gives mutually non-dominated points whose gain
// sets reproduce their figures on the training runs, and a resumed sweep takes the finished
// points as they are and ends as the uninterrupted one. With --pareto-start first the points
// after the first run at once, their evaluations in shared batches, and each ends exactly as its
// tune job run alone (on another thread count); interrupted with three points under way, the
// sweep resumes to the same front.
#include "optim/tuner/pareto_front.h"

#include <gtest/gtest.h>

#include <map>

#include "optim/tuner/pareto_sweep.h"
#include "tests/batch/counting_evaluator.h"
#include "tests/optim/tune_test_util.h"

namespace adrc {
namespace {

void ExpectMutuallyNonDominated(const std::vector<FrontPoint>& p) {
  for (const FrontPoint& a : p) {
    for (const FrontPoint& b : p) {
      if (a.dominated || b.dominated) continue;
      EXPECT_FALSE(a.objective <= b.objective && a.metric <= b.metric &&
                   (a.objective < b.objective || a.metric < b.metric))
          << a.objective << "," << a.metric << " dominates " << b.objective << "," << b.metric;
    }
  }
}

TEST(ParetoFront, MarksTheDominatedPointsAndTheKnee) {
  // (J, m): a convex front (0, 3, 4, 5 are the front; 1 and 2 are dominated by 3).
  std::vector<FrontPoint> p = {{1.0, 10.0}, {2.5, 6.0}, {2.0, 5.0}, {2.0, 4.0},
                               {3.0, 2.0},  {6.0, 1.0}, {2.0, 4.0}};
  const std::optional<std::size_t> knee = MarkFront(&p);
  EXPECT_FALSE(p[0].dominated);
  EXPECT_TRUE(p[1].dominated);
  EXPECT_TRUE(p[2].dominated);
  EXPECT_FALSE(p[3].dominated);
  EXPECT_FALSE(p[6].dominated);  // equal to 3: neither dominates
  ExpectMutuallyNonDominated(p);
  // Normalized by J ∈ [1, 6], m ∈ [1, 10]: point 3 (0.2, 0.333) and point 4 (0.4, 0.111) are
  // 0.467/√2 and 0.489/√2 from the line J' + m' = 1: the knee is 4.
  ASSERT_TRUE(knee.has_value());
  EXPECT_EQ(*knee, 4u);
  EXPECT_TRUE(p[4].knee);
  EXPECT_EQ(std::count_if(p.begin(), p.end(), [](const FrontPoint& f) { return f.knee; }), 1);

  std::vector<FrontPoint> two = {{1.0, 2.0}, {2.0, 1.0}};
  EXPECT_FALSE(MarkFront(&two).has_value());  // no knee with fewer than 3 front points
  std::vector<FrontPoint> line = {{0.0, 2.0}, {1.0, 1.0}, {2.0, 0.0}};
  EXPECT_FALSE(MarkFront(&line).has_value());  // all on the line
}

TEST(ParetoFront, TheEpsilonsRunGeometricallyFromTheOptimumToTheLeastMetricSeen) {
  EXPECT_DOUBLE_EQ(SweepEpsilon(100.0, 1.0, 1, 3), 10.0);
  EXPECT_DOUBLE_EQ(SweepEpsilon(100.0, 1.0, 2, 3), 1.0);
  EXPECT_DOUBLE_EQ(SweepEpsilon(100.0, 100.0, 1, 2), 50.0);  // no room: down to half
}

TEST(ParetoFront, RefusesBadParetoAndPointsWithWhatIsAllowed) {
  ConstraintMetric m;
  EXPECT_EQ(ParseParetoMetric("itae", &m),
            "--pareto = \"itae\": not a metric of a front; allowed: total_variation, rms_torque, "
            "peak_after_start");
  EXPECT_NE(ParseParetoMetric("saturation", &m), "");
  ASSERT_EQ(ParseParetoMetric("rms_torque", &m), "");
  EXPECT_EQ(m, ConstraintMetric::kRmsTorque);
  ParetoOptions o;
  o.points = 1;
  EXPECT_EQ(ValidateParetoOptions(o, 100), "--points = 1: must be in [2, 50]");
  o.points = 51;
  EXPECT_EQ(ValidateParetoOptions(o, 1000), "--points = 51: must be in [2, 50]");
  o.points = 8;
  EXPECT_EQ(ValidateParetoOptions(o, 15),
            "--points = 8: at most --budget / 2 = 7 (each point needs evaluations of its own)");
  EXPECT_EQ(ValidateParetoOptions(o, 16), "");
}

TuneJob SweepJob() { return tune_test::RobotLikeLadrcJob(3.0, 60, 2, 3); }

void ExpectSamePoints(const ParetoResult& a, const ParetoResult& b) {
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_EQ(a.points[i].index, b.points[i].index) << i;
    EXPECT_EQ(a.points[i].best_x, b.points[i].best_x) << i;
    EXPECT_EQ(a.points[i].objective, b.points[i].objective) << i;
    EXPECT_EQ(a.points[i].metric, b.points[i].metric) << i;
    EXPECT_EQ(a.points[i].evaluations, b.points[i].evaluations) << i;
    EXPECT_EQ(a.points[i].validation_objective, b.points[i].validation_objective) << i;
    EXPECT_EQ(a.points[i].dominated, b.points[i].dominated) << i;
    EXPECT_EQ(a.points[i].knee, b.points[i].knee) << i;
  }
}

TEST(ParetoSweep, PointsAreNonDominatedReproduceTheirFiguresAndResumeToTheSameFront) {
  const TuneJob job = SweepJob();
  ParetoOptions o;
  o.metric = ConstraintMetric::kTotalVariation;
  o.points = 4;
  ParetoRunOptions run;
  run.threads = 2;
  const ParetoResult full = RunParetoSweep(job, o, run);
  ASSERT_EQ(full.points.size(), 4u);
  EXPECT_FALSE(full.interrupted);
  std::vector<FrontPoint> front;
  for (const ParetoPoint& p : full.points) front.push_back({p.objective, p.metric, p.dominated});
  ExpectMutuallyNonDominated(front);
  EXPECT_GE(
      std::count_if(front.begin(), front.end(), [](const FrontPoint& f) { return !f.dominated; }),
      2);
  // The sweep traces a trade-off: the tightest bound has the least metric and more ITAE.
  EXPECT_LT(full.points.back().metric, 0.5 * full.points.front().metric);
  EXPECT_GT(full.points.back().objective, full.points.front().objective);

  // Each point's gains, simulated on the training runs, give its objective and metric exactly.
  const BatchRunner runner(2);
  for (const ParetoPoint& p : full.points) {
    double epsilon = 0.0;
    std::vector<ParetoPoint> before(full.points.begin(), full.points.begin() + p.index);
    const TuneJob point_job = NextParetoPointJob(job, o, before, &epsilon);
    EXPECT_EQ(epsilon, p.epsilon);
    const TuningObjective train(
        job.scenario, job.space,
        SamplePerturbations(job.perturbation, job.scenario.plant, job.scenario.hardware,
                            job.train_seeds, job.seed, SamplingMethod::kLhs),
        point_job.objective, runner);
    const TuningObjective::Evaluation e =
        train.EvaluateConfig(job.space.Apply(job.scenario.controller, p.best_x));
    EXPECT_EQ(e.objective, p.objective) << p.index;
    EXPECT_EQ(e.constraint_values.back(), p.metric) << p.index;
  }

  // Interrupted in point 2: the finished points 0 and 1 are kept, point 2 replays.
  volatile bool stop = false;
  ParetoRunOptions first = run;
  first.stop = &stop;
  std::vector<TuningRecord> point_history;
  std::vector<ParetoPoint> finished;
  first.point_done = [&](const ParetoPoint& p, const TuneJob&, const TuneJobResult&) {
    finished.push_back(p);
  };
  first.checkpoint = [&](const TuneJob&, int k, const std::vector<TuningRecord>& h) {
    if (k == 2) {
      point_history = h;
      if (h.size() >= 5) stop = true;
    }
  };
  first.checkpoint_every = 1;
  const ParetoResult interrupted = RunParetoSweep(job, o, first);
  EXPECT_TRUE(interrupted.interrupted);
  ASSERT_EQ(finished.size(), 2u);
  ParetoRunOptions again = run;
  again.finished = finished;
  again.replay[2] = point_history;
  int recomputed = 0;
  again.point_done = [&](const ParetoPoint&, const TuneJob&, const TuneJobResult&) {
    ++recomputed;
  };
  const ParetoResult resumed = RunParetoSweep(job, o, again);
  EXPECT_EQ(recomputed, 2);  // points 2 and 3 only
  ExpectSamePoints(resumed, full);
}

TEST(ParetoSweep, FromTheFirstPointThePointsRunAtOnceEachAsItsJobAlone) {
  const TuneJob job = SweepJob();
  ParetoOptions o;
  o.metric = ConstraintMetric::kTotalVariation;
  o.points = 4;
  o.start = ParetoStart::kFirstPoint;
  const BatchRunner runner(2);
  const CountingEvaluator counting(runner);
  ParetoRunOptions run;
  run.threads = 2;
  run.evaluator = &counting;
  const ParetoResult full = RunParetoSweep(job, o, run);
  ASSERT_EQ(full.points.size(), 4u);
  EXPECT_FALSE(full.interrupted);
  EXPECT_LT(full.points.back().metric, full.points.front().metric);

  // Point 0 is the job's own tune; each later point equals its job run alone, on 1 thread.
  int after_first = 0;
  for (const ParetoPoint& p : full.points) {
    double epsilon = 0.0;
    const TuneJob point_job = ParetoPointJobAt(job, o, {full.points.front()}, p.index, &epsilon);
    EXPECT_EQ(epsilon, p.epsilon);
    if (p.index == 0) continue;
    TuneRunOptions alone;
    alone.threads = 1;
    const TuneJobResult r = RunTuneJob(point_job, alone);
    EXPECT_EQ(r.summary.best_x, p.best_x) << p.index;
    EXPECT_EQ(r.summary.final_objective, p.objective) << p.index;
    EXPECT_EQ(r.summary.evaluations, p.evaluations) << p.index;
    after_first += p.evaluations + 2;  // and the two held-out evaluations
  }
  // Their evaluations went out side by side: fewer batches than evaluations.
  EXPECT_LT(counting.calls.load(), full.points.front().evaluations + 2 + after_first * 2 / 3);

  // Stopped with points 1-3 under way: point 0 is kept, the three replay their histories.
  volatile bool stop = false;
  ParetoRunOptions first = run;
  first.stop = &stop;
  first.checkpoint_every = 1;
  std::vector<ParetoPoint> finished;
  std::map<int, std::vector<TuningRecord>> histories;
  first.point_done = [&](const ParetoPoint& p, const TuneJob&, const TuneJobResult&) {
    finished.push_back(p);
  };
  first.checkpoint = [&](const TuneJob&, int k, const std::vector<TuningRecord>& h) {
    if (k == 0) return;
    histories[k] = h;
    if (k == 2 && h.size() >= 4) stop = true;
  };
  const ParetoResult interrupted = RunParetoSweep(job, o, first);
  EXPECT_TRUE(interrupted.interrupted);
  ASSERT_GE(finished.size(), 1u);
  EXPECT_EQ(finished.front().index, 0);
  EXPECT_EQ(PointsUnderWay(o, {finished.front()}), (std::vector<int>{1, 2, 3}));
  ParetoRunOptions again = run;
  again.finished = {finished.front()};
  again.replay = histories;
  const ParetoResult resumed = RunParetoSweep(job, o, again);
  ExpectSamePoints(resumed, full);
}

}  // namespace
}  // namespace adrc
