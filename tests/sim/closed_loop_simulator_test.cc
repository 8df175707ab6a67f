// Closed-loop properties: every controller tracks both shipped scenarios; the integration is
// converged (halving the plant step moves ITAE by < 0.1 %); runs are pure functions of the
// seed; an unstable gain set ends as `diverged`, it does not crash.
#include "src/sim/closed_loop_simulator.h"

#include <gtest/gtest.h>

#include "src/io/inputs/scenario_json.h"
#include "src/io/reports/trace_csv.h"
#include "src/model/mobile_manipulator.h"

namespace adrc {
namespace {

RunResult RunScenario(const Scenario& s, std::uint64_t seed, TraceSink* trace = nullptr) {
  auto c = MakeController(s.controller, s.nominal);
  return RunClosedLoop(s, *c, seed, trace);
}

struct TrackingCase {
  const char* scenario;
  ControllerKind kind;
  double max_error_after_2s;  // [m], asserted bound on every channel after the start transient
  double rms_bound;           // [m], RMS over the run, every channel
};

class ShippedScenarioTracking : public ::testing::TestWithParam<TrackingCase> {};

class MaxErrorAfter final : public TraceSink {
 public:
  explicit MaxErrorAfter(double t0) : t0_(t0) {}
  void Append(const TraceRow& row) override {
    if (row.time >= t0_) max_ = std::max(max_, row.error.cwiseAbs().maxCoeff());
  }
  double max() const { return max_; }

 private:
  double t0_;
  double max_ = 0.0;
};

TEST_P(ShippedScenarioTracking, TracksWithinTheStatedBound) {
  const TrackingCase& tc = GetParam();
  Scenario s = LoadScenarioFile(tc.scenario);
  s.controller.kind = tc.kind;
  MaxErrorAfter after(2.0);
  const RunResult r = RunScenario(s, 1, &after);
  ASSERT_EQ(r.status, RunStatus::kCompleted);
  EXPECT_EQ(r.steps, 60000);
  EXPECT_LT(after.max(), tc.max_error_after_2s);
  for (const ChannelMetrics& c : r.metrics.channel) EXPECT_LT(c.rms, tc.rms_bound);
}

// Bounds: the ADRC family holds the end effector within 1.5 mm after the 2 s start transient
// (the start is at rest while the reference moves at 0.5 m/s); the observer-free ctc-pd, which
// cannot reject the ±5 N force, within 5 mm.
INSTANTIATE_TEST_SUITE_P(
    Controllers, ShippedScenarioTracking,
    ::testing::Values(
        TrackingCase{"scenarios/paper.json", ControllerKind::kFuzzyAdrc, 1.5e-3, 2e-3},
        TrackingCase{"scenarios/paper.json", ControllerKind::kAdrc, 1.5e-3, 2e-3},
        TrackingCase{"scenarios/paper.json", ControllerKind::kLadrc, 1.5e-3, 2e-3},
        TrackingCase{"scenarios/paper.json", ControllerKind::kCtcPd, 5e-3, 3e-3},
        TrackingCase{"scenarios/paper-ahead.json", ControllerKind::kFuzzyAdrc, 1.5e-3, 2e-3},
        TrackingCase{"scenarios/paper-ahead.json", ControllerKind::kAdrc, 1.5e-3, 2e-3},
        TrackingCase{"scenarios/paper-ahead.json", ControllerKind::kLadrc, 1.5e-3, 2e-3},
        TrackingCase{"scenarios/paper-ahead.json", ControllerKind::kCtcPd, 5e-3, 3e-3}),
    [](const ::testing::TestParamInfo<TrackingCase>& info) {
      std::string name = std::string(info.param.scenario).find("ahead") != std::string::npos
                             ? "PaperAhead_"
                             : "Paper_";
      for (char ch : ControllerName(info.param.kind)) name += ch == '-' ? '_' : ch;
      return name;
    });

// Rk4Step shares the parameter products among its four derivatives (ReducedDynamicsConstants);
// the step must be the classical RK4 of PlantDerivative to the bit.
TEST(ClosedLoopSimulator, Rk4StepIsTheClassicalRk4OfPlantDerivativeToTheBit) {
  const ModelParams p = LoadScenarioFile("scenarios/robot.json").plant;
  PlantState x;
  x.q << 0.3, -0.2, 0.7, -1.1, 0.4;
  x.v << 2.0, -1.5, 0.8, -0.6;
  const Eigen::Vector4d torque(3.0, -2.0, 1.5, 4.0);
  const Eigen::Vector2d force(5.0, -3.0);
  const double h = 1e-3;
  PlantState k1, k2, k3, k4, t;
  PlantDerivative(p, x, torque, force, &k1);
  t.q = x.q + 0.5 * h * k1.q;
  t.v = x.v + 0.5 * h * k1.v;
  PlantDerivative(p, t, torque, force, &k2);
  t.q = x.q + 0.5 * h * k2.q;
  t.v = x.v + 0.5 * h * k2.v;
  PlantDerivative(p, t, torque, force, &k3);
  t.q = x.q + h * k3.q;
  t.v = x.v + h * k3.v;
  PlantDerivative(p, t, torque, force, &k4);
  PlantState expected = x;
  expected.q += (h / 6.0) * (k1.q + 2.0 * k2.q + 2.0 * k3.q + k4.q);
  expected.v += (h / 6.0) * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v);
  PlantState stepped = x;
  Rk4Step(p, h, torque, force, &stepped);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(stepped.q[i], expected.q[i]) << "q[" << i << "]";
  for (int i = 0; i < 4; ++i) EXPECT_EQ(stepped.v[i], expected.v[i]) << "v[" << i << "]";
  EXPECT_NE(stepped.v, x.v);  // the step moved the state
}

TEST(ClosedLoopSimulator, PaperTrajectoryMeetsTheSingularityAndPassesThroughIt) {
  const Scenario s = LoadScenarioFile("scenarios/paper.json");
  const RunResult r = RunScenario(s, 1);
  ASSERT_EQ(r.status, RunStatus::kCompleted);
  EXPECT_LT(r.metrics.jacobian_sigma_min, 1e-3);  // θ2 = 90° at t = 0, 5π, 10π, …
  const Scenario ahead = LoadScenarioFile("scenarios/paper-ahead.json");
  EXPECT_GT(RunScenario(ahead, 1).metrics.jacobian_sigma_min, 0.02);  // never near it
}

TEST(ClosedLoopSimulator, HalvingThePlantStepChangesItaeByLessThanAThousandth) {
  for (const char* file : {"scenarios/paper.json", "scenarios/paper-ahead.json"}) {
    Scenario s = LoadScenarioFile(file);
    const RunResult coarse = RunScenario(s, 7);
    s.simulation.plant_step /= 2.0;  // control period stays 1 ms, disturbance hold 10 ms
    const RunResult fine = RunScenario(s, 7);
    for (int i = 0; i < 4; ++i) {
      const double a = coarse.metrics.channel[i].itae, b = fine.metrics.channel[i].itae;
      EXPECT_LT(std::abs(a - b), 1e-3 * b) << file << " channel " << kChannelNames[i];
    }
  }
}

TEST(ClosedLoopSimulator, SameSeedSameResultDifferentSeedDifferentResult) {
  const Scenario s = LoadScenarioFile("scenarios/paper.json");
  const RunResult a = RunScenario(s, 42), b = RunScenario(s, 42), c = RunScenario(s, 43);
  EXPECT_EQ(a.metrics.sum.itae, b.metrics.sum.itae);  // bitwise
  EXPECT_EQ(a.final_state.q, b.final_state.q);
  EXPECT_NE(a.metrics.sum.itae, c.metrics.sum.itae);
}

TEST(ClosedLoopSimulator, UnstableGainsEndAsDivergedWithMetricsSoFar) {
  Scenario s = LoadScenarioFile("scenarios/paper-ahead.json");
  s.simulation.failure = FailureCriteria::Off();  // else it fails first (tracking error)
  s.controller.kind = ControllerKind::kCtcPd;
  for (auto& g : s.controller.ctc_pd) {
    g.kp = 4.0e6;  // ω h ≫ 1: the sampled loop is unstable
    g.kd = 4.0e3;
  }
  const RunResult r = RunScenario(s, 1);
  EXPECT_EQ(r.status, RunStatus::kDiverged);
  EXPECT_LT(r.steps, 60000);
  EXPECT_GT(r.steps, 0);
  EXPECT_TRUE(std::isfinite(r.metrics.sum.itae));
}

TEST(ClosedLoopSimulator, DisturbanceIsPiecewiseConstantAndWithinItsAmplitude) {
  Scenario s = LoadScenarioFile("scenarios/paper-ahead.json");
  s.simulation.duration = 1.0;
  MemoryTrace trace;
  RunScenario(s, 5, &trace);
  ASSERT_EQ(trace.rows.size(), 1000u);
  double max_abs = 0.0;
  for (std::size_t k = 0; k < trace.rows.size(); ++k) {
    max_abs = std::max(max_abs, trace.rows[k].disturbance.cwiseAbs().maxCoeff());
    if (k % 10 != 0) {
      EXPECT_EQ(trace.rows[k].disturbance, trace.rows[k - 1].disturbance);
    }
  }
  EXPECT_LE(max_abs, 5.0);
  EXPECT_GT(max_abs, 4.0);  // 100 uniform draws per axis
}

TEST(ClosedLoopSimulator, StartsAtRestAtTheDesiredInitialPosition) {
  const Scenario s = LoadScenarioFile("scenarios/paper.json");
  const PlantState x0 = ResolveInitialState(s);
  EXPECT_LT((TaskPosition(s.plant, x0.q) - s.trajectory.Evaluate(0.0).position).norm(), 1e-15);
  EXPECT_EQ(x0.v, Eigen::Vector4d::Zero());
  EXPECT_NEAR(x0.q[kTheta2], M_PI / 2, 1e-12);  // the paper starts at the singularity
  const Scenario ahead = LoadScenarioFile("scenarios/paper-ahead.json");
  EXPECT_LT((TaskPosition(ahead.plant, ResolveInitialState(ahead).q) -
             ahead.trajectory.Evaluate(0.0).position)
                .norm(),
            1e-15);
}

// The smooth start (trajectory.smooth_start) starts from the same state (X_d^s(0) = X_d(0), the
// headings along X_d'(0)) and removes the start's torque peak: on the paper's trajectory the
// peak falls from 40.8 N·m (fuzzy-adrc, first 33 ms) to the ≈ 6.9 N·m joint 2 needs to hold
// link 2 against gravity.
TEST(ClosedLoopSimulator, SmoothStartStartsFromTheSameStateWithoutTheTorquePeak) {
  for (const char* file : {"scenarios/paper.json", "scenarios/paper-ahead.json"}) {
    Scenario s = LoadScenarioFile(file);
    s.simulation.duration = 3.0;
    Scenario smooth = s;
    smooth.trajectory.smooth_start = 1.0;
    ASSERT_EQ(ValidateScenario(smooth), "");
    const PlantState a = ResolveInitialState(s), b = ResolveInitialState(smooth);
    EXPECT_EQ(a.q, b.q) << file;
    EXPECT_EQ(a.v, b.v) << file;
    const RunResult sharp = RunScenario(s, 1), soft = RunScenario(smooth, 1);
    ASSERT_EQ(soft.status, RunStatus::kCompleted) << file;
    EXPECT_GT(sharp.metrics.peak_torque, 25.0) << file;
    EXPECT_LT(soft.metrics.peak_torque, 8.0) << file;
  }
}

}  // namespace
}  // namespace adrc
