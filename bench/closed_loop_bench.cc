// Speed of the closed loop on one thread (issue 2, section 7): the whole 60 s paper scenario
// (60,000 control steps at 1 kHz, RK4 plant at 1 ms) per controller, and the hot pieces of a
// step in isolation.
//
//   BM_ClosedLoop/<controller>   one RunClosedLoop of scenarios/paper.json per iteration;
//                                "Time" is the wall time of one run, items_per_second the
//                                control steps per second. Target: >= 1e6 steps/s for
//                                fuzzy-adrc (the 60 s run in < 60 ms).
//   BM_ClosedLoopHardware/<controller>   the same with every option of the plant's hardware on
//                                (torque and rate limits, lag and computation delay of the
//                                drives; pose noise and bias, encoders with the rates from
//                                their counts, one period of latency; FullHardware(),
//                                full_hardware.h): its cost per step is the difference to
//                                BM_ClosedLoop. Target: >= 1e6 steps/s for fuzzy-adrc.
//   BM_ClosedLoopHardwareAllNoisy/fuzzy_adrc   and Gaussian noise on all 9 measured components.
//   BM_PlantDerivative, BM_Rk4Step, BM_FeedbackLinearizationPrepare,
//   BM_SmallestSingularValue, BM_ControllerCompute/<controller>
//                                one call per iteration.
//   BM_AdrcLawLanes/K:<K>/isa:<isa>   the fuzzy-adrc law of K runs at once (StepAdrcLawLanes,
//                                lane l at the recorded step n + 128 l, points prepared
//                                beforehand); K = 1 is FuzzyAdrcController::ComputeAt.
//                                items_per_second = law steps per second (lanes × calls).
//   BM_Rk4StepLanes/K:<K>/isa:<isa>, BM_PrepareLinearizationLanes/K:<K>/isa:<isa>
//                                the plant's RK4 step and the controllers' nominal point of K
//                                runs at once (Rk4StepLanes, PrepareLinearizationLanes; lane l
//                                at the recorded step n + 128 l); items_per_second = lane
//                                steps per second. K = 1 is BM_Rk4Step,
//                                BM_FeedbackLinearizationPrepare.
//
// The micro-benchmarks cycle through states recorded from a real closed-loop run of the paper
// scenario (kSamples consecutive control steps from t = 20 s, and, for the *AtSingularity
// variants, centred on t = 5π s where the trajectory passes θ2 = 90°, so that about half of
// the steps take the damped-least-squares branch), so that every iteration sees a different,
// realistic input and nothing can be hoisted out of the loop. The closed-loop benchmark uses a new
// seed on every iteration.
//
// Run: ./build/adrc_bench --benchmark_filter='ClosedLoop|Compute' --benchmark_min_time=1

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <numbers>
#include <string>
#include <type_traits>
#include <vector>

#include "bench/full_hardware.h"
#include "src/control/adrc_law_lanes.h"
#include "src/control/controller.h"
#include "src/control/feedback_linearization.h"
#include "src/control/linearization_lanes.h"
#include "src/control/prepared_point_law.h"
#include "src/io/inputs/scenario_json.h"
#include "src/sim/closed_loop_simulator.h"
#include "src/sim/controller_for_plant.h"
#include "src/sim/plant_lanes.h"

namespace adrc {
namespace {

constexpr std::size_t kSamples = 1024;  // power of two: cheap wrap-around

const Scenario& PaperScenarioFromFile() {
  static const Scenario scenario =
      LoadScenarioFile(std::string(ADRC_SOURCE_DIR) + "/scenarios/paper.json");
  return scenario;
}

// One recorded control step: what the controller saw and what the plant got.
struct Sample {
  ControllerInput input;
  PlantState state;
  Eigen::Vector4d torque;
  Eigen::Vector2d force;
};

// Keeps kSamples consecutive rows starting at t0.
class WindowRecorder final : public TraceSink {
 public:
  explicit WindowRecorder(double t0) : t0_(t0) { samples_.reserve(kSamples); }
  void Append(const TraceRow& row) override {
    if (row.time + 1e-9 < t0_ || samples_.size() == kSamples) return;
    Sample s;
    s.input.time = row.time;
    s.input.q = row.state.q;
    s.input.v = row.state.v;
    s.input.reference = row.reference;
    s.state = row.state;
    s.torque = row.control.torque;
    s.force = row.disturbance;
    samples_.push_back(s);
  }
  std::vector<Sample>& samples() { return samples_; }

 private:
  double t0_;
  std::vector<Sample> samples_;
};

std::vector<Sample> RecordWindow(double t0) {
  const Scenario& s = PaperScenarioFromFile();
  auto controller = MakeController(s.controller, s.nominal);
  WindowRecorder recorder(t0);
  RunClosedLoop(s, *controller, s.seed, &recorder);
  return std::move(recorder.samples());
}

// t = 20 s: regular configuration (θ2 well below 90°).
const std::vector<Sample>& RegularSamples() {
  static const std::vector<Sample> samples = RecordWindow(20.0);
  return samples;
}

// Centred on t = 5π s, where the paper's trajectory has zero reach (θ2 = 90°, det J = 0).
const std::vector<Sample>& SingularSamples() {
  static const std::vector<Sample> samples =
      RecordWindow(5.0 * std::numbers::pi - 0.5e-3 * static_cast<double>(kSamples));
  return samples;
}

bool CheckSamples(benchmark::State& state, const std::vector<Sample>& samples) {
  if (samples.size() == kSamples) return true;
  state.SkipWithError("could not record the input states from scenarios/paper.json");
  return false;
}

// ---- the whole closed loop ----

// The same with Gaussian noise on every measured component as well (9 draws per sample).
PlantHardware FullHardwareAllNoisy() {
  PlantHardware h = FullHardware();
  h.sensors.q_noise = {1e-5, 1e-5, 1e-5, 1e-5, 1e-5};
  h.sensors.v_noise = {1e-4, 1e-4, 1e-4, 1e-4};
  return h;
}

void ClosedLoopRuns(benchmark::State& state, ControllerKind kind, const PlantHardware& hardware) {
  Scenario s = PaperScenarioFromFile();
  s.controller.kind = kind;
  s.hardware = hardware;
  auto controller = MakeControllerForPlant(s.controller, s.nominal, s.hardware);
  std::uint64_t seed = s.seed;
  std::int64_t steps = 0;
  for (auto _ : state) {
    RunResult r = RunClosedLoop(s, *controller, seed++);
    if (r.status != RunStatus::kCompleted) {
      state.SkipWithError(
          ("the paper scenario did not complete: " + std::string(RunStatusName(r.status))).c_str());
      break;
    }
    steps += r.steps;
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(steps);
  state.counters["steps_per_run"] =
      static_cast<double>(steps) /
      static_cast<double>(std::max<std::int64_t>(1, state.iterations()));
}
void BM_ClosedLoop(benchmark::State& state, ControllerKind kind) {
  ClosedLoopRuns(state, kind, PlantHardware{});
}
void BM_ClosedLoopHardware(benchmark::State& state, ControllerKind kind) {
  ClosedLoopRuns(state, kind, FullHardware());
}
void BM_ClosedLoopHardwareAllNoisy(benchmark::State& state, ControllerKind kind) {
  ClosedLoopRuns(state, kind, FullHardwareAllNoisy());
}
BENCHMARK_CAPTURE(BM_ClosedLoop, fuzzy_adrc, ControllerKind::kFuzzyAdrc)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosedLoopHardware, fuzzy_adrc, ControllerKind::kFuzzyAdrc)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosedLoopHardware, ladrc, ControllerKind::kLadrc)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosedLoopHardwareAllNoisy, fuzzy_adrc, ControllerKind::kFuzzyAdrc)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosedLoop, adrc, ControllerKind::kAdrc)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosedLoop, ladrc, ControllerKind::kLadrc)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosedLoop, ctc_pd, ControllerKind::kCtcPd)->Unit(benchmark::kMillisecond);

// ---- the plant ----

void BM_PlantDerivative(benchmark::State& state) {
  const std::vector<Sample>& samples = RegularSamples();
  if (!CheckSamples(state, samples)) return;
  const ModelParams& p = PaperScenarioFromFile().plant;
  PlantState dx;
  std::size_t n = 0;
  for (auto _ : state) {
    const Sample& s = samples[n];
    PlantDerivative(p, s.state, s.torque, s.force, &dx);
    benchmark::DoNotOptimize(dx);
    benchmark::ClobberMemory();
    n = (n + 1) & (kSamples - 1);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PlantDerivative);

void BM_Rk4Step(benchmark::State& state) {
  const std::vector<Sample>& samples = RegularSamples();
  if (!CheckSamples(state, samples)) return;
  const Scenario& scenario = PaperScenarioFromFile();
  const double h = scenario.simulation.plant_step;
  std::size_t n = 0;
  for (auto _ : state) {
    const Sample& s = samples[n];
    PlantState x = s.state;
    Rk4Step(scenario.plant, h, s.torque, s.force, &x);
    benchmark::DoNotOptimize(x);
    benchmark::ClobberMemory();
    n = (n + 1) & (kSamples - 1);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Rk4Step);

// ---- the controller's pieces ----

void RunPrepare(benchmark::State& state, const std::vector<Sample>& samples) {
  if (!CheckSamples(state, samples)) return;
  const Scenario& scenario = PaperScenarioFromFile();
  const FeedbackLinearization lin(scenario.nominal, scenario.controller.linearization);
  LinearizationPoint point;
  std::size_t n = 0;
  for (auto _ : state) {
    const Sample& s = samples[n];
    lin.Prepare(s.input.q, s.input.v, &point);
    benchmark::DoNotOptimize(point);
    benchmark::ClobberMemory();
    n = (n + 1) & (kSamples - 1);
  }
  state.SetItemsProcessed(state.iterations());
}
void BM_FeedbackLinearizationPrepare(benchmark::State& state) {
  RunPrepare(state, RegularSamples());
}
BENCHMARK(BM_FeedbackLinearizationPrepare);
void BM_FeedbackLinearizationPrepareAtSingularity(benchmark::State& state) {
  RunPrepare(state, SingularSamples());
}
BENCHMARK(BM_FeedbackLinearizationPrepareAtSingularity);

std::vector<Eigen::Matrix4d> Jacobians(const std::vector<Sample>& samples) {
  const Scenario& scenario = PaperScenarioFromFile();
  const FeedbackLinearization lin(scenario.nominal, scenario.controller.linearization);
  std::vector<Eigen::Matrix4d> out;
  out.reserve(samples.size());
  LinearizationPoint point;
  for (const Sample& s : samples) {
    lin.Prepare(s.input.q, s.input.v, &point);
    out.push_back(point.jacobian);
  }
  return out;
}

void RunSmallestSingularValue(benchmark::State& state, const std::vector<Sample>& samples) {
  if (!CheckSamples(state, samples)) return;
  const std::vector<Eigen::Matrix4d> jacobians = Jacobians(samples);
  std::size_t n = 0;
  double sum = 0.0;
  for (auto _ : state) {
    const double sigma = SmallestSingularValue(jacobians[n]);
    benchmark::DoNotOptimize(sigma);
    sum += sigma;
    n = (n + 1) & (kSamples - 1);
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations());
}
void BM_SmallestSingularValue(benchmark::State& state) {
  RunSmallestSingularValue(state, RegularSamples());
}
BENCHMARK(BM_SmallestSingularValue);
void BM_SmallestSingularValueAtSingularity(benchmark::State& state) {
  RunSmallestSingularValue(state, SingularSamples());
}
BENCHMARK(BM_SmallestSingularValueAtSingularity);

// One Compute() per iteration along the recorded window (consecutive control steps, so the
// observers see the inputs they would see in the loop; the window wraps every kSamples calls);
// with `points` (prepared for every sample), ComputeAt at them instead.
void RunCompute(benchmark::State& state, ControllerKind kind, const std::vector<Sample>& samples,
                const std::vector<LinearizationPoint>* points = nullptr) {
  if (!CheckSamples(state, samples)) return;
  Scenario scenario = PaperScenarioFromFile();
  scenario.controller.kind = kind;
  auto controller = MakeController(scenario.controller, scenario.nominal);
  controller->Reset(samples.front().input);
  PreparedPointLaw* prepared = AsPreparedPointLaw(*controller);
  ControllerOutput out;
  std::size_t n = 0;
  for (auto _ : state) {
    if (points != nullptr) {
      prepared->ComputeAt(samples[n].input, (*points)[n], &out);
    } else {
      controller->Compute(samples[n].input, &out);
    }
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
    n = (n + 1) & (kSamples - 1);
  }
  state.SetItemsProcessed(state.iterations());
}
void BM_ControllerCompute(benchmark::State& state, ControllerKind kind) {
  RunCompute(state, kind, RegularSamples());
}
BENCHMARK_CAPTURE(BM_ControllerCompute, fuzzy_adrc, ControllerKind::kFuzzyAdrc);
BENCHMARK_CAPTURE(BM_ControllerCompute, adrc, ControllerKind::kAdrc);
BENCHMARK_CAPTURE(BM_ControllerCompute, ladrc, ControllerKind::kLadrc);
BENCHMARK_CAPTURE(BM_ControllerCompute, ctc_pd, ControllerKind::kCtcPd);
void BM_ControllerComputeAtSingularity(benchmark::State& state, ControllerKind kind) {
  RunCompute(state, kind, SingularSamples());
}
BENCHMARK_CAPTURE(BM_ControllerComputeAtSingularity, fuzzy_adrc, ControllerKind::kFuzzyAdrc);

// The nominal point of every recorded step, and the controller's law (the paper scenario's
// fuzzy-adrc gains).
std::vector<LinearizationPoint> RecordedPoints(const Scenario& s) {
  const FeedbackLinearization linearization(s.nominal, s.controller.linearization);
  std::vector<LinearizationPoint> points(kSamples);
  for (std::size_t n = 0; n < kSamples; ++n) {
    linearization.Prepare(RegularSamples()[n].input.q, RegularSamples()[n].input.v, &points[n]);
  }
  return points;
}

// Lane l of step n: the recorded sample n + 128 l.
std::size_t LaneSampleIndex(std::size_t n, int l) {
  return (n + 128 * static_cast<std::size_t>(l)) & (kSamples - 1);
}

// kSamples steps of K lanes, lane l of step n filled by fill(LaneSampleIndex(n, l), l, &step).
template <int K, typename Step, typename Fill>
std::vector<Step> LaneSteps(Fill fill) {
  std::vector<Step> steps(kSamples);
  for (std::size_t n = 0; n < kSamples; ++n) {
    for (int l = 0; l < K; ++l) fill(LaneSampleIndex(n, l), l, &steps[n]);
  }
  return steps;
}

// kernel(steps[n]) for n cycling through the steps; items_per_second = lane steps per second.
template <int K, typename Step, typename Kernel>
void CycleLaneKernel(benchmark::State& state, const std::vector<Step>& steps, Kernel kernel) {
  std::size_t n = 0;
  for (auto _ : state) {
    kernel(steps[n]);
    benchmark::ClobberMemory();
    n = (n + 1) & (kSamples - 1);
  }
  state.SetItemsProcessed(state.iterations() * K);
}

template <int K>
struct LawStepLanes {
  LinearizationPointOf<Lanes<K>> point;
  Vec4<Lanes<K>> position, velocity, acceleration;
};

template <int K>
void RunAdrcLawLanes(benchmark::State& state, InstructionSet isa) {
  const std::vector<Sample>& samples = RegularSamples();
  if (!CheckSamples(state, samples)) return;
  const Scenario& s = PaperScenarioFromFile();
  const std::vector<LinearizationPoint> points = RecordedPoints(s);
  const AdrcLaw law = MakeAdrcLaw(s.controller, true);
  AdrcLawOf<Lanes<K>> lanes;
  for (int l = 0; l < K; ++l) SetAdrcLawLane<K>(law, l, &lanes);
  const auto fill = [&](std::size_t m, int l, LawStepLanes<K>* st) {
    const LinearizationPoint& p = points[m];
    const TaskSample& r = samples[m].input.reference;
    for (int i = 0; i < 4; ++i) {
      st->point.task_position[i].Set(l, p.task_position[i]);
      st->point.task_velocity[i].Set(l, p.task_velocity[i]);
      st->point.jacobian_rate_times_v[i].Set(l, p.jacobian_rate_times_v[i]);
      st->point.dynamics.bias[i].Set(l, p.dynamics.bias[i]);
      for (int j = 0; j < 4; ++j) {
        st->point.jacobian(i, j).Set(l, p.jacobian(i, j));
        st->point.dynamics.mass(i, j).Set(l, p.dynamics.mass(i, j));
      }
      st->position[i].Set(l, r.position[i]);
      st->velocity[i].Set(l, r.velocity[i]);
      st->acceleration[i].Set(l, r.acceleration[i]);
    }
    st->point.sigma_min.Set(l, p.sigma_min);
  };
  const std::vector<LawStepLanes<K>> steps = LaneSteps<K, LawStepLanes<K>>(fill);
  AdrcLawStateOf<Lanes<K>> law_state;
  for (int l = 0; l < K; ++l) ResetAdrcLawLane(steps[0].point, l, &law_state);
  AdrcLawOutputOf<Lanes<K>> out;
  Mask<K> all;
  for (int l = 0; l < K; ++l) all.Set(l, true);
  CycleLaneKernel<K>(state, steps, [&](const LawStepLanes<K>& st) {
    StepAdrcLawLanes<K>(isa, lanes, st.point, st.position, st.velocity, st.acceleration, all,
                        &law_state, &out);
    benchmark::DoNotOptimize(out);
  });
}

template <int K>
struct PlantStepLanes {
  PlantStateOf<Lanes<K>> x;
  Vec4<Lanes<K>> torque;
  Vec2<Lanes<K>> force;
};

template <int K>
void RunRk4StepLanes(benchmark::State& state, InstructionSet isa) {
  const std::vector<Sample>& samples = RegularSamples();
  if (!CheckSamples(state, samples)) return;
  const Scenario& s = PaperScenarioFromFile();
  PlantLaneParameters<K> p;
  for (int l = 0; l < K; ++l) p.SetLane(s.plant, l);
  const auto fill = [&](std::size_t m, int l, PlantStepLanes<K>* step) {
    const Sample& sample = samples[m];
    for (int i = 0; i < 5; ++i) step->x.q[i].Set(l, sample.state.q[i]);
    for (int i = 0; i < 4; ++i) {
      step->x.v[i].Set(l, sample.state.v[i]);
      step->torque[i].Set(l, sample.torque[i]);
    }
    for (int i = 0; i < 2; ++i) step->force[i].Set(l, sample.force[i]);
  };
  const std::vector<PlantStepLanes<K>> steps = LaneSteps<K, PlantStepLanes<K>>(fill);
  CycleLaneKernel<K>(state, steps, [&](const PlantStepLanes<K>& step) {
    PlantStateOf<Lanes<K>> x = step.x;
    Rk4StepLanes<K>(isa, p, s.simulation.plant_step, step.torque, step.force, &x);
    benchmark::DoNotOptimize(x);
  });
}

template <int K>
struct MeasuredStateLanes {
  Vec5<Lanes<K>> q;
  Vec4<Lanes<K>> v;
};

template <int K>
void RunPrepareLinearizationLanes(benchmark::State& state, InstructionSet isa) {
  const std::vector<Sample>& samples = RegularSamples();
  if (!CheckSamples(state, samples)) return;
  NominalLaneParameters<K> p;
  for (int l = 0; l < K; ++l) p.SetLane(PaperScenarioFromFile().nominal, l);
  const auto fill = [&](std::size_t m, int l, MeasuredStateLanes<K>* step) {
    for (int i = 0; i < 5; ++i) step->q[i].Set(l, samples[m].input.q[i]);
    for (int i = 0; i < 4; ++i) step->v[i].Set(l, samples[m].input.v[i]);
  };
  const std::vector<MeasuredStateLanes<K>> steps = LaneSteps<K, MeasuredStateLanes<K>>(fill);
  LinearizationPointOf<Lanes<K>> points;
  CycleLaneKernel<K>(state, steps, [&](const MeasuredStateLanes<K>& step) {
    PrepareLinearizationLanes<K>(isa, p, step.q, step.v, &points);
    benchmark::DoNotOptimize(points);
  });
}

// run(lanes, isa) with lanes = std::integral_constant<int, K> for the benchmark's K = 2, 4 or 8
// on its instruction set (skipped where the CPU lacks it).
template <typename Run>
void LaneKernelBenchmark(benchmark::State& state, Run run) {
  const int k = static_cast<int>(state.range(0));
  const auto isa = static_cast<InstructionSet>(state.range(1));
  if (!Supports(isa)) {
    state.SkipWithError("this CPU lacks the instruction set");
    return;
  }
  if (k == 2) return run(std::integral_constant<int, 2>{}, isa);
  if (k == 4) return run(std::integral_constant<int, 4>{}, isa);
  run(std::integral_constant<int, 8>{}, isa);
}

void BM_AdrcLawLanes(benchmark::State& state) {
  if (state.range(0) != 1) {
    return LaneKernelBenchmark(state, [&](auto lanes, InstructionSet isa) {
      RunAdrcLawLanes<decltype(lanes)::value>(state, isa);
    });
  }
  if (!CheckSamples(state, RegularSamples())) return;
  const std::vector<LinearizationPoint> points = RecordedPoints(PaperScenarioFromFile());
  RunCompute(state, ControllerKind::kFuzzyAdrc, RegularSamples(), &points);
}
BENCHMARK(BM_AdrcLawLanes)
    ->ArgNames({"K", "isa"})
    ->Args({1, 0})
    ->ArgsProduct({{2, 4, 8}, {0, 1, 2}});

void BM_Rk4StepLanes(benchmark::State& state) {
  LaneKernelBenchmark(state, [&](auto lanes, InstructionSet isa) {
    RunRk4StepLanes<decltype(lanes)::value>(state, isa);
  });
}
void BM_PrepareLinearizationLanes(benchmark::State& state) {
  LaneKernelBenchmark(state, [&](auto lanes, InstructionSet isa) {
    RunPrepareLinearizationLanes<decltype(lanes)::value>(state, isa);
  });
}
BENCHMARK(BM_Rk4StepLanes)->ArgNames({"K", "isa"})->ArgsProduct({{2, 4, 8}, {0, 1, 2}});
BENCHMARK(BM_PrepareLinearizationLanes)
    ->ArgNames({"K", "isa"})
    ->ArgsProduct({{2, 4, 8}, {0, 1, 2}});

}  // namespace
}  // namespace adrc
