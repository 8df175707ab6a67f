// The fuzzy ADRC law (src/control/fuzzy_adrc_controller.h) as it runs in a closed loop: eq. (12)
// u = b1 fal(e1) + b2 fal(e2) − z3 from the observer state it reports, eq. (14)
// b = max(0, b' + Δb(e1, e2)) for fuzzy-adrc and b = b' for adrc, and zero fuzzy output scales
// turning fuzzy-adrc into adrc bit for bit.
#include "src/control/fuzzy_adrc_controller.h"

#include <gtest/gtest.h>

#include "tests/control/controller_test_util.h"

namespace adrc {
namespace {

TEST(FuzzyAdrcController, EveryStepAppliesEquations12And14ToItsObserverState) {
  const Scenario s = NominalScenario(ControllerKind::kFuzzyAdrc, 1.0);
  FuzzyAdrcController controller(s.controller, s.nominal, /*use_fuzzy=*/true);
  const std::vector<TraceRow> rows = RecordRun(s, controller);
  ASSERT_EQ(rows.size(), 1000u);
  int corrected = 0;
  for (std::size_t i = 0; i < kChannels; ++i) {
    const NonlinearFeedbackGains& f = s.controller.adrc.feedback[i];
    const FuzzyGainScheduler fuzzy(s.controller.adrc.fuzzy[i], s.controller.adrc.rules);
    const FalFunction fal1(f.theta1, f.delta1), fal2(f.theta2, f.delta2);
    const int ch = static_cast<int>(i);
    for (const TraceRow& r : rows) {
      const double e1 = r.reference.position[ch] - r.control.eso_state(ch, 0);
      const double e2 = r.reference.velocity[ch] - r.control.eso_state(ch, 1);
      double db1, db2;
      fuzzy.Evaluate(e1, e2, &db1, &db2);
      const double b1 = std::max(0.0, f.b1 + db1), b2 = std::max(0.0, f.b2 + db2);
      ASSERT_EQ(r.control.b1[ch], b1) << "t = " << r.time;
      ASSERT_EQ(r.control.b2[ch], b2) << "t = " << r.time;
      ASSERT_EQ(r.control.u[ch], b1 * fal1(e1) + b2 * fal2(e2) - r.control.eso_state(ch, 2));
      corrected += b1 != f.b1;
    }
  }
  EXPECT_GT(corrected, 100);  // the fuzzy correction is at work, not idle at ZO
}

TEST(FuzzyAdrcController, TheAdrcLawKeepsTheInitialGains) {
  const Scenario s = NominalScenario(ControllerKind::kAdrc, 1.0);
  FuzzyAdrcController controller(s.controller, s.nominal, /*use_fuzzy=*/false);
  EXPECT_EQ(controller.kind(), ControllerKind::kAdrc);
  for (const TraceRow& r : RecordRun(s, controller)) {
    for (std::size_t i = 0; i < kChannels; ++i) {
      ASSERT_EQ(r.control.b1[static_cast<int>(i)], s.controller.adrc.feedback[i].b1);
      ASSERT_EQ(r.control.b2[static_cast<int>(i)], s.controller.adrc.feedback[i].b2);
    }
  }
}

TEST(FuzzyAdrcController, ZeroFuzzyOutputScalesGiveTheAdrcLawBitForBit) {
  Scenario s = NominalScenario(ControllerKind::kFuzzyAdrc, 1.0);
  for (FuzzyChannelParams& p : s.controller.adrc.fuzzy) p.kb1 = p.kb2 = 0.0;
  FuzzyAdrcController fuzzy(s.controller, s.nominal, /*use_fuzzy=*/true);
  FuzzyAdrcController plain(s.controller, s.nominal, /*use_fuzzy=*/false);
  const std::vector<TraceRow> a = RecordRun(s, fuzzy), b = RecordRun(s, plain);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].control.torque, b[k].control.torque) << "t = " << a[k].time;
    ASSERT_EQ(a[k].state.q, b[k].state.q) << "t = " << a[k].time;
  }
  // With the default scales the two laws differ.
  const Scenario d = NominalScenario(ControllerKind::kFuzzyAdrc, 1.0);
  FuzzyAdrcController with_scales(d.controller, d.nominal, /*use_fuzzy=*/true);
  EXPECT_NE(RecordRun(d, with_scales).back().control.torque, b.back().control.torque);
}

}  // namespace
}  // namespace adrc
