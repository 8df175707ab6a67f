// Cost of one FuzzyGainScheduler::Evaluate() call (one channel, both outputs), the per-channel
// per-step overhead of fuzzy-adrc over adrc.
//
// The inputs cycle through a precomputed table of random (e, ė) pairs (spanning the clamp and
// beyond, so every cell and the shoulders are hit) to defeat constant folding and branch
// prediction on a single point; the outputs are accumulated and kept alive.

#include <benchmark/benchmark.h>

#include <array>
#include <cstddef>
#include <random>

#include "src/control/controller_gains.h"
#include "src/control/fuzzy_gain_scheduler.h"

namespace adrc {
namespace {

constexpr std::size_t kPoints = 1024;  // power of two: cheap wrap-around

struct Inputs {
  std::array<double, kPoints> e;
  std::array<double, kPoints> edot;
};

Inputs MakeInputs(const FuzzyChannelParams& p) {
  Inputs in;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> unit(-1.2, 1.2);
  for (std::size_t n = 0; n < kPoints; ++n) {
    in.e[n] = unit(rng) / p.ke;
    in.edot[n] = unit(rng) / p.kec;
  }
  return in;
}

void RunEvaluate(benchmark::State& state, const FuzzyChannelParams& params) {
  const FuzzyGainScheduler scheduler(params, DefaultFuzzyRules());
  const Inputs in = MakeInputs(params);
  std::size_t n = 0;
  double sum = 0.0;
  for (auto _ : state) {
    double d1, d2;
    scheduler.Evaluate(in.e[n], in.edot[n], &d1, &d2);
    sum += d1 + d2;
    n = (n + 1) & (kPoints - 1);
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations());
}

void BM_FuzzyGainSchedulerEvaluate(benchmark::State& state) {
  RunEvaluate(state, FuzzyChannelParams{});
}
BENCHMARK(BM_FuzzyGainSchedulerEvaluate);

void BM_FuzzyGainSchedulerEvaluateShaped(benchmark::State& state) {
  FuzzyChannelParams p;
  p.input_shape = 1.7;
  p.output_shape = 0.6;
  RunEvaluate(state, p);
}
BENCHMARK(BM_FuzzyGainSchedulerEvaluateShaped);

// Latency of a dependent chain: each call's input depends on the previous output, as in the
// closed loop (measures latency rather than throughput).
void BM_FuzzyGainSchedulerEvaluateDependent(benchmark::State& state) {
  const FuzzyChannelParams params;
  const FuzzyGainScheduler scheduler(params, DefaultFuzzyRules());
  const Inputs in = MakeInputs(params);
  std::size_t n = 0;
  double feedback = 0.0;
  for (auto _ : state) {
    double d1, d2;
    scheduler.Evaluate(in.e[n] + feedback, in.edot[n], &d1, &d2);
    feedback = 1e-12 * (d1 + d2);
    n = (n + 1) & (kPoints - 1);
  }
  benchmark::DoNotOptimize(feedback);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FuzzyGainSchedulerEvaluateDependent);

}  // namespace
}  // namespace adrc
