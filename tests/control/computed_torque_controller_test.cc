// Computed torque with PD (src/control/computed_torque_controller.h): with the exact model and
// no disturbance each channel's error follows ë + kd ė + kp e = 0, here critically damped
// (kp = ω², kd = 2ω): e(t) = (e0 + (ė0 + ω e0) t) e^{−ω t}, up to the zero-order hold; and it
// reports kp, kd as its gains and no observer state.
#include "src/control/computed_torque_controller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/control/controller_test_util.h"

namespace adrc {
namespace {

TEST(ComputedTorqueController, OnTheExactModelEachChannelFollowsThePdErrorDynamics) {
  const Scenario s = NominalScenario(ControllerKind::kCtcPd, 1.0);
  ComputedTorqueController controller(s.controller, s.nominal);
  const std::vector<TraceRow> rows = RecordRun(s, controller);
  ASSERT_EQ(rows.size(), 1000u);
  for (int ch = 0; ch < kChannels; ++ch) {
    const CtcPdChannelGains& g = s.controller.ctc_pd[static_cast<std::size_t>(ch)];
    const double w = std::sqrt(g.kp);
    ASSERT_DOUBLE_EQ(g.kd, 2.0 * w);
    const double e0 = rows[0].error[ch];
    const double edot0 = rows[0].reference.velocity[ch];  // the start is at rest: Ẋ(0) = 0
    double peak = 0.0, worst = 0.0;
    for (const TraceRow& r : rows) {
      const double t = r.time;
      const double expected = (e0 + (edot0 + w * e0) * t) * std::exp(-w * t);
      peak = std::max(peak, std::abs(expected));
      worst = std::max(worst, std::abs(r.error[ch] - expected));
    }
    // The hold delays the loop by about h/2: a deviation of order ω h (2.5 %) of the peak.
    // y_c starts on its reference at rest and has nothing to follow.
    const double h = s.controller.sample_time;
    EXPECT_LT(worst, 2.0 * w * h * peak + 1e-7) << "channel " << ch;
    EXPECT_EQ(peak > 1e-3, ch != kYcTask) << "channel " << ch;
  }
}

TEST(ComputedTorqueController, ReportsItsGainsAndNoObserver) {
  const Scenario s = NominalScenario(ControllerKind::kCtcPd, 0.01);
  ComputedTorqueController controller(s.controller, s.nominal);
  for (const TraceRow& r : RecordRun(s, controller)) {
    EXPECT_TRUE(r.control.eso_state.array().isNaN().all());
    for (int ch = 0; ch < kChannels; ++ch) {
      EXPECT_EQ(r.control.b1[ch], s.controller.ctc_pd[static_cast<std::size_t>(ch)].kp);
      EXPECT_EQ(r.control.b2[ch], s.controller.ctc_pd[static_cast<std::size_t>(ch)].kd);
    }
  }
}

}  // namespace
}  // namespace adrc
