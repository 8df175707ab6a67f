// The contract every control law keeps (src/control/controller.h), for each of the four:
// MakeController builds the law asked for; on the nominal model without disturbance the closed
// loop converges to the reference from an initial error; Reset() restores the initial state bit
// for bit (a used controller repeats a run exactly, and equals a fresh one).
#include "src/control/controller.h"

#include <gtest/gtest.h>

#include "tests/control/controller_test_util.h"

namespace adrc {
namespace {

void ExpectSameBits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  ASSERT_EQ(a.size(), b.size());
  for (Eigen::Index k = 0; k < a.size(); ++k) {
    // NaN where a law has no such quantity: equal when both are NaN.
    if (std::isnan(a.data()[k]) && std::isnan(b.data()[k])) continue;
    EXPECT_EQ(a.data()[k], b.data()[k]) << "entry " << k;
  }
}

void ExpectSameRuns(const std::vector<TraceRow>& a, const std::vector<TraceRow>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    SCOPED_TRACE(k);
    ExpectSameBits(a[k].control.torque, b[k].control.torque);
    ExpectSameBits(a[k].control.u, b[k].control.u);
    ExpectSameBits(a[k].control.eso_state, b[k].control.eso_state);
    ExpectSameBits(a[k].control.b1, b[k].control.b1);
    ExpectSameBits(a[k].control.b2, b[k].control.b2);
    ExpectSameBits(a[k].state.q, b[k].state.q);
    if (::testing::Test::HasFailure()) return;  // one row is enough to read
  }
}

class EveryController : public ::testing::TestWithParam<ControllerKind> {};

TEST_P(EveryController, MakeControllerBuildsTheLawAskedFor) {
  ControllerConfig config;
  config.kind = GetParam();
  EXPECT_EQ(MakeController(config, ModelParams())->kind(), GetParam());
}

TEST_P(EveryController, ConvergesToTheReferenceOnTheNominalModel) {
  const Scenario s = NominalScenario(GetParam());
  auto controller = MakeController(s.controller, s.nominal);
  const std::vector<TraceRow> rows = RecordRun(s, *controller);
  ASSERT_EQ(rows.size(), 4000u);
  const double initial = MaxError(rows, 0.0, 0.0);
  EXPECT_GT(initial, 5e-3);  // the start is 1 cm off the reference
  // The error decays (ω_c = 25 rad/s for every default law) and stays down: to rounding for
  // the laws with the Ẍ_d feedforward; the paper's law has none and keeps a small lag
  // behind the curved y_a reference (about 2e-3 of the initial error).
  EXPECT_LT(MaxError(rows, 1.0, 1.1), 1e-2 * initial);
  const bool feedforward =
      GetParam() == ControllerKind::kLadrc || GetParam() == ControllerKind::kCtcPd;
  EXPECT_LT(MaxError(rows, 3.0, 4.0), (feedforward ? 1e-4 : 5e-3) * initial);
}

TEST_P(EveryController, ResetRestoresTheInitialStateBitForBit) {
  const Scenario s = NominalScenario(GetParam(), 1.0);
  auto used = MakeController(s.controller, s.nominal);
  const std::vector<TraceRow> first = RecordRun(s, *used);
  // Leave the controller in another state: a run from elsewhere, cut short.
  Scenario other = s;
  other.initial_state.q[kTheta1] -= 0.1;
  other.simulation.duration = 0.3;
  RecordRun(other, *used);
  const std::vector<TraceRow> again = RecordRun(s, *used);  // RunClosedLoop calls Reset
  ExpectSameRuns(first, again);
  auto fresh = MakeController(s.controller, s.nominal);
  ExpectSameRuns(first, RecordRun(s, *fresh));
}

INSTANTIATE_TEST_SUITE_P(Laws, EveryController,
                         ::testing::Values(ControllerKind::kFuzzyAdrc, ControllerKind::kAdrc,
                                           ControllerKind::kLadrc, ControllerKind::kCtcPd),
                         [](const ::testing::TestParamInfo<ControllerKind>& info) {
                           std::string name(ControllerName(info.param));
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
}  // namespace adrc
