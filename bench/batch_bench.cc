// Throughput of the Monte Carlo batch runner (issue 3): runs of the full 60 s paper scenario
// (scenarios/paper.json, fuzzy-adrc, masses and inertias ±20 % by LHS) per second on 1 and on
// 2 worker threads, and the parallel efficiency E = rate(2) / (2 · rate(1)).
//
//   BM_BatchPaper/threads:T   one BatchRunner::Run of kRunsPerBatch runs per iteration
//                             (wall time; items_per_second = runs/s). The threads:2 case also
//                             reports parallel_efficiency against the threads:1 case measured
//                             just before it in the same process.
//
// Target (issue 3): E ≥ 0.9 on 2 threads, and 1,000 runs for one controller in < 40 s on the
// 2-core machine (≥ 25 runs/s). Each iteration uses a new base seed, so every run is new work.
//
// Run: ./build/adrc_bench --benchmark_filter=BatchPaper --benchmark_min_time=5
// (on an otherwise idle machine: other load on the cores lowers the 2-thread figure).
//
//   BM_BatchSetup/configs:C   what a batch costs besides its steps: one BatchRunner::Run on 1
//                             thread of 8 runs × C configurations of the robot scenario
//                             (scenarios/robot.json) cut to one control period, so the time is
//                             the set-up (lanes, controllers, scenario copies) and the results.
//                             A tune pays it once per evaluation, a chunk of an MPI batch once
//                             per chunk.

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "src/batch/batch_runner.h"
#include "src/batch/plant_perturbation.h"
#include "src/io/inputs/scenario_json.h"

namespace adrc {
namespace {

constexpr int kRunsPerBatch = 16;
double g_one_thread_rate = 0.0;  // runs/s of threads:1, for the efficiency of threads:2

void BM_BatchPaper(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const Scenario base = LoadScenarioFile(std::string(ADRC_SOURCE_DIR) + "/scenarios/paper.json");
  PerturbationSpec spec;
  for (const char* n : {"m0", "m1", "m2", "J0", "J1", "J2"}) {
    spec.parameters.push_back({n, PerturbationKind::kUniform, 20.0});
  }
  const BatchRunner runner(threads);
  std::uint64_t seed = 1;
  long runs = 0, diverged = 0;
  double seconds = 0.0;  // wall time inside Run() (the same as the benchmark's real time)
  for (auto _ : state) {
    state.PauseTiming();
    const auto samples = SamplePerturbations(spec, base.plant, base.hardware, kRunsPerBatch, seed,
                                             SamplingMethod::kLhs);
    seed += kRunsPerBatch;
    state.ResumeTiming();
    const auto t0 = std::chrono::steady_clock::now();
    const auto results = runner.Run(base, base.controller, samples);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (const RunResult& r : results) diverged += r.status != RunStatus::kCompleted;
    runs += kRunsPerBatch;
    benchmark::DoNotOptimize(results.data());
  }
  state.SetItemsProcessed(runs);
  state.counters["runs_per_s"] =
      benchmark::Counter(static_cast<double>(runs), benchmark::Counter::kIsRate);
  state.counters["diverged"] = static_cast<double>(diverged);
  state.counters["threads"] = threads;
  const double rate = seconds > 0 ? static_cast<double>(runs) / seconds : 0.0;
  if (threads == 1) g_one_thread_rate = rate;
  if (threads > 1 && g_one_thread_rate > 0) {
    state.counters["parallel_efficiency"] = rate / (threads * g_one_thread_rate);
  }
}
BENCHMARK(BM_BatchPaper)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

void BM_BatchSetup(benchmark::State& state) {
  const int configs = static_cast<int>(state.range(0));
  Scenario base = LoadScenarioFile(std::string(ADRC_SOURCE_DIR) + "/scenarios/robot.json");
  base.simulation.duration = base.controller.sample_time;
  PerturbationSpec spec;
  spec.parameters.push_back({"m0", PerturbationKind::kUniform, 20.0});
  const auto samples =
      SamplePerturbations(spec, base.plant, base.hardware, 8, 1, SamplingMethod::kLhs);
  const std::vector<ControllerConfig> candidates(static_cast<std::size_t>(configs),
                                                 base.controller);
  const BatchRunner runner(1);
  for (auto _ : state) {
    const auto results = runner.Run(base, candidates, samples);
    benchmark::DoNotOptimize(results.data());
  }
  state.SetItemsProcessed(state.iterations() * 8 * configs);
}
BENCHMARK(BM_BatchSetup)->Arg(1)->Arg(4)->ArgName("configs")->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace adrc
