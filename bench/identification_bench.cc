// Identification speed (target: equation error on 60 s of 1 kHz data, 60,000 samples, < 2 s
// on the 2-core machine).
//
//   build/adrc_bench --benchmark_filter=Identification
//
// The log: the paper's robot with perturbed masses and inertias tracking an exciting
// trajectory (adrc excite's design), ±5 N end-effector force logged, measurement noise on q, v
// and τ. Everything after the CSV is parsed is timed: the differentiator and the interval
// table, the regressor by Ceres autodiff, both Levenberg–Marquardt passes, the
// identifiability analysis with its errors-in-variables check, the covariance and the fit
// statistics. Variants: the default (disjoint 0.1 s windows: 594 equations from 60,000
// samples), every sample an equation (--stride 1: 59,900 overlapping equations), a Huber loss,
// the geometry (r, b, d, l2) too (autodiff at every iteration), the CSV parsing alone, and the
// output-error refinement on 10 s.

#include <benchmark/benchmark.h>

#include "optim/identification/excitation.h"
#include "optim/identification/identifier.h"
#include "src/io/inputs/identification_log.h"
#include "src/sim/counter_random.h"
#include "src/sim/scenario.h"

namespace adrc {
namespace {

const std::vector<LogSample>& Rows() {
  static const std::vector<LogSample> rows = [] {
    Scenario s = PaperScenario();
    s.plant.m0 *= 1.1;
    s.plant.m2 *= 1.3;
    s.plant.J0 *= 0.8;
    s.plant.J2 *= 1.2;
    s.plant.viscous = {0.05, 0.05, 0.02, 0.03};
    ExcitationDesignOptions o;
    o.duration = 60.0;
    o.period = 10.0;
    o.budget = 600;
    const ExcitationDesign d = DesignExcitation(s.nominal, ExcitationLimits{}, o);
    std::vector<LogSample> r = SimulateExcitation(s, d.trajectory, ExcitationLimits{}, 1);
    r.resize(60000);
    const std::uint64_t key = Mix64(77);
    std::uint64_t n = 0;
    for (LogSample& x : r) {
      for (int i = 0; i < 5; ++i) x.q[i] += 1e-3 * CounterNormal(key, n++);
      for (int i = 0; i < 4; ++i) x.v[i] += 1e-2 * CounterNormal(key, n++);
      for (int i = 0; i < 4; ++i) x.tau[i] += 2e-2 * CounterNormal(key, n++);
    }
    return r;
  }();
  return rows;
}

const std::string& Text() {
  static const std::string text = FormatIdentificationLog(Rows(), true);
  return text;
}

const IdentificationLog& Log() {
  static const IdentificationLog log = ParseIdentificationLog(Text(), "bench", LogReadOptions{});
  return log;
}

void Run(benchmark::State& state, IdentificationOptions options, const IdentificationLog& log) {
  options.threads = 2;
  std::size_t equations = 0;
  for (auto _ : state) {
    const IdentificationResult r = Identify(log, IdentifiedParameters<double>{}, options);
    equations = r.num_equations;
    benchmark::DoNotOptimize(r.estimate.model.m2);
  }
  state.counters["samples"] = static_cast<double>(log.size());
  state.counters["equations"] = static_cast<double>(equations);
}

void BM_IdentificationEquationError60s(benchmark::State& state) {
  Run(state, IdentificationOptions{}, Log());
}
BENCHMARK(BM_IdentificationEquationError60s)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_IdentificationEquationError60sEverySample(benchmark::State& state) {
  IdentificationOptions o;
  o.differentiator.stride = 1;
  Run(state, o, Log());
}
BENCHMARK(BM_IdentificationEquationError60sEverySample)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_IdentificationEquationError60sHuber(benchmark::State& state) {
  IdentificationOptions o;
  o.loss = ParseLossSpec("huber:1.5");
  Run(state, o, Log());
}
BENCHMARK(BM_IdentificationEquationError60sHuber)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_IdentificationEquationError60sWithGeometry(benchmark::State& state) {
  IdentificationOptions o;
  o.parameters = ParseIdentificationParameterList("default,geometry");
  Run(state, o, Log());
}
BENCHMARK(BM_IdentificationEquationError60sWithGeometry)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_IdentificationParseCsv60s(benchmark::State& state) {
  for (auto _ : state) {
    const IdentificationLog log = ParseIdentificationLog(Text(), "bench", LogReadOptions{});
    benchmark::DoNotOptimize(log.samples.data());
  }
  state.counters["MB"] = static_cast<double>(Text().size()) / 1e6;
}
BENCHMARK(BM_IdentificationParseCsv60s)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_IdentificationOutputError10s(benchmark::State& state) {
  static const IdentificationLog log = [] {
    std::vector<LogSample> rows(Rows().begin(), Rows().begin() + 10000);
    return ParseIdentificationLog(FormatIdentificationLog(rows, true), "bench", LogReadOptions{});
  }();
  IdentificationOptions o;
  o.method = IdentificationMethod::kOutputError;
  Run(state, o, log);
}
BENCHMARK(BM_IdentificationOutputError10s)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);

}  // namespace
}  // namespace adrc
