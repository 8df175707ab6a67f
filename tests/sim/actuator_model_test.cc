// The drives: saturation, rate limit, lag and computation delay (src/sim/actuator_model.h).

#include "src/sim/actuator_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace adrc {
namespace {

TEST(ActuatorModel, IdealDrivesApplyTheCommandExactly) {
  ActuatorModel drives(ActuatorConfig{}, 1e-3);
  const Eigen::Vector4d tau(0.1 + 0.2, -1e300, 3.0, -0.0);
  const std::array<bool, 4> sat = drives.Command(tau);
  EXPECT_EQ(drives.Step(), tau);
  for (bool s : sat) EXPECT_FALSE(s);
}

TEST(ActuatorModel, SaturationClipsEveryCommandAndFlagsIt) {
  ActuatorConfig c;
  c.torque_limit = {20, 20, 15, 5};
  ActuatorModel drives(c, 1e-3);
  const std::array<bool, 4> sat = drives.Command(Eigen::Vector4d(25, -19, -15, 1e6));
  EXPECT_EQ(drives.Step(), Eigen::Vector4d(20, -19, -15, 5));
  EXPECT_TRUE(sat[0]);
  EXPECT_FALSE(sat[1]);
  EXPECT_TRUE(sat[2]);  // at the limit counts as saturated
  EXPECT_TRUE(sat[3]);
}

TEST(ActuatorModel, RateLimitRampsAtTheRate) {
  ActuatorConfig c;
  c.rate_limit = {1000, 1000, 1000, 1000};  // 1 N·m per 1 ms step
  ActuatorModel drives(c, 1e-3);
  drives.Command(Eigen::Vector4d(3.5, -2, 0.25, 0));
  EXPECT_NEAR(drives.Step()[0], 1.0, 1e-12);
  EXPECT_NEAR(drives.Step()[0], 2.0, 1e-12);
  EXPECT_NEAR(drives.Step()[0], 3.0, 1e-12);
  const Eigen::Vector4d last = drives.Step();
  EXPECT_EQ(last, Eigen::Vector4d(3.5, -2, 0.25, 0));  // reached, then held exactly
}

TEST(ActuatorModel, LagIsTheExactFirstOrderStepResponse) {
  ActuatorConfig c;
  c.lag = {0.01, 0.01, 0.01, 0.01};
  c.torque_limit = {10, 10, 10, 10};
  const double h = 1e-3;
  ActuatorModel drives(c, h);
  drives.Command(Eigen::Vector4d(8, -8, 50, 0));  // the third is clipped to 10 first
  Eigen::Vector4d tau;
  for (int j = 1; j <= 30; ++j) tau = drives.Step();
  const double expected = 1.0 - std::exp(-30 * h / 0.01);
  EXPECT_NEAR(tau[0], 8 * expected, 1e-12);
  EXPECT_NEAR(tau[1], -8 * expected, 1e-12);
  EXPECT_NEAR(tau[2], 10 * expected, 1e-12);
  EXPECT_LE(tau.cwiseAbs().maxCoeff(), 10.0);
}

TEST(ActuatorModel, ComputationDelayAppliesThePreviousCommand) {
  ActuatorConfig c;
  c.computation_delay = true;
  ActuatorModel drives(c, 1e-3);
  drives.Command(Eigen::Vector4d(1, 2, 3, 4));
  EXPECT_EQ(drives.Step(), Eigen::Vector4d::Zero());  // nothing reached the drives yet
  drives.Command(Eigen::Vector4d(5, 6, 7, 8));
  EXPECT_EQ(drives.Step(), Eigen::Vector4d(1, 2, 3, 4));
  drives.Command(Eigen::Vector4d::Zero());
  EXPECT_EQ(drives.Step(), Eigen::Vector4d(5, 6, 7, 8));
}

TEST(ActuatorModel, ValidateNamesTheFieldTheValueAndTheRule) {
  ActuatorConfig c;
  EXPECT_EQ(c.Validate(), "");
  c.torque_limit[1] = 0;
  EXPECT_EQ(c.Validate(), "torque_limit[1] = 0: must be > 0 [N·m] (or null for no limit)");
  c = ActuatorConfig{};
  c.lag[3] = -1e-3;
  EXPECT_EQ(c.Validate(), "lag[3] = -0.001: must be >= 0 [s] (0 = no lag)");
  c = ActuatorConfig{};
  c.rate_limit[0] = -5;
  EXPECT_EQ(c.Validate(), "rate_limit[0] = -5: must be > 0 [N·m/s] (or null for no limit)");
}

}  // namespace
}  // namespace adrc
