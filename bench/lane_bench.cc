// Speed of the batched closed loop (src/sim/lane_simulator.h) against the single-run path, on
// one thread, side by side in one run (issue 15):
//
//   BM_ClosedLoopLanes/<controller>/<K>/<isa>   16 runs of 60 s of the paper scenario with the
//       drives and sensors of BM_ClosedLoopHardware (every option on) per iteration, K in
//       lockstep (K = 1: each run alone, RunClosedLoop) with the lane kernels compiled for
//       <isa> (0 baseline, 1 AVX2, 2 AVX-512; skipped where the CPU lacks it).
//       items_per_second = control steps per second per core.
//
// Run: ./build/adrc_bench --benchmark_filter=Lanes --benchmark_min_time=1

#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "bench/full_hardware.h"
#include "src/control/controller.h"
#include "src/io/inputs/scenario_json.h"
#include "src/sim/controller_for_plant.h"
#include "src/sim/lane_simulator.h"

namespace adrc {
namespace {

constexpr int kRunsPerIteration = 16;

// kRunsPerIteration seeds of one scenario, one controller per lane; counts the steps.
class SeedSource final : public LaneJobSource {
 public:
  SeedSource(const Scenario& s, int lanes) : scenario_(s) {
    for (int i = 0; i < lanes; ++i) {
      controllers_.push_back(MakeControllerForPlant(s.controller, s.nominal, s.hardware));
    }
  }
  void Restart(std::uint64_t first_seed) {
    next_ = 0;
    first_seed_ = first_seed;
  }
  bool Next(int lane, LaneJob* job) override {
    if (next_ == kRunsPerIteration) return false;
    job->scenario = &scenario_;
    job->controller = controllers_[static_cast<std::size_t>(lane)].get();
    job->seed = first_seed_ + static_cast<std::uint64_t>(next_);
    job->id = static_cast<std::size_t>(next_++);
    return true;
  }
  void Finish(const LaneJob&, RunResult&& result) override {
    steps += result.steps;
    if (result.status != RunStatus::kCompleted) failed = true;
  }
  std::int64_t steps = 0;
  bool failed = false;

 private:
  const Scenario& scenario_;
  std::vector<std::unique_ptr<Controller>> controllers_;
  int next_ = 0;
  std::uint64_t first_seed_ = 0;
};

void BM_ClosedLoopLanes(benchmark::State& state, ControllerKind kind) {
  LaneOptions options;
  options.lanes = static_cast<int>(state.range(0));
  options.isa = static_cast<InstructionSet>(state.range(1));
  if (!Supports(options.isa)) {
    state.SkipWithError("this CPU lacks the instruction set");
    return;
  }
  Scenario s = LoadScenarioFile(std::string(ADRC_SOURCE_DIR) + "/scenarios/paper.json");
  s.controller.kind = kind;
  s.hardware = FullHardware();
  SeedSource source(s, options.lanes);
  std::uint64_t seed = s.seed;
  for (auto _ : state) {
    source.Restart(seed);
    seed += kRunsPerIteration;
    RunClosedLoopsInLanes(source, options);
  }
  if (source.failed) state.SkipWithError("a run of the paper scenario did not complete");
  state.SetItemsProcessed(source.steps);
}

void LaneArguments(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kMillisecond)->ArgNames({"K", "isa"});
  b->Args({1, 0});
  for (int isa = 0; isa < 3; ++isa) {
    for (int k : {2, 4, 8}) b->Args({k, isa});
  }
}

BENCHMARK_CAPTURE(BM_ClosedLoopLanes, fuzzy_adrc, ControllerKind::kFuzzyAdrc)->Apply(LaneArguments);
BENCHMARK_CAPTURE(BM_ClosedLoopLanes, adrc, ControllerKind::kAdrc)->Apply(LaneArguments);
BENCHMARK_CAPTURE(BM_ClosedLoopLanes, ladrc, ControllerKind::kLadrc)->Apply(LaneArguments);
BENCHMARK_CAPTURE(BM_ClosedLoopLanes, ctc_pd, ControllerKind::kCtcPd)->Apply(LaneArguments);

}  // namespace
}  // namespace adrc
