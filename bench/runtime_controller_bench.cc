// The deployment controller (runtime/, adrc_runtime::Controller): time of one Step() and code
// size of the real-time part.
//
//   BM_RuntimeStep/<law>            one Controller::Step() (nominal model, σ_min, observers,
//                                   fuzzy scheduler, fal, feedback linearization), cycling
//                                   through kSamples consecutive measured states and references
//                                   recorded from a closed-loop run of scenarios/paper-ahead.json
//                                   (t = 20 s on), so every call sees a different, realistic
//                                   input; target for fuzzy-adrc: < 1 µs on one core.
//   BM_RuntimeStepAtSingularity     the same for fuzzy-adrc on scenarios/paper.json around
//                                   t = 5π s (θ2 passes 90°: the damped-least-squares branch).
//   BM_WorkbenchCompute/<law>       the workbench controller on the same inputs, for comparison.
//   BM_RuntimeStepCodeSize/<flags>  compiles runtime/src/controller_step.cc (the translation unit
//                                   with only Reset/Step and what they call) with $CXX (or c++)
//                                   -std=c++17 and the given optimization flags, and reports the
//                                   `size` of the object file: counters text_bytes, data_bytes,
//                                   bss_bytes. One iteration; its time is the compile time.
//
// Run: ./build/adrc_bench --benchmark_filter='Runtime|Workbench' (one thread; pin with
// `taskset -c 0` for steadier numbers).

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "adrc_runtime/controller.h"
#include "src/control/controller.h"
#include "src/control/runtime_controller_adapter.h"
#include "src/io/inputs/scenario_json.h"
#include "src/sim/closed_loop_simulator.h"

namespace adrc {
namespace {

constexpr std::size_t kSamples = 1024;

struct Sample {
  ControllerInput input;
  adrc_runtime::Measurement measurement;
  adrc_runtime::Reference reference;
};

class Collect final : public TraceSink {
 public:
  Collect(double t0, std::vector<Sample>* out) : t0_(t0), out_(out) {}
  void Append(const TraceRow& row) override {
    if (row.time + 1e-9 < t0_ || out_->size() >= kSamples) return;
    Sample s;
    s.input.time = row.time;
    s.input.q = row.state.q;
    s.input.v = row.state.v;
    s.input.reference = row.reference;
    for (int i = 0; i < 5; ++i) s.measurement.q[static_cast<std::size_t>(i)] = row.state.q[i];
    for (int i = 0; i < 4; ++i) {
      const auto k = static_cast<std::size_t>(i);
      s.measurement.v[k] = row.state.v[i];
      s.reference.position[k] = row.reference.position[i];
      s.reference.velocity[k] = row.reference.velocity[i];
      s.reference.acceleration[k] = row.reference.acceleration[i];
    }
    out_->push_back(s);
  }

 private:
  double t0_;
  std::vector<Sample>* out_;
};

Scenario LoadScenario(const char* file, ControllerKind kind) {
  Scenario s = LoadScenarioFile(std::string(ADRC_SOURCE_DIR) + "/" + file);
  s.controller.kind = kind;
  return s;
}

std::vector<Sample> Record(const Scenario& scenario, double t0) {
  Scenario s = scenario;
  s.simulation.duration = t0 + static_cast<double>(kSamples) * s.controller.sample_time + 0.01;
  std::vector<Sample> samples;
  Collect sink(t0, &samples);
  auto controller = MakeController(s.controller, s.nominal);
  RunClosedLoop(s, *controller, 1, &sink);
  return samples;
}

void RunRuntime(benchmark::State& state, const Scenario& s, double t0) {
  const std::vector<Sample> samples = Record(s, t0);
  if (samples.size() != kSamples) {
    state.SkipWithError("could not record the input samples");
    return;
  }
  adrc_runtime::Controller controller;
  if (controller.Configure(ToRuntimeGains(s.controller), ToRuntimeModel(s.nominal)) !=
      adrc_runtime::Status::kOk) {
    state.SkipWithError("Configure failed");
    return;
  }
  controller.Reset(samples[0].measurement);
  adrc_runtime::Output out;
  std::size_t n = 0;
  double sum = 0.0;
  for (auto _ : state) {
    controller.Step(samples[n].measurement, samples[n].reference, &out);
    sum += out.torque[0];
    n = (n + 1) & (kSamples - 1);
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations());
}

void BM_RuntimeStep(benchmark::State& state, ControllerKind kind) {
  RunRuntime(state, LoadScenario("scenarios/paper-ahead.json", kind), 20.0);
}
BENCHMARK_CAPTURE(BM_RuntimeStep, fuzzy_adrc, ControllerKind::kFuzzyAdrc);
BENCHMARK_CAPTURE(BM_RuntimeStep, adrc, ControllerKind::kAdrc);
BENCHMARK_CAPTURE(BM_RuntimeStep, ladrc, ControllerKind::kLadrc);
BENCHMARK_CAPTURE(BM_RuntimeStep, ctc_pd, ControllerKind::kCtcPd);

void BM_RuntimeStepAtSingularity(benchmark::State& state) {
  // 5π s ≈ 15.708 s; the samples span 15.196 … 16.220 s.
  RunRuntime(state, LoadScenario("scenarios/paper.json", ControllerKind::kFuzzyAdrc),
             15.708 - 0.512);
}
BENCHMARK(BM_RuntimeStepAtSingularity);

void BM_WorkbenchCompute(benchmark::State& state, ControllerKind kind) {
  const Scenario s = LoadScenario("scenarios/paper-ahead.json", kind);
  const std::vector<Sample> samples = Record(s, 20.0);
  if (samples.size() != kSamples) {
    state.SkipWithError("could not record the input samples");
    return;
  }
  auto controller = MakeController(s.controller, s.nominal);
  controller->Reset(samples[0].input);
  ControllerOutput out;
  std::size_t n = 0;
  double sum = 0.0;
  for (auto _ : state) {
    controller->Compute(samples[n].input, &out);
    sum += out.torque[0];
    n = (n + 1) & (kSamples - 1);
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_WorkbenchCompute, fuzzy_adrc, ControllerKind::kFuzzyAdrc);
BENCHMARK_CAPTURE(BM_WorkbenchCompute, ctc_pd, ControllerKind::kCtcPd);

// `size` of the step's object file.
void BM_RuntimeStepCodeSize(benchmark::State& state, const char* flags) {
  namespace fs = std::filesystem;
  const char* env = std::getenv("CXX");
  const std::string cxx = (env != nullptr && *env != '\0') ? env : "c++";
  const fs::path dir =
      fs::temp_directory_path() / ("adrc_runtime_size_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path object = dir / "controller_step.o";
  const fs::path report = dir / "size.txt";
  const std::string src = std::string(ADRC_SOURCE_DIR) + "/runtime";
  const std::string compile = cxx + " -std=c++17 " + flags + " -DNDEBUG -fno-exceptions " +
                              "-fno-rtti -ffp-contract=off -I'" + src + "/include' -c '" + src +
                              "/src/controller_step.cc' -o '" + object.string() + "'";
  const std::string measure = "size -A -d '" + object.string() + "' > '" + report.string() + "'";
  for (auto _ : state) {
    if (std::system(compile.c_str()) != 0 || std::system(measure.c_str()) != 0) {
      state.SkipWithError(("failed: " + compile).c_str());
      fs::remove_all(dir);
      return;
    }
  }
  // `size -A`: one line per section, "name size addr"; sum the code, data and bss sections.
  std::ifstream in(report);
  double text = 0, data = 0, bss = 0;
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::string name;
    double bytes = 0;
    if (!(ls >> name >> bytes)) continue;
    if (name.rfind(".text", 0) == 0) text += bytes;
    if (name.rfind(".rodata", 0) == 0 || name.rfind(".data", 0) == 0) data += bytes;
    if (name.rfind(".bss", 0) == 0) bss += bytes;
  }
  state.counters["text_bytes"] = text;
  state.counters["rodata_data_bytes"] = data;
  state.counters["bss_bytes"] = bss;
  fs::remove_all(dir);
}
BENCHMARK_CAPTURE(BM_RuntimeStepCodeSize, O2, "-O2")->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RuntimeStepCodeSize, O3, "-O3")->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RuntimeStepCodeSize, Os, "-Os")->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace adrc
