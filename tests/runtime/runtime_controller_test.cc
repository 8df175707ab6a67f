// The deployment controller (runtime/, adrc_runtime::Controller) against the workbench's
// controllers (src/control/):
//   * replay: a closed loop is run with the workbench controller wrapped in a recorder that
//     logs every input it sees and every output it returns; the runtime controller is then fed
//     the same inputs and must return the same torques (and u, observer states, gains, σ_min,
//     saturation flag): bit for bit on the default build (x86-64 with SSE2 only, where the
//     runtime reproduces Eigen's summation orders), otherwise within 1e-9 of the torque
//     vector's magnitude (with -mavx2 -mfma: 7e-11 observed);
//   * in the loop: RunClosedLoop with RuntimeControllerAdapter gives the same ITAE (and every
//     other metric) as with the workbench controller;
//   * defaults, validation, no allocation in Step(), and the observer stability test.
// Cases cover all four laws, the paper's singular trajectory (the damped-least-squares branch),
// torque limits that saturate, measurement noise and non-default, per-channel gains.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <random>
#include <string>
#include <vector>

#include "adrc_runtime/controller.h"
#include "src/control/controller.h"
#include "src/control/extended_state_observer.h"
#include "src/control/runtime_controller_adapter.h"
#include "src/io/inputs/scenario_json.h"
#include "src/sim/closed_loop_simulator.h"
#include "src/sim/controller_for_plant.h"

// ---- allocation counting (global replacement; counts only while g_count_allocations) ----
namespace {
std::atomic<bool> g_count_allocations{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (g_count_allocations.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
// GCC flags free() in a replaced operator delete once it is inlined next to a new-expression;
// the pairing (malloc in operator new, free in operator delete) is correct.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace adrc {
namespace {

// True when this build is the one the runtime's summation orders were written for: Eigen
// vectorizes doubles with SSE2 (2 lanes) and does not fuse multiply-adds.
#if defined(EIGEN_VECTORIZE_SSE2) && !defined(EIGEN_VECTORIZE_AVX) && \
    !defined(EIGEN_VECTORIZE_FMA) && !defined(__FMA__)
constexpr bool kExpectBitExact = true;
#else
constexpr bool kExpectBitExact = false;
#endif

// Without bit-exactness: the torque within 1e-9 of the torque vector's magnitude max_i |τ_i|
// (a component near zero may differ by more, relative to itself), the internals within 1e-6 of
// their vector's magnitude (a sanity bound: they are not what is deployed).
constexpr double kRelativeTolerance = 1e-9;
constexpr double kInternalsTolerance = 1e-6;

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

double InfNorm(const double* x, int n) {
  double m = 0.0;
  for (int i = 0; i < n; ++i) m = std::max(m, std::abs(x[i]));
  return m;
}

// Compares doubles: counts bit differences and the largest |a − b| / scale (NaN == NaN).
struct Comparator {
  long compared = 0;
  long bit_different = 0;
  double max_relative = 0.0;
  std::string first_difference;

  void operator()(double workbench, double runtime, double scale, const std::string& what) {
    ++compared;
    if (SameBits(workbench, runtime) || (std::isnan(workbench) && std::isnan(runtime))) return;
    ++bit_different;
    const double rel = std::abs(workbench - runtime) / std::max(scale, 1e-300);
    if (!(rel <= max_relative)) max_relative = std::isnan(rel) ? INFINITY : rel;
    if (first_difference.empty()) {
      char buf[160];
      std::snprintf(buf, sizeof buf, " workbench %.17g runtime %.17g", workbench, runtime);
      first_difference = what + buf;
    }
  }
};

// Wraps a workbench controller and logs what it sees and returns.
class RecordingController final : public Controller {
 public:
  explicit RecordingController(std::unique_ptr<Controller> inner) : inner_(std::move(inner)) {}
  ControllerKind kind() const override { return inner_->kind(); }
  void Reset(const ControllerInput& first) override {
    resets.push_back(first);
    inner_->Reset(first);
  }
  void Compute(const ControllerInput& in, ControllerOutput* out) override {
    inner_->Compute(in, out);
    inputs.push_back(in);
    outputs.push_back(*out);
    if (out->saturated) ++saturated_steps;
    if (out->jacobian_sigma_min < dls_threshold) ++dls_steps;
  }
  std::vector<ControllerInput> resets;
  std::vector<ControllerInput> inputs;
  std::vector<ControllerOutput> outputs;
  long saturated_steps = 0;
  long dls_steps = 0;
  double dls_threshold = 0.0;

 private:
  std::unique_ptr<Controller> inner_;
};

adrc_runtime::Measurement Measure(const ControllerInput& in) {
  adrc_runtime::Measurement m;
  for (int i = 0; i < 5; ++i) m.q[static_cast<std::size_t>(i)] = in.q[i];
  for (int i = 0; i < 4; ++i) m.v[static_cast<std::size_t>(i)] = in.v[i];
  return m;
}

adrc_runtime::Reference Ref(const ControllerInput& in) {
  adrc_runtime::Reference r;
  for (int i = 0; i < 4; ++i) {
    const auto k = static_cast<std::size_t>(i);
    r.position[k] = in.reference.position[i];
    r.velocity[k] = in.reference.velocity[i];
    r.acceleration[k] = in.reference.acceleration[i];
  }
  return r;
}

// ---- scenario variants ----

enum class Variant {
  kPaperSingular,
  kAheadSaturatedNoisy,
  kAheadTunedPerChannel,
  kPaperFeedforwardSmoothStart
};

const char* VariantName(Variant v) {
  switch (v) {
    case Variant::kPaperSingular:
      return "PaperSingular";
    case Variant::kAheadSaturatedNoisy:
      return "AheadSaturatedNoisy";
    case Variant::kAheadTunedPerChannel:
      return "AheadTunedPerChannel";
    case Variant::kPaperFeedforwardSmoothStart:
      return "PaperFeedforwardSmoothStart";
  }
  return "?";
}

Scenario MakeScenario(Variant variant, ControllerKind kind, double duration) {
  const bool paper =
      variant == Variant::kPaperSingular || variant == Variant::kPaperFeedforwardSmoothStart;
  Scenario s = LoadScenarioFile(paper ? "scenarios/paper.json" : "scenarios/paper-ahead.json");
  s.controller.kind = kind;
  s.simulation.duration = duration;
  ControllerConfig& c = s.controller;
  if (variant == Variant::kPaperFeedforwardSmoothStart) {
    // Ẍ_d ≠ 0 on every moving channel during the 1 s blend, then on y_a.
    c.feedforward = true;
    s.trajectory.smooth_start = 1.0;
  }
  if (variant == Variant::kAheadSaturatedNoisy) {
    s.hardware.actuators.torque_limit = {6.0, 6.0, 0.6, 4.0};
    s.simulation.failure = FailureCriteria::Off();
    s.hardware.sensors.q_noise = {1e-4, 1e-4, 1e-4, 1e-4, 1e-4};
    s.hardware.sensors.v_noise = {1e-3, 1e-3, 1e-3, 1e-3};
    c = ControllerForPlant(c, s.hardware);  // the controllers here are built from s.controller
  }
  if (variant == Variant::kAheadTunedPerChannel) {
    c.linearization.dls_threshold = 0.02;
    c.linearization.dls_max_damping = 0.015;
    for (std::size_t i = 0; i < 4; ++i) {
      const double f = 1.0 + 0.1 * static_cast<double>(i);
      c.adrc.eso[i].gamma1 *= f;
      c.adrc.eso[i].eta1 *= 1.0 / f;
      c.adrc.feedback[i].b1 *= f;
      c.adrc.feedback[i].theta1 = 0.6 + 0.05 * static_cast<double>(i);
      c.adrc.feedback[i].delta2 *= f;
      c.adrc.fuzzy[i].ke = 700.0 * f;
      c.adrc.fuzzy[i].kb1 = 40.0 * f;
      c.adrc.fuzzy[i].input_shape = 1.7;
      c.adrc.fuzzy[i].output_shape = 0.6;
      c.ladrc[i].omega_o = 150.0 * f;
      c.ladrc[i].b0 = 0.9 + 0.05 * static_cast<double>(i);
      c.ctc_pd[i].kp = 500.0 * f;
    }
    c.adrc.rules.delta_b2[0][0] = -3;
    c.adrc.rules.delta_b1[2][5] = 1;
  }
  EXPECT_EQ(ValidateScenario(s), "");
  EXPECT_EQ(ValidateControllerConfig(s.controller), "");
  return s;
}

struct ReplayCase {
  ControllerKind kind;
  Variant variant;
};

std::string CaseName(const ::testing::TestParamInfo<ReplayCase>& info) {
  std::string name(ControllerName(info.param.kind));
  for (char& ch : name) {
    if (ch == '-') ch = '_';
  }
  return name + "_" + VariantName(info.param.variant);
}

class RuntimeReplayTest : public ::testing::TestWithParam<ReplayCase> {};

TEST_P(RuntimeReplayTest, SameOutputsAsTheWorkbenchOnALoggedTrace) {
  const ReplayCase& tc = GetParam();
  // 16 s covers the paper trajectory's singular instants t = 0 and t = 5π.
  const Scenario s = MakeScenario(tc.variant, tc.kind, 16.0);
  RecordingController recorder(MakeController(s.controller, s.nominal));
  recorder.dls_threshold = s.controller.linearization.dls_threshold;
  const RunResult result = RunClosedLoop(s, recorder, 7);
  ASSERT_EQ(result.status, RunStatus::kCompleted);
  ASSERT_EQ(recorder.resets.size(), 1u);
  ASSERT_EQ(recorder.inputs.size(), 16000u);
  if (tc.variant == Variant::kPaperSingular ||
      tc.variant == Variant::kPaperFeedforwardSmoothStart) {
    EXPECT_GT(recorder.dls_steps, 0) << "the damped-least-squares branch was not exercised";
  }
  if (tc.variant == Variant::kAheadSaturatedNoisy) {
    EXPECT_GT(recorder.saturated_steps, 0) << "the torque limits never acted";
  }

  adrc_runtime::Controller runtime;
  ASSERT_EQ(runtime.Configure(ToRuntimeGains(s.controller), ToRuntimeModel(s.nominal)),
            adrc_runtime::Status::kOk);
  runtime.Reset(Measure(recorder.resets[0]));
  Comparator torque, other;
  adrc_runtime::Output o;
  for (std::size_t n = 0; n < recorder.inputs.size(); ++n) {
    const ControllerInput& in = recorder.inputs[n];
    const ControllerOutput& w = recorder.outputs[n];
    runtime.Step(Measure(in), Ref(in), &o);
    const std::string at = "step " + std::to_string(n);
    const double tau_scale = std::max(InfNorm(w.torque.data(), 4), InfNorm(o.torque.data(), 4));
    const double u_scale = std::max(InfNorm(w.u.data(), 4), InfNorm(o.u.data(), 4));
    const double b1_scale = std::max(InfNorm(w.b1.data(), 4), InfNorm(o.b1.data(), 4));
    const double b2_scale = std::max(InfNorm(w.b2.data(), 4), InfNorm(o.b2.data(), 4));
    for (int i = 0; i < 4; ++i) {
      const auto k = static_cast<std::size_t>(i);
      torque(w.torque[i], o.torque[k], tau_scale, at + " torque[" + std::to_string(i) + "]");
      other(w.u[i], o.u[k], u_scale, at + " u[" + std::to_string(i) + "]");
      other(w.b1[i], o.b1[k], b1_scale, at + " b1");
      other(w.b2[i], o.b2[k], b2_scale, at + " b2");
      if (tc.kind != ControllerKind::kCtcPd) {
        const double z_scale =
            std::max(w.eso_state.row(i).cwiseAbs().maxCoeff(), InfNorm(o.eso[k].data(), 3));
        for (int j = 0; j < 3; ++j) {
          other(w.eso_state(i, j), o.eso[k][static_cast<std::size_t>(j)], z_scale, at + " eso");
        }
      }
    }
    // σ_min is ill-conditioned near the singularity (≈ 1e-17 there): absolute, in m/rad.
    other(w.jacobian_sigma_min, o.sigma_min, 1e3 * kInternalsTolerance, at + " sigma_min");
    ASSERT_EQ(w.saturated, o.saturated) << at;
  }
  EXPECT_EQ(torque.compared, 4 * 16000);
  EXPECT_LE(torque.max_relative, kRelativeTolerance) << torque.first_difference;
  EXPECT_LE(other.max_relative, kInternalsTolerance) << other.first_difference;
  if (kExpectBitExact) {
    EXPECT_EQ(torque.bit_different, 0)
        << "torques not bit-exact; first: " << torque.first_difference;
    EXPECT_EQ(other.bit_different, 0)
        << "internals not bit-exact; first: " << other.first_difference;
  }
  RecordProperty("bit_exact_expected", kExpectBitExact ? "true" : "false");
  RecordProperty("torque_values_compared", std::to_string(torque.compared));
  RecordProperty("torque_values_bit_different", std::to_string(torque.bit_different));
}

INSTANTIATE_TEST_SUITE_P(
    AllLaws, RuntimeReplayTest,
    ::testing::Values(ReplayCase{ControllerKind::kFuzzyAdrc, Variant::kPaperSingular},
                      ReplayCase{ControllerKind::kAdrc, Variant::kPaperSingular},
                      ReplayCase{ControllerKind::kLadrc, Variant::kPaperSingular},
                      ReplayCase{ControllerKind::kCtcPd, Variant::kPaperSingular},
                      ReplayCase{ControllerKind::kFuzzyAdrc, Variant::kAheadSaturatedNoisy},
                      ReplayCase{ControllerKind::kAdrc, Variant::kAheadSaturatedNoisy},
                      ReplayCase{ControllerKind::kLadrc, Variant::kAheadSaturatedNoisy},
                      ReplayCase{ControllerKind::kCtcPd, Variant::kAheadSaturatedNoisy},
                      ReplayCase{ControllerKind::kFuzzyAdrc, Variant::kAheadTunedPerChannel},
                      ReplayCase{ControllerKind::kAdrc, Variant::kAheadTunedPerChannel},
                      ReplayCase{ControllerKind::kLadrc, Variant::kAheadTunedPerChannel},
                      ReplayCase{ControllerKind::kCtcPd, Variant::kAheadTunedPerChannel},
                      ReplayCase{ControllerKind::kFuzzyAdrc, Variant::kPaperFeedforwardSmoothStart},
                      ReplayCase{ControllerKind::kAdrc, Variant::kPaperFeedforwardSmoothStart}),
    CaseName);

// ---- in the loop ----

class RuntimeInTheLoopTest : public ::testing::TestWithParam<ControllerKind> {};

TEST_P(RuntimeInTheLoopTest, SameItaeAsTheWorkbenchOverTheFullPaperRun) {
  const Scenario s = MakeScenario(Variant::kPaperSingular, GetParam(), 60.0);
  auto workbench = MakeController(s.controller, s.nominal);
  RuntimeControllerAdapter runtime(s.controller, s.nominal);
  EXPECT_EQ(runtime.kind(), GetParam());
  const RunResult a = RunClosedLoop(s, *workbench, 1);
  const RunResult b = RunClosedLoop(s, runtime, 1);
  ASSERT_EQ(a.status, RunStatus::kCompleted);
  ASSERT_EQ(b.status, RunStatus::kCompleted);
  ASSERT_EQ(a.steps, b.steps);
  // Bit-exact where expected; otherwise ITAE, effort and peak torque within 1e-9 relative, the
  // final state within 1e-9 of max(|q_j|, 1), σ_min within 1e-12 (it is ≈ 1e-17 at the
  // paper's singular instants).
  auto check = [](double x, double y, double scale, const char* what) {
    if (kExpectBitExact) {
      EXPECT_TRUE(SameBits(x, y)) << what << ": workbench " << x << " runtime " << y;
    }
    EXPECT_LE(std::abs(x - y), kRelativeTolerance * scale) << what;
  };
  for (std::size_t i = 0; i < 4; ++i) {
    check(a.metrics.channel[i].itae, b.metrics.channel[i].itae, a.metrics.channel[i].itae, "ITAE");
    check(a.metrics.channel[i].max_abs, b.metrics.channel[i].max_abs, a.metrics.channel[i].max_abs,
          "max |e|");
  }
  check(a.metrics.sum.itae, b.metrics.sum.itae, a.metrics.sum.itae, "ITAE sum");
  check(a.metrics.control_effort, b.metrics.control_effort, a.metrics.control_effort, "effort");
  check(a.metrics.peak_torque, b.metrics.peak_torque, a.metrics.peak_torque, "peak torque");
  check(a.metrics.jacobian_sigma_min, b.metrics.jacobian_sigma_min, 1e-3, "min sigma");
  for (int j = 0; j < 5; ++j) {
    check(a.final_state.q[j], b.final_state.q[j], std::max(std::abs(a.final_state.q[j]), 1.0),
          "final q");
  }
  RecordProperty("itae_sum", std::to_string(b.metrics.sum.itae));
}

INSTANTIATE_TEST_SUITE_P(AllLaws, RuntimeInTheLoopTest,
                         ::testing::Values(ControllerKind::kFuzzyAdrc, ControllerKind::kAdrc,
                                           ControllerKind::kLadrc, ControllerKind::kCtcPd),
                         [](const ::testing::TestParamInfo<ControllerKind>& info) {
                           std::string n(ControllerName(info.param));
                           for (char& ch : n) {
                             if (ch == '-') ch = '_';
                           }
                           return n;
                         });

// ---- defaults, validation, allocation ----

TEST(RuntimeControllerTest, DefaultsAreTheWorkbenchDefaults) {
  const adrc_runtime::Gains r{};
  const adrc_runtime::Gains w = ToRuntimeGains(ControllerConfig{});
  EXPECT_EQ(static_cast<int>(r.kind), static_cast<int>(w.kind));
  EXPECT_EQ(r.sample_time, w.sample_time);
  EXPECT_EQ(r.feedforward, w.feedforward);
  EXPECT_FALSE(r.feedforward);
  ControllerConfig forward;
  forward.feedforward = true;
  EXPECT_TRUE(ToRuntimeGains(forward).feedforward);
  EXPECT_EQ(r.linearization.dls_threshold, w.linearization.dls_threshold);
  EXPECT_EQ(r.linearization.dls_max_damping, w.linearization.dls_max_damping);
  EXPECT_EQ(r.linearization.torque_limit, w.linearization.torque_limit);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(std::memcmp(&r.eso[i], &w.eso[i], sizeof r.eso[i]), 0) << i;
    EXPECT_EQ(std::memcmp(&r.feedback[i], &w.feedback[i], sizeof r.feedback[i]), 0) << i;
    EXPECT_EQ(std::memcmp(&r.fuzzy[i], &w.fuzzy[i], sizeof r.fuzzy[i]), 0) << i;
    EXPECT_EQ(std::memcmp(&r.ladrc[i], &w.ladrc[i], sizeof r.ladrc[i]), 0) << i;
    EXPECT_EQ(std::memcmp(&r.ctc_pd[i], &w.ctc_pd[i], sizeof r.ctc_pd[i]), 0) << i;
  }
  EXPECT_EQ(r.rules_delta_b1, w.rules_delta_b1);
  EXPECT_EQ(r.rules_delta_b2, w.rules_delta_b2);
  const adrc_runtime::ModelParams rm{};
  const adrc_runtime::ModelParams wm = ToRuntimeModel(ModelParams{});
  EXPECT_EQ(std::memcmp(&rm, &wm, sizeof rm), 0);
}

TEST(RuntimeControllerTest, ConfigureRejectsInvalidValuesAndStaysSafe) {
  const adrc_runtime::ModelParams model{};
  struct Bad {
    void (*edit)(adrc_runtime::Gains*, adrc_runtime::ModelParams*);
    adrc_runtime::Status expected;
  };
  const Bad cases[] = {
      {[](adrc_runtime::Gains* g, adrc_runtime::ModelParams*) { g->sample_time = 0.0; },
       adrc_runtime::Status::kBadSampleTime},
      {[](adrc_runtime::Gains* g, adrc_runtime::ModelParams*) {
         g->linearization.torque_limit[2] = -1.0;
       },
       adrc_runtime::Status::kBadLinearization},
      {[](adrc_runtime::Gains* g, adrc_runtime::ModelParams*) { g->eso[1].gamma3 = NAN; },
       adrc_runtime::Status::kBadEso},
      {[](adrc_runtime::Gains* g, adrc_runtime::ModelParams*) {
         g->eso[0].gamma1 = 5000.0;  // ω h far too large: the discrete observer is unstable
       },
       adrc_runtime::Status::kBadEso},
      {[](adrc_runtime::Gains* g, adrc_runtime::ModelParams*) { g->feedback[3].theta1 = 1.0; },
       adrc_runtime::Status::kBadFeedback},
      {[](adrc_runtime::Gains* g, adrc_runtime::ModelParams*) { g->fuzzy[2].ke = 0.0; },
       adrc_runtime::Status::kBadFuzzy},
      {[](adrc_runtime::Gains* g, adrc_runtime::ModelParams*) { g->rules_delta_b2[1][1] = 4; },
       adrc_runtime::Status::kBadRules},
      {[](adrc_runtime::Gains* g, adrc_runtime::ModelParams*) { g->ladrc[0].b0 = -1.0; },
       adrc_runtime::Status::kBadLadrc},
      {[](adrc_runtime::Gains* g, adrc_runtime::ModelParams*) { g->ctc_pd[0].kd = INFINITY; },
       adrc_runtime::Status::kBadCtcPd},
      {[](adrc_runtime::Gains*, adrc_runtime::ModelParams* m) { m->l2 = 0.0; },
       adrc_runtime::Status::kBadModel},
      {[](adrc_runtime::Gains* g, adrc_runtime::ModelParams*) {
         g->kind = static_cast<adrc_runtime::ControllerKind>(7);
       },
       adrc_runtime::Status::kBadKind},
  };
  for (const Bad& bad : cases) {
    adrc_runtime::Gains g{};
    adrc_runtime::ModelParams m = model;
    bad.edit(&g, &m);
    adrc_runtime::Controller c;
    EXPECT_EQ(c.Configure(g, m), bad.expected) << adrc_runtime::StatusMessage(bad.expected);
    EXPECT_EQ(c.status(), bad.expected);
    EXPECT_STRNE(adrc_runtime::StatusMessage(bad.expected), "unknown status");
    adrc_runtime::Measurement meas;
    meas.q = {0.1, 0.2, 0.3, 0.4, 0.5};
    const std::array<double, 4> tau = c.Step(meas, adrc_runtime::Reference{});
    for (double t : tau) EXPECT_EQ(t, 0.0);
  }
  adrc_runtime::Controller c;
  EXPECT_EQ(c.status(), adrc_runtime::Status::kNotConfigured);
  EXPECT_EQ(c.Configure(adrc_runtime::Gains{}, model), adrc_runtime::Status::kOk);
}

TEST(RuntimeControllerTest, ObserverStabilityTestAgreesWithTheWorkbench) {
  // Random paper-ESO gains around the stability boundary: the runtime's Jury test and the
  // workbench's eigenvalue-based spectral radius must agree (away from ρ ≈ 1 within 1e-9).
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> log_scale(-1.0, 1.3);
  int agreed = 0, unstable = 0;
  for (int n = 0; n < 3000; ++n) {
    ControllerConfig c;
    EsoGains& e = c.adrc.eso[0];
    e.gamma1 *= std::pow(10.0, log_scale(rng));
    e.gamma2 *= std::pow(10.0, log_scale(rng));
    e.gamma3 *= std::pow(10.0, log_scale(rng));
    e.eta1 *= std::pow(10.0, log_scale(rng));
    e.eta2 *= std::pow(10.0, log_scale(rng));
    const ExtendedStateObserver eso(
        ExtendedStateObserver::PaperGain(e.gamma1, e.gamma2, e.gamma3, e.eta1, e.eta2, 1e-3), 1.0,
        1e-3);
    const double rho = eso.ErrorSpectralRadius();
    if (std::abs(rho - 1.0) < 1e-9) continue;
    adrc_runtime::Controller r;
    const bool runtime_ok =
        r.Configure(ToRuntimeGains(c), adrc_runtime::ModelParams{}) == adrc_runtime::Status::kOk;
    EXPECT_EQ(runtime_ok, rho < 1.0) << "rho = " << rho << " gamma1 = " << e.gamma1;
    agreed += runtime_ok == (rho < 1.0) ? 1 : 0;
    unstable += rho < 1.0 ? 0 : 1;
  }
  EXPECT_GT(unstable, 100);
  EXPECT_GT(agreed, 2900);
}

TEST(RuntimeControllerTest, StepDoesNotAllocate) {
  for (ControllerKind kind : {ControllerKind::kFuzzyAdrc, ControllerKind::kAdrc,
                              ControllerKind::kLadrc, ControllerKind::kCtcPd}) {
    ControllerConfig config;
    config.kind = kind;
    adrc_runtime::Controller c;
    ASSERT_EQ(c.Configure(ToRuntimeGains(config), adrc_runtime::ModelParams{}),
              adrc_runtime::Status::kOk);
    adrc_runtime::Measurement m;
    m.q = {0.0, 0.0, 0.0, 0.3, 0.7};
    adrc_runtime::Reference ref;
    ref.position = {0.3, 0.05, 0.01, 0.0};
    adrc_runtime::Output out;
    g_allocations = 0;
    g_count_allocations = true;
    c.Reset(m);
    for (int n = 0; n < 1000; ++n) {
      m.q[3] += 1e-4;
      c.Step(m, ref, &out);
    }
    g_count_allocations = false;
    EXPECT_EQ(g_allocations.load(), 0) << ControllerName(kind);
    for (double t : out.torque) EXPECT_TRUE(std::isfinite(t));
  }
  // The counter works: a vector allocates.
  g_allocations = 0;
  g_count_allocations = true;
  std::vector<double>* v = new std::vector<double>(3);
  g_count_allocations = false;
  delete v;
  EXPECT_GE(g_allocations.load(), 2);
}

TEST(RuntimeControllerTest, StepIsNoexcept) {
  adrc_runtime::Controller c;
  adrc_runtime::Output out;
  static_assert(noexcept(c.Step(adrc_runtime::Measurement{}, adrc_runtime::Reference{}, &out)));
  static_assert(noexcept(c.Reset(adrc_runtime::Measurement{})));
  static_assert(noexcept(c.Configure(adrc_runtime::Gains{}, adrc_runtime::ModelParams{})));
}

}  // namespace
}  // namespace adrc
