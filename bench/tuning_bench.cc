// Throughput of the tuning objective: evaluations per second of the default `adrc tune`
// objective (fuzzy-adrc, the shipped search space optim/spaces/fuzzy-adrc.json, 8 training runs
// of 60 s with masses and inertias ±20 % by LHS, mean ITAE), on 1 and 2 worker threads, on the
// paper scenario (ideal hardware) and on the robot scenario (scenarios/robot.json: limited,
// lagging drives, pose noise, encoders, latency; the main job's objective).
//
//   BM_TuningObjectivePaper/threads:T/lanes:L   one TuningObjective::Evaluate per iteration (wall
//   time;
//                                       items_per_second = evaluations/s); the points cycle
//                                       through the start point and 15 fixed points of a
//                                       scrambled grid of the unit cube, as a search visits
//                                       both good and poor gains.
//   BM_TuningObjectiveRobot/threads:T/lanes:L   the same on scenarios/robot.json.
//   L = 1 runs each training run alone (RunClosedLoop, the path before the batched loop), L = 0
//   runs them in this CPU's lanes (src/sim/lane_simulator.h; the same objective values), L = 4
//   at most 4 lanes (robot only): what each of 2 threads runs, as each gets 4 of the 8 runs.
//   BM_TuningObjectiveMainJob/threads:2/lanes:L   the robot objective with the main job's 12
//   training runs (scripts/main-job.sh). L = 0: the lanes src/batch/lanes_per_task.h chooses
//   (8 per task on AVX-512), L = 4: at most 4, what halving the lanes to the task's share of 6
//   gave before.
//
// Run: ./build/adrc_bench --benchmark_filter=TuningObjective --benchmark_min_time=10
// (on an otherwise idle machine; a default tune of 1000 evaluations then takes about
// 1000 / rate seconds plus the 16 held-out validation runs of the start and the best gains).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "optim/tuner/tuning_objective.h"
#include "src/batch/batch_runner.h"
#include "src/batch/plant_perturbation.h"
#include "src/io/inputs/scenario_json.h"
#include "src/io/inputs/search_space_json.h"

namespace adrc {
namespace {

constexpr int kTrainingRuns = 8;
constexpr int kMainJobTrainingRuns = 12;  // scripts/main-job.sh --train-seeds

// The start point, then points of a fixed low-discrepancy sequence (additive recurrence with
// the golden ratio's generalization), kept near the start so that few candidates diverge.
std::vector<std::vector<double>> BenchmarkPoints(const std::vector<double>& start) {
  std::vector<std::vector<double>> points{start};
  const double alpha = 0.7548776662466927;  // 1/plastic number
  for (int k = 1; k < 16; ++k) {
    std::vector<double> x = start;
    for (std::size_t d = 0; d < x.size(); ++d) {
      const double u = static_cast<double>(k) * alpha * static_cast<double>(d + 1);
      const double frac = u - static_cast<double>(static_cast<std::int64_t>(u));
      x[d] = std::min(1.0, std::max(0.0, x[d] + 0.3 * (frac - 0.5)));
    }
    points.push_back(std::move(x));
  }
  return points;
}

void TuningObjectiveBenchmark(benchmark::State& state, const char* scenario_file,
                              int training_runs = kTrainingRuns) {
  const int threads = static_cast<int>(state.range(0));
  const int lanes = static_cast<int>(state.range(1));
  const Scenario base = LoadScenarioFile(std::string(ADRC_SOURCE_DIR) + "/" + scenario_file);
  const SearchSpace space = LoadSearchSpaceFile(DefaultSearchSpacePath(ControllerKind::kFuzzyAdrc));
  PerturbationSpec spec;
  for (const char* n : {"m0", "m1", "m2", "J0", "J1", "J2"}) {
    spec.parameters.push_back({n, PerturbationKind::kUniform, 20.0});
  }
  const auto runs =
      SamplePerturbations(spec, base.plant, base.hardware, training_runs, 1, SamplingMethod::kLhs);
  const BatchRunner runner(threads, lanes);
  const TuningObjective objective(base, space, runs, ObjectiveOptions{}, runner);
  const auto points = BenchmarkPoints(space.StartPoint(base.controller));
  std::size_t k = 0;
  long evaluations = 0, diverged = 0;
  for (auto _ : state) {
    const TuningObjective::Evaluation e = objective.Evaluate(points[k++ % points.size()]);
    diverged += e.diverged;
    ++evaluations;
    benchmark::DoNotOptimize(e.objective);
  }
  state.SetItemsProcessed(evaluations);
  state.counters["evals_per_s"] =
      benchmark::Counter(static_cast<double>(evaluations), benchmark::Counter::kIsRate);
  state.counters["diverged_runs"] = static_cast<double>(diverged);
  state.counters["threads"] = threads;
  state.counters["lanes"] = lanes;
}

void BM_TuningObjectivePaper(benchmark::State& state) {
  TuningObjectiveBenchmark(state, "scenarios/paper.json");
}
void BM_TuningObjectiveRobot(benchmark::State& state) {
  TuningObjectiveBenchmark(state, "scenarios/robot.json");
}
void BM_TuningObjectiveMainJob(benchmark::State& state) {
  TuningObjectiveBenchmark(state, "scenarios/robot.json", kMainJobTrainingRuns);
}
// lanes 1: each run alone (the path before the batched loop); 0: this CPU's lanes.
BENCHMARK(BM_TuningObjectivePaper)
    ->ArgsProduct({{1, 2}, {1, 0}})
    ->ArgNames({"threads", "lanes"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_TuningObjectiveRobot)
    ->ArgsProduct({{1, 2}, {1, 0, 4}})
    ->ArgNames({"threads", "lanes"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_TuningObjectiveMainJob)
    ->ArgsProduct({{2}, {0, 4}})
    ->ArgNames({"threads", "lanes"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace adrc
