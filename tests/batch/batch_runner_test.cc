// The batch runner: results in run order and equal to a direct RunClosedLoop of each run,
// bitwise the same for 1 and 2 threads; several configurations on the same runs; the stop
// flag, progress and trace callbacks; a deliberately unstable gain set gives diverged runs and
// the batch completes; one run diverging leaves the others untouched; BatchOptions::threads
// sets the size of the arena a run executes in; the analysis' statistics match a direct
// computation on a small batch.
#include "src/batch/batch_runner.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numeric>
#include <set>

#include "src/batch/robustness_analysis.h"
#include "src/batch/run_statistics.h"
#include "src/io/inputs/scenario_json.h"
#include "src/sim/closed_loop_simulator.h"

namespace adrc {
namespace {

Scenario ShortScenario(double duration = 2.0) {
  Scenario s = LoadScenarioFile("scenarios/paper.json");
  s.simulation.duration = duration;
  return s;
}

PerturbationSpec MassesAndInertias() {
  PerturbationSpec spec;
  for (const char* n : {"m0", "m1", "m2", "J0", "J1", "J2"}) {
    spec.parameters.push_back({n, PerturbationKind::kUniform, 20.0});
  }
  return spec;
}

void ExpectSameResult(const RunResult& a, const RunResult& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.seed, b.seed);
  for (int ch = 0; ch < 4; ++ch) {
    EXPECT_EQ(a.metrics.channel[static_cast<std::size_t>(ch)].itae,
              b.metrics.channel[static_cast<std::size_t>(ch)].itae);
    EXPECT_EQ(a.metrics.channel[static_cast<std::size_t>(ch)].max_abs,
              b.metrics.channel[static_cast<std::size_t>(ch)].max_abs);
  }
  EXPECT_EQ(a.metrics.control_effort, b.metrics.control_effort);
  EXPECT_EQ(a.final_state.q, b.final_state.q);
}

TEST(BatchRunner, ResultsAreInRunOrderAndEqualToDirectRunsWhateverTheThreads) {
  const Scenario base = ShortScenario();
  const auto runs = SamplePerturbations(MassesAndInertias(), base.plant, base.hardware, 6, 21,
                                        SamplingMethod::kLhs);
  BatchOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const std::vector<RunResult> r1 = RunBatch(base, base.controller, runs, one);
  const std::vector<RunResult> r2 = RunBatch(base, base.controller, runs, two);
  ASSERT_EQ(r1.size(), runs.size());
  ASSERT_EQ(r2.size(), runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    SCOPED_TRACE(i);
    ExpectSameResult(r1[i], r2[i]);
    EXPECT_EQ(r1[i].seed, runs[i].seed);
    Scenario s = ApplyPerturbation(base, runs[i]);
    auto c = MakeController(s.controller, s.nominal);
    ExpectSameResult(r1[i], RunClosedLoop(s, *c, runs[i].seed));
  }
  EXPECT_NE(r1[0].metrics.sum.itae, r1[1].metrics.sum.itae);
}

TEST(BatchRunner, SeveralConfigurationsShareTheRunsAndReportProgress) {
  const Scenario base = ShortScenario(1.0);
  const auto runs = SamplePerturbations(MassesAndInertias(), base.plant, base.hardware, 5, 1,
                                        SamplingMethod::kRandom);
  std::vector<ControllerConfig> configs(2, base.controller);
  configs[1].kind = ControllerKind::kLadrc;
  std::vector<long> done;
  std::vector<int> traced_rows(runs.size() * 2, 0);
  struct Counter final : TraceSink {
    int* rows;
    void Append(const TraceRow&) override { ++*rows; }
  };
  std::vector<Counter> counters(runs.size() * 2);
  BatchOptions options;
  options.threads = 2;
  options.progress = [&](const BatchProgress& p) {
    EXPECT_EQ(p.total, 10);
    done.push_back(p.done);
  };
  options.trace = [&](std::size_t c, std::size_t i) -> TraceSink* {
    if (i != 3) return nullptr;
    counters[c * runs.size() + i].rows = &traced_rows[c * runs.size() + i];
    return &counters[c * runs.size() + i];
  };
  BatchRunner runner(2);
  EXPECT_EQ(runner.threads(), 2);
  const auto results = runner.Run(base, configs, runs, options);
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(done.size(), 10u);
  EXPECT_TRUE(std::is_sorted(done.begin(), done.end()));
  EXPECT_EQ(done.back(), 10);
  EXPECT_EQ(traced_rows[3], 1000);
  EXPECT_EQ(traced_rows[runs.size() + 3], 1000);
  EXPECT_EQ(traced_rows[0], 0);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    ExpectSameResult(results[0][i], runner.Run(base, configs[0], std::span(&runs[i], 1))[0]);
    EXPECT_NE(results[0][i].metrics.sum.itae, results[1][i].metrics.sum.itae);
  }
}

TEST(BatchRunner, AStopFlagLeavesRunsInterrupted) {
  const Scenario base = ShortScenario(1.0);
  const auto runs = SamplePerturbations({}, base.plant, base.hardware, 4, 1, SamplingMethod::kLhs);
  const volatile bool stop = true;
  BatchOptions options;
  options.threads = 2;
  options.stop = &stop;
  const auto results = RunBatch(base, base.controller, runs, options);
  ASSERT_EQ(results.size(), 4u);
  for (const RunResult& r : results) {
    EXPECT_EQ(r.status, RunStatus::kInterrupted);
    EXPECT_FALSE(IsFinished(r));
    EXPECT_EQ(r.steps, 0);
  }
}

TEST(BatchRunner, AnUnstableGainSetDivergesAndTheBatchCompletes) {
  Scenario base = ShortScenario();
  base.simulation.failure = FailureCriteria::Off();  // divergence is what this test is about
  ControllerConfig unstable = base.controller;
  unstable.kind = ControllerKind::kCtcPd;
  for (auto& g : unstable.ctc_pd) {
    g.kp = 4.0e6;
    g.kd = 4.0e3;
  }
  const auto runs = SamplePerturbations(MassesAndInertias(), base.plant, base.hardware, 4, 1,
                                        SamplingMethod::kLhs);
  const std::vector<ControllerConfig> configs = {base.controller, unstable};
  const auto results = BatchRunner(2).Run(base, configs, runs);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    EXPECT_EQ(results[0][i].status, RunStatus::kCompleted);
    EXPECT_EQ(results[1][i].status, RunStatus::kDiverged);
    EXPECT_TRUE(IsFinished(results[1][i]));
  }
  RobustnessAnalysisOptions o;
  const auto analysis = AnalyzeRobustness(results, runs, MassesAndInertias(), o);
  EXPECT_EQ(analysis[1].diverged, 4);
  EXPECT_EQ(analysis[1].completed, 0);
  EXPECT_EQ(analysis[1].metrics[4][0].n, 0);
  EXPECT_EQ(analysis[1].itae_vs_reference[4].losses, 4);
  EXPECT_DOUBLE_EQ(analysis[1].itae_vs_reference[4].win_fraction, 0.0);
  ASSERT_FALSE(analysis[1].worst.empty());
  EXPECT_EQ(analysis[1].worst.front().status, RunStatus::kDiverged);
}

// The concurrency each run of a batch sees, collected from the trace callback (called on the
// worker thread, inside the arena, once per run).
std::set<int> ConcurrencySeen(const BatchRunner& runner, int option_threads) {
  const Scenario base = ShortScenario(0.05);
  const auto runs = SamplePerturbations({}, base.plant, base.hardware, 4, 1, SamplingMethod::kLhs);
  std::mutex mutex;
  std::set<int> seen;
  BatchOptions options;
  options.threads = option_threads;
  options.trace = [&](std::size_t, std::size_t) -> TraceSink* {
    std::lock_guard<std::mutex> lock(mutex);
    seen.insert(tbb::this_task_arena::max_concurrency());
    return nullptr;
  };
  runner.Run(base, base.controller, runs, options);
  return seen;
}

TEST(BatchRunner, TheThreadsOptionSetsTheArenaOfTheCall) {
  const BatchRunner one(1), two(2);
  EXPECT_EQ(ConcurrencySeen(one, 0), std::set<int>{1});  // 0: the runner's own arena
  EXPECT_EQ(ConcurrencySeen(two, 0), std::set<int>{2});
  EXPECT_EQ(ConcurrencySeen(one, 2), std::set<int>{2});
  EXPECT_EQ(ConcurrencySeen(two, 1), std::set<int>{1});
  EXPECT_EQ(ConcurrencySeen(two, 3), std::set<int>{3});
  // The one-shot form too.
  const Scenario base = ShortScenario(0.05);
  const auto runs = SamplePerturbations({}, base.plant, base.hardware, 2, 1, SamplingMethod::kLhs);
  int seen = 0;
  BatchOptions options;
  options.threads = 1;
  options.progress = [&](const BatchProgress&) { seen = tbb::this_task_arena::max_concurrency(); };
  RunBatch(base, base.controller, runs, options);
  EXPECT_EQ(seen, 1);
}

TEST(BatchRunner, ResultsDoNotDependOnTheThreadsOption) {
  const Scenario base = ShortScenario(1.0);
  const auto runs = SamplePerturbations(MassesAndInertias(), base.plant, base.hardware, 5, 3,
                                        SamplingMethod::kLhs);
  const BatchRunner runner(1);
  BatchOptions two;
  two.threads = 2;
  const std::vector<RunResult> r1 = runner.Run(base, base.controller, runs);
  const std::vector<RunResult> r2 = runner.Run(base, base.controller, runs, two);
  ASSERT_EQ(r1.size(), r2.size());
  for (std::size_t i = 0; i < r1.size(); ++i) {
    SCOPED_TRACE(i);
    ExpectSameResult(r1[i], r2[i]);
  }
}

// The lanes (BatchOptions::lanes, src/sim/lane_simulator.h) change nothing: two
// configurations on runs that perturb the plant and the drives' torque limits (a controller of
// its own per run), on 1 and 2 threads, with a traced run among them, give the same results
// for 1, 2, 4 and 8 lanes as each run alone.
TEST(BatchRunner, ResultsDoNotDependOnTheLanes) {
  Scenario base = LoadScenarioFile("scenarios/robot.json");
  base.simulation.duration = 0.6;
  PerturbationSpec spec = MassesAndInertias();
  spec.hardware.scaled.push_back({"torque_limit", PerturbationKind::kUniform, 30.0});
  const auto runs =
      SamplePerturbations(spec, base.plant, base.hardware, 11, 5, SamplingMethod::kLhs);
  ControllerConfig other = base.controller;
  other.kind = ControllerKind::kLadrc;
  const std::vector<ControllerConfig> configs = {base.controller, other};
  const auto run_all = [&](int lanes, int threads) {
    BatchOptions options;
    options.lanes = lanes;
    options.threads = threads;
    std::vector<TraceRow> rows;
    struct Collect final : TraceSink {
      std::vector<TraceRow>* rows;
      void Append(const TraceRow& row) override { rows->push_back(row); }
    } sink;
    sink.rows = &rows;
    options.trace = [&](std::size_t c, std::size_t i) -> TraceSink* {
      return c == 1 && i == 3 ? &sink : nullptr;
    };
    auto results = BatchRunner(threads).Run(base, configs, runs, options);
    EXPECT_EQ(rows.size(), static_cast<std::size_t>(results[1][3].steps));
    return results;
  };
  const auto alone = run_all(1, 1);
  for (int threads : {1, 2}) {
    for (int lanes : {2, 4, 8}) {
      const auto batched = run_all(lanes, threads);
      for (std::size_t c = 0; c < configs.size(); ++c) {
        for (std::size_t i = 0; i < runs.size(); ++i) {
          SCOPED_TRACE(testing::Message() << "config " << c << ", run " << i << ", " << lanes
                                          << " lanes, " << threads << " threads");
          ExpectSameResult(batched[c][i], alone[c][i]);
          EXPECT_EQ(batched[c][i].final_state.v, alone[c][i].final_state.v);
          EXPECT_EQ(batched[c][i].metrics.deployment.actuator[0].peak_applied_after_start,
                    alone[c][i].metrics.deployment.actuator[0].peak_applied_after_start);
        }
      }
    }
  }
}

TEST(BatchRunner, ADivergingRunIsReportedAndLeavesTheOthersUntouched) {
  Scenario base = ShortScenario(1.0);
  base.simulation.failure = FailureCriteria::Off();
  const auto calm = SamplePerturbations(MassesAndInertias(), base.plant, base.hardware, 5, 7,
                                        SamplingMethod::kLhs);
  std::vector<PerturbationSample> runs = calm;
  runs[2].disturbance_amplitude = std::array<double, 2>{1e5, 1e5};  // [N]: throws the arm away
  BatchOptions options;
  options.threads = 2;
  const std::vector<RunResult> with = RunBatch(base, base.controller, runs, options);
  const std::vector<RunResult> without = RunBatch(base, base.controller, calm, options);
  ASSERT_EQ(with.size(), 5u);
  EXPECT_EQ(with[2].status, RunStatus::kDiverged);
  EXPECT_TRUE(IsFinished(with[2]));
  EXPECT_LT(with[2].steps, 1000);
  EXPECT_EQ(without[2].status, RunStatus::kCompleted);
  for (std::size_t i : {0u, 1u, 3u, 4u}) {
    SCOPED_TRACE(i);
    EXPECT_EQ(with[i].status, RunStatus::kCompleted);
    ExpectSameResult(with[i], without[i]);
  }
}

TEST(BatchRunner, AnalysisStatisticsMatchADirectComputation) {
  const Scenario base = ShortScenario(1.0);
  const PerturbationSpec spec = MassesAndInertias();
  const auto runs =
      SamplePerturbations(spec, base.plant, base.hardware, 12, 5, SamplingMethod::kLhs);
  std::vector<ControllerConfig> configs(2, base.controller);
  configs[1].kind = ControllerKind::kAdrc;
  const auto results = BatchRunner(2).Run(base, configs, runs);
  RobustnessAnalysisOptions o;
  o.worst_runs = 3;
  const auto analysis = AnalyzeRobustness(results, runs, spec, o);
  ASSERT_EQ(analysis.size(), 2u);

  // Direct computation for controller 1, channel y_a, ITAE.
  std::vector<double> x;
  for (const RunResult& r : results[1]) x.push_back(r.metrics.channel[1].itae);
  const double n = static_cast<double>(x.size());
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / n;
  double ss = 0;
  for (double v : x) ss += (v - mean) * (v - mean);
  std::vector<double> sorted = x;
  std::sort(sorted.begin(), sorted.end());
  const auto pct = [&](double p) {  // type 7, written out
    const double h = (n - 1) * p;
    const int lo = static_cast<int>(std::floor(h));
    return sorted[static_cast<std::size_t>(lo)] +
           (h - lo) * (sorted[static_cast<std::size_t>(std::min(lo + 1, 11))] -
                       sorted[static_cast<std::size_t>(lo)]);
  };
  const SummaryStatistics& s = analysis[1].metrics[1][0];
  EXPECT_EQ(s.n, 12);
  EXPECT_NEAR(s.mean, mean, 1e-15 * mean);
  EXPECT_NEAR(s.std, std::sqrt(ss / (n - 1)), 1e-12 * mean);
  EXPECT_DOUBLE_EQ(s.p5, pct(0.05));
  EXPECT_DOUBLE_EQ(s.p50, pct(0.50));
  EXPECT_DOUBLE_EQ(s.p95, pct(0.95));
  EXPECT_DOUBLE_EQ(s.max, sorted.back());
  EXPECT_DOUBLE_EQ(s.cvar95, sorted.back());  // m = 0.6 < 1

  // Paired differences against the reference (controller 0) on the ITAE sum.
  double dsum = 0;
  int wins = 0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const double d = results[1][i].metrics.sum.itae - results[0][i].metrics.sum.itae;
    dsum += d;
    wins += d < 0;
  }
  const PairedComparison& p = analysis[1].itae_vs_reference[4];
  EXPECT_EQ(p.n_pairs, 12);
  EXPECT_NEAR(p.mean_difference, dsum / 12.0, 1e-15);
  EXPECT_EQ(p.wins, wins);
  EXPECT_LE(p.ci.low, p.mean_difference);
  EXPECT_GE(p.ci.high, p.mean_difference);
  EXPECT_EQ(analysis[0].itae_vs_reference[4].mean_difference, 0.0);

  // Worst runs: the largest ITAE sums, in decreasing order.
  std::vector<double> itae;
  for (const RunResult& r : results[0]) itae.push_back(r.metrics.sum.itae);
  std::vector<double> top = itae;
  std::sort(top.rbegin(), top.rend());
  ASSERT_EQ(analysis[0].worst.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(analysis[0].worst[k].itae_sum, top[k]);

  // Sensitivity: Spearman of m0's relative change with the ITAE sum.
  std::vector<double> m0;
  for (const auto& r : runs) m0.push_back(r.relative[0]);
  ASSERT_EQ(analysis[0].sensitivity.size(), 6u);
  EXPECT_EQ(analysis[0].sensitivity[0].dimension, "m0");
  EXPECT_DOUBLE_EQ(analysis[0].sensitivity[0].spearman_itae, SpearmanCorrelation(m0, itae));
}

TEST(BatchRunner, EnvelopeIsThePointwisePercentileOfTheTraces) {
  const Scenario base = ShortScenario(1.0);
  const auto runs = SamplePerturbations(MassesAndInertias(), base.plant, base.hardware, 5, 1,
                                        SamplingMethod::kLhs);
  std::vector<ErrorNormTrace> traces;
  for (std::size_t i = 0; i < runs.size(); ++i) traces.emplace_back(10);
  BatchOptions options;
  options.trace = [&](std::size_t, std::size_t i) -> TraceSink* { return &traces[i]; };
  RunBatch(base, base.controller, runs, options);
  std::vector<const ErrorNormTrace*> ptrs;
  for (const auto& t : traces) ptrs.push_back(&t);
  const PercentileEnvelope env = EndEffectorEnvelope(ptrs);
  ASSERT_EQ(env.time.size(), 100u);  // 1000 steps, every 10th
  EXPECT_DOUBLE_EQ(env.time[1], 0.01);
  for (std::size_t k = 0; k < env.time.size(); k += 17) {
    std::vector<double> col;
    for (const auto& t : traces) col.push_back(t.end_effector()[k]);
    std::sort(col.begin(), col.end());
    EXPECT_DOUBLE_EQ(env.p50[k], col[2]);
    EXPECT_DOUBLE_EQ(env.p5[k], col[0] + 0.2 * (col[1] - col[0]));
    EXPECT_LE(env.p5[k], env.p95[k]);
  }
}

}  // namespace
}  // namespace adrc
