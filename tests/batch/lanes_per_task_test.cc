#include "src/batch/lanes_per_task.h"

#include <gtest/gtest.h>

#include <cstddef>

namespace adrc {
namespace {

constexpr InstructionSet kAllSets[] = {InstructionSet::kBaseline, InstructionSet::kAvx2,
                                       InstructionSet::kAvx512};

double ModelTime(InstructionSet isa, int lanes, std::size_t jobs, int tasks) {
  const std::size_t slots = static_cast<std::size_t>(tasks) * static_cast<std::size_t>(lanes);
  return static_cast<double>((jobs + slots - 1) / slots) * RelativeLaneStepCost(isa, lanes);
}

TEST(RelativeLaneStepCost, IsOneAloneAndGrowsWithTheLanesButLessThanTheirNumberUpToTheNatural) {
  for (InstructionSet isa : kAllSets) {
    SCOPED_TRACE(InstructionSetName(isa));
    EXPECT_EQ(RelativeLaneStepCost(isa, 1), 1.0);
    for (int k = 2; k <= NaturalLanes(isa); k *= 2) {
      EXPECT_GT(RelativeLaneStepCost(isa, k), RelativeLaneStepCost(isa, k / 2));
      EXPECT_LT(RelativeLaneStepCost(isa, k), static_cast<double>(k));  // the lanes pay
    }
  }
}

TEST(LanesPerTask, TheMainJobsTwelveTrainingRunsOnTwoThreadsTakeEightLanesOnAvx512) {
  // One round of 8 lanes (3.2) against two of 4 (2 × 2.1): the old rule (halve while above the
  // task's share of 6) gave 4.
  EXPECT_EQ(LanesPerTask(InstructionSet::kAvx512, 8, 12, 2), 8);
}

TEST(LanesPerTask, ATunesEightRunsOnTwoThreadsTakeFourLanesAndOnOneThreadEight) {
  EXPECT_EQ(LanesPerTask(InstructionSet::kAvx512, 8, 8, 2), 4);
  EXPECT_EQ(LanesPerTask(InstructionSet::kAvx512, 8, 8, 1), 8);
  EXPECT_EQ(LanesPerTask(InstructionSet::kAvx512, 8, 6, 2), 4);  // the old rule: 2
}

TEST(LanesPerTask, AtMostOneRunPerTaskRunsAloneAndALargeBatchTakesTheNaturalLanes) {
  for (InstructionSet isa : kAllSets) {
    SCOPED_TRACE(InstructionSetName(isa));
    EXPECT_EQ(LanesPerTask(isa, NaturalLanes(isa), 2, 2), 1);
    EXPECT_EQ(LanesPerTask(isa, NaturalLanes(isa), 1, 4), 1);
    EXPECT_EQ(LanesPerTask(isa, NaturalLanes(isa), 1000, 2), NaturalLanes(isa));
    EXPECT_EQ(LanesPerTask(isa, 1, 1000, 2), 1);  // a request of 1 is kept
  }
}

TEST(LanesPerTask, IsAHalvingOfTheMaximumWithTheLeastModelledTimeAndTheFewestLanesOnATie) {
  for (InstructionSet isa : kAllSets) {
    for (int max_lanes : {1, 2, 4, 8}) {
      for (int tasks = 1; tasks <= 4; ++tasks) {
        for (std::size_t jobs = 1; jobs <= 100; ++jobs) {
          SCOPED_TRACE(testing::Message() << InstructionSetName(isa) << " max " << max_lanes
                                          << " tasks " << tasks << " jobs " << jobs);
          const int k = LanesPerTask(isa, max_lanes, jobs, tasks);
          ASSERT_GE(k, 1);
          ASSERT_LE(k, max_lanes);
          ASSERT_EQ(max_lanes % k, 0);
          ASSERT_EQ(k & (k - 1), 0);
          const double chosen = ModelTime(isa, k, jobs, tasks);
          for (int other = max_lanes; other >= 1; other /= 2) {
            ASSERT_LE(chosen, ModelTime(isa, other, jobs, tasks)) << "other " << other;
            if (other < k) ASSERT_LT(chosen, ModelTime(isa, other, jobs, tasks));
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace adrc
