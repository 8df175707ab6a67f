// The Ẍ_d feed-forward (ControllerConfig::feedforward, docs/controllers.md) in closed loop: on a
// circle the reference has a steady centripetal acceleration V²/R, which eq. (12) without
// feed-forward answers with a steady offset of about V²/(R ω_c²) = 50 µm per platform channel.
// With the feed-forward, fuzzy-adrc and adrc lose at least 99 % of that offset over the steady
// window t ∈ [20, 40] s (measured: 50.06 µm → 3.1 nm on x_c, y_c, both laws); ladrc and ctc-pd,
// which always feed forward, do not change at all. The deployment controller in the loop gives
// the workbench's figures.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "src/control/controller.h"
#include "src/control/runtime_controller_adapter.h"
#include "src/sim/closed_loop_simulator.h"
#include "src/sim/scenario.h"

namespace adrc {
namespace {

constexpr double kRadius = 2.0;     // [m] platform circle
constexpr double kSpeed = 0.25;     // [m/s] platform speed
constexpr double kArmRadius = 2.2;  // [m] end-effector circle: 0.2 m outside the platform's

// The paper robot without disturbance; C on a circle of radius 2 m at 0.25 m/s, starting at the
// origin heading +x and turning left; the end effector on the concentric circle of radius
// 2.2 m (a constant 0.2 m reach to the right of the platform, θ2 = acos(0.2/0.35) ≈ 55°).
Scenario CircleScenario(ControllerKind kind, bool feedforward) {
  Scenario s = PaperScenario();
  const double w = kSpeed / kRadius;  // [rad/s]
  const double phase = -std::numbers::pi / 2;
  TaskTrajectory& t = s.trajectory;
  t.kind = TaskTrajectory::Kind::kLinearPlusSine;
  // x = A sin(ω t), y = R − A cos(ω t) = R + A sin(ω t − π/2)
  t.sine[0] = {0.0, 0.0, kArmRadius, w, 0.0};
  t.sine[1] = {kRadius, 0.0, kArmRadius, w, phase};
  t.sine[2] = {0.0, 0.0, kRadius, w, 0.0};
  t.sine[3] = {kRadius, 0.0, kRadius, w, phase};
  s.disturbance.enabled = false;
  s.simulation.duration = 40.0;
  s.controller.kind = kind;
  s.controller.feedforward = feedforward;
  EXPECT_EQ(ValidateScenario(s), "");
  return s;
}

// max |e_i| over t ≥ t0, per channel.
class SteadyMaxError final : public TraceSink {
 public:
  explicit SteadyMaxError(double t0) : t0_(t0) {}
  void Append(const TraceRow& row) override {
    if (row.time >= t0_) max_ = max_.cwiseMax(row.error.cwiseAbs());
  }
  const Eigen::Vector4d& max() const { return max_; }

 private:
  double t0_;
  Eigen::Vector4d max_ = Eigen::Vector4d::Zero();
};

// The workbench controller, or (`runtime`) the deployment controller in the loop.
Eigen::Vector4d SteadyError(ControllerKind kind, bool feedforward, bool runtime = false) {
  const Scenario s = CircleScenario(kind, feedforward);
  std::unique_ptr<Controller> controller =
      runtime ? std::make_unique<RuntimeControllerAdapter>(s.controller, s.nominal)
              : MakeController(s.controller, s.nominal);
  SteadyMaxError sink(20.0);
  const RunResult r = RunClosedLoop(s, *controller, 1, &sink);
  EXPECT_EQ(r.status, RunStatus::kCompleted);
  return sink.max();
}

class FeedforwardOnTheCircle : public ::testing::TestWithParam<ControllerKind> {};

TEST_P(FeedforwardOnTheCircle, RemovesAtLeastNinetyNinePercentOfTheSteadyOffset) {
  const ControllerKind kind = GetParam();
  const Eigen::Vector4d without = SteadyError(kind, false);
  const Eigen::Vector4d with = SteadyError(kind, true);
  const double expected_offset = kSpeed * kSpeed / kRadius / (25.0 * 25.0);  // V²/(R ω_c²)
  for (int i = 2; i < 4; ++i) {                                              // x_c, y_c
    // Without: the offset the linear-zone analysis predicts (50 µm), to within 20 %.
    EXPECT_GT(without[i], 0.8 * expected_offset) << ControllerName(kind) << " channel " << i;
    EXPECT_LT(without[i], 1.2 * expected_offset) << ControllerName(kind) << " channel " << i;
    EXPECT_LT(with[i], 0.01 * without[i]) << ControllerName(kind) << " channel " << i << ": "
                                          << with[i] << " m with, " << without[i] << " m without";
  }
  // The end effector's offset (its own acceleration V_a²/R_a) shrinks as well.
  for (int i = 0; i < 2; ++i) EXPECT_LT(with[i], 0.01 * without[i]) << ControllerName(kind);
  // The deployment controller feeds forward the same way (bit for bit on the default build,
  // tests/runtime/; here to within rounding).
  const Eigen::Vector4d runtime = SteadyError(kind, true, /*runtime=*/true);
  EXPECT_LT((runtime - with).cwiseAbs().maxCoeff(), 1e-12) << ControllerName(kind);
}

INSTANTIATE_TEST_SUITE_P(AdrcFamily, FeedforwardOnTheCircle,
                         ::testing::Values(ControllerKind::kFuzzyAdrc, ControllerKind::kAdrc),
                         [](const auto& info) {
                           return info.param == ControllerKind::kFuzzyAdrc ? "FuzzyAdrc" : "Adrc";
                         });

TEST(FeedforwardFlag, LeavesLadrcAndCtcPdUnchanged) {
  for (ControllerKind kind : {ControllerKind::kLadrc, ControllerKind::kCtcPd}) {
    const Scenario off = CircleScenario(kind, false), on = CircleScenario(kind, true);
    auto a = MakeController(off.controller, off.nominal);
    auto b = MakeController(on.controller, on.nominal);
    const RunResult ra = RunClosedLoop(off, *a, 1), rb = RunClosedLoop(on, *b, 1);
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(ra.metrics.channel[static_cast<std::size_t>(i)].itae,
                rb.metrics.channel[static_cast<std::size_t>(i)].itae)
          << ControllerName(kind);
    }
    EXPECT_EQ(ra.final_state.q, rb.final_state.q) << ControllerName(kind);
  }
}

}  // namespace
}  // namespace adrc
