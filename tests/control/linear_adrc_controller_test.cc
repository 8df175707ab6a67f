// The linear ADRC law (src/control/linear_adrc_controller.h) in a closed loop: u from the
// observer state it reports, the observer tracking the task state, and its third state z3
// estimating the model error: near zero on the exact model, clearly not on a heavier plant,
// whose error the loop still rejects.
#include "src/control/linear_adrc_controller.h"

#include <gtest/gtest.h>

#include "tests/control/controller_test_util.h"

namespace adrc {
namespace {

double MaxAbsZ3(const std::vector<TraceRow>& rows, double from) {
  double m = 0.0;
  for (const TraceRow& r : rows) {
    if (r.time >= from) m = std::max(m, r.control.eso_state.col(2).cwiseAbs().maxCoeff());
  }
  return m;
}

TEST(LinearAdrcController, EveryStepAppliesTheBandwidthLawToItsObserverState) {
  Scenario s = NominalScenario(ControllerKind::kLadrc, 1.0);
  s.controller.ladrc[1].b0 = 1.25;  // b0 enters the law (and the observer)
  LinearAdrcController controller(s.controller, s.nominal);
  for (const TraceRow& r : RecordRun(s, controller)) {
    for (std::size_t i = 0; i < kChannels; ++i) {
      const LadrcChannelGains& g = s.controller.ladrc[i];
      const int ch = static_cast<int>(i);
      const Eigen::Vector3d z = r.control.eso_state.row(ch).transpose();
      const double u = (g.omega_c * g.omega_c * (r.reference.position[ch] - z[0]) +
                        2.0 * g.omega_c * (r.reference.velocity[ch] - z[1]) +
                        r.reference.acceleration[ch] - z[2]) /
                       g.b0;
      ASSERT_EQ(r.control.u[ch], u) << "t = " << r.time << ", channel " << ch;
      EXPECT_TRUE(std::isnan(r.control.b1[ch]) && std::isnan(r.control.b2[ch]));
    }
  }
}

TEST(LinearAdrcController, TheObserverEstimatesTheModelErrorAndTheLoopRejectsIt) {
  const Scenario exact = NominalScenario(ControllerKind::kLadrc);
  LinearAdrcController on_exact(exact.controller, exact.nominal);
  const std::vector<TraceRow> rows = RecordRun(exact, on_exact);
  for (const TraceRow& r : rows) {
    if (r.time < 0.5) continue;
    ASSERT_LT((r.control.eso_state.col(0) - r.task).cwiseAbs().maxCoeff(), 1e-6) << r.time;
  }
  Scenario heavier = exact;
  heavier.plant.m0 *= 1.5;
  heavier.plant.J0 *= 1.5;
  heavier.plant.m2 *= 1.5;
  LinearAdrcController on_heavier(heavier.controller, heavier.nominal);
  const std::vector<TraceRow> mismatched = RecordRun(heavier, on_heavier);
  const double z3_exact = MaxAbsZ3(rows, 0.5), z3_heavier = MaxAbsZ3(mismatched, 0.5);
  EXPECT_GT(z3_heavier, 20.0 * z3_exact);
  EXPECT_LT(MaxError(mismatched, 3.0, 4.0), 1e-4);
}

}  // namespace
}  // namespace adrc
