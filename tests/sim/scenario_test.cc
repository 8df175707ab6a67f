// The scenario's consistency rules (src/sim/scenario.h): the one whole-multiple rule at its
// edges (n = 1, tolerance 1e-6 in n, below 1, non-finite, floating-point quotients) and
// ValidateScenario's messages and order for the time steps, the hold interval checked even with
// the disturbance off, and the arm's reach.
#include "src/sim/scenario.h"

#include <gtest/gtest.h>

#include <limits>

namespace adrc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(IsWholeMultiple, WholeQuotientsOfAtLeastOne) {
  EXPECT_TRUE(IsWholeMultiple(1e-3, 1e-3));  // n = 1
  EXPECT_TRUE(IsWholeMultiple(0.01, 1e-3));
  EXPECT_TRUE(IsWholeMultiple(60.0, 1e-3));
  EXPECT_TRUE(IsWholeMultiple(0.3, 0.1));  // 2.9999999999999996 in doubles
  EXPECT_TRUE(IsWholeMultiple(0.7, 0.1));  // 6.999999999999999
  EXPECT_FALSE(IsWholeMultiple(1.5e-3, 1e-3));
  EXPECT_FALSE(IsWholeMultiple(2.5e-3, 1e-3));
}

TEST(IsWholeMultiple, ToleranceIsOneMillionthOfTheQuotient) {
  EXPECT_TRUE(IsWholeMultiple(3.0 + 9e-7, 1.0));
  EXPECT_TRUE(IsWholeMultiple(3.0 - 9e-7, 1.0));
  EXPECT_FALSE(IsWholeMultiple(3.0 + 1.1e-6, 1.0));
  EXPECT_FALSE(IsWholeMultiple(3.0 - 1.1e-6, 1.0));
  EXPECT_TRUE(IsWholeMultiple(1000.0 + 9e-7, 1.0));  // absolute in n, not relative
}

TEST(IsWholeMultiple, QuotientsBelowOneAreRejected) {
  EXPECT_FALSE(IsWholeMultiple(0.0, 1e-3));  // n = 0 is whole but not >= 1
  EXPECT_FALSE(IsWholeMultiple(5e-4, 1e-3));
  EXPECT_FALSE(IsWholeMultiple(-2e-3, 1e-3));
  EXPECT_FALSE(IsWholeMultiple(1.0 - 1e-8, 1.0));  // within 1e-6 of 1, but below 1 − 1e-9
  EXPECT_TRUE(IsWholeMultiple(1.0 - 5e-10, 1.0));
}

TEST(IsWholeMultiple, NonFiniteQuotientsAreRejected) {
  EXPECT_FALSE(IsWholeMultiple(1.0, 0.0));
  EXPECT_FALSE(IsWholeMultiple(0.0, 0.0));
  EXPECT_FALSE(IsWholeMultiple(kInf, 1.0));
  EXPECT_FALSE(IsWholeMultiple(kNaN, 1.0));
  EXPECT_FALSE(IsWholeMultiple(1.0, kNaN));
  EXPECT_FALSE(IsWholeMultiple(kInf, kInf));
}

TEST(ValidateScenario, ThePaperScenarioIsConsistent) {
  EXPECT_EQ(ValidateScenario(PaperScenario()), "");
}

TEST(ValidateScenario, NamesTheFirstTimeStepThatIsNotAWholeMultiple) {
  Scenario s = PaperScenario();
  s.controller.sample_time = 1.5e-3;
  s.disturbance.hold_interval = 2.5e-3;
  s.simulation.duration = 1.0005;
  EXPECT_EQ(ValidateScenario(s),
            "$.controller.sample_time = 0.0015: must be a whole multiple (>= 1) of "
            "$.simulation.plant_step = 0.001");
  s.controller.sample_time = 1e-3;
  EXPECT_EQ(ValidateScenario(s),
            "$.disturbance.hold_interval = 0.0025: must be a whole multiple (>= 1) of "
            "$.simulation.plant_step = 0.001");
  s.disturbance.hold_interval = 0.02;
  EXPECT_EQ(ValidateScenario(s),
            "$.simulation.duration = 1.0005: must be a whole multiple (>= 1) of "
            "$.controller.sample_time = 0.001");
  s.simulation.duration = 1.0;
  EXPECT_EQ(ValidateScenario(s), "");
}

TEST(ValidateScenario, ChecksTheHoldIntervalEvenWithTheDisturbanceOff) {
  Scenario s = PaperScenario();
  s.disturbance.enabled = false;
  s.disturbance.hold_interval = 1.5e-3;
  EXPECT_EQ(ValidateScenario(s),
            "$.disturbance.hold_interval = 0.0015: must be a whole multiple (>= 1) of "
            "$.simulation.plant_step = 0.001");
}

TEST(ValidateScenario, ChecksTheStepsBeforeTheirRatios) {
  Scenario s = PaperScenario();
  s.simulation.plant_step = 0.0;
  EXPECT_EQ(ValidateScenario(s), "$.simulation.plant_step = 0: must be > 0 [s]");
  s = PaperScenario();
  s.simulation.duration = kInf;
  EXPECT_EQ(ValidateScenario(s), "$.simulation.duration = inf: must be > 0 [s]");
  s = PaperScenario();
  s.simulation.divergence_bound = -1.0;
  EXPECT_EQ(ValidateScenario(s), "$.simulation.divergence_bound = -1: must be > 0 [m]");
}

TEST(ValidateScenario, TheReferenceMustStayWithinTheArmsReach) {
  Scenario s = PaperScenario();
  s.trajectory.sine[1].amplitude = 0.36;  // |y_a − y_c| reaches 0.36 m > l2 = 0.35 m
  const std::string e = ValidateScenario(s);
  EXPECT_EQ(e.rfind("$.trajectory: at t = ", 0), 0u) << e;
  EXPECT_NE(e.find("beyond the arm's reach l2 = 0.35 m"), std::string::npos) << e;
}

}  // namespace
}  // namespace adrc
