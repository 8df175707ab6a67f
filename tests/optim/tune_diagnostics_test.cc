// The tune's diagnostics: the ideal-hardware warning appears exactly when the sensors are exact
// (no noise, bias or quantization) and no drive has a torque limit; the dimensions at a bound
// are those within 1 % of the unit-cube ends, with their gain values and bounds.
#include "optim/tuner/tune_diagnostics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/optim/search_space_test_util.h"

namespace adrc {
namespace {

TEST(TuneDiagnostics, TheIdealHardwareWarningAppearsExactlyWhenNothingLimitsTheGains) {
  const PlantHardware ideal;
  ASSERT_TRUE(IdealHardwareWarning(ideal).has_value());
  EXPECT_NE(IdealHardwareWarning(ideal)->find("bounds"), std::string::npos);

  const auto changed = [](auto edit) {
    PlantHardware h;
    edit(&h);
    return IdealHardwareWarning(h).has_value();
  };
  EXPECT_FALSE(changed([](PlantHardware* h) { h->actuators.torque_limit[3] = 15.0; }));
  EXPECT_FALSE(changed([](PlantHardware* h) { h->sensors.q_noise[0] = 1e-4; }));
  EXPECT_FALSE(changed([](PlantHardware* h) { h->sensors.v_noise[2] = 1e-3; }));
  EXPECT_FALSE(changed([](PlantHardware* h) { h->sensors.q_bias[4] = 1e-3; }));
  EXPECT_FALSE(changed([](PlantHardware* h) { h->sensors.encoder_counts[1] = 4096; }));
  // What does not limit the gains keeps the warning: a lag, a delay, a latency.
  EXPECT_TRUE(changed([](PlantHardware* h) {
    h->actuators.lag = {0.002, 0.002, 0.002, 0.002};
    h->actuators.computation_delay = true;
    h->sensors.latency = 0.001;
  }));
}

TEST(TuneDiagnostics, DimensionsWithinOnePercentOfABoundAreListedWithTheirValues) {
  SearchSpace space;
  space.controller = ControllerKind::kLadrc;
  using search_space_test::Dimension;
  space.dimensions = {Dimension("ladrc.omega_o", 10, 1000, true),
                      Dimension("ladrc.omega_c", 1, 100, false),
                      Dimension("ladrc.b0", 0.1, 10, false)};
  const std::vector<BoundContact> at = DimensionsAtBounds(space, {0.995, 0.5, 0.004});
  ASSERT_EQ(at.size(), 2u);
  EXPECT_EQ(at[0].label, "ladrc.omega_o");
  EXPECT_TRUE(at[0].upper);
  EXPECT_DOUBLE_EQ(at[0].bound, 1000.0);
  EXPECT_NEAR(at[0].value, 10.0 * std::pow(100.0, 0.995), 1e-9);  // on the log scale
  EXPECT_EQ(at[1].label, "ladrc.b0");
  EXPECT_FALSE(at[1].upper);
  EXPECT_DOUBLE_EQ(at[1].bound, 0.1);
  EXPECT_TRUE(DimensionsAtBounds(space, {0.989, 0.011, 0.5}).empty());
}

}  // namespace
}  // namespace adrc
