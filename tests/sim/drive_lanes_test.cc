// The drives on K lanes (src/sim/drive_lanes.h) against ActuatorModel alone: every lane's
// applied torque, saturation flags and state have the bits of its run's drives, command after
// command and step after step, for K = 2, 4, 8 on every instruction set this CPU has, with
// torque limits, rate limits, lags, a computation delay and ideal drives side by side, several
// plant steps per command and lanes left out at some commands.
#include "src/sim/drive_lanes.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "tests/model/lane_test_util.h"

namespace adrc {
namespace {

using lane_test::SameBits;

// Lane i's drives: ideal on every fourth lane, else limits, a rate limit, a lag on some
// actuators and a computation delay on odd lanes.
ActuatorConfig DrivesOfLane(int i) {
  ActuatorConfig c;
  if (i % 4 == 0) return c;
  c.torque_limit = {8.0 + i, 8.0, 5.0, 6.0 - 0.1 * i};
  c.rate_limit = {ActuatorConfig::kNone, 4000.0, 3000.0 + 100.0 * i, ActuatorConfig::kNone};
  c.lag = {0.002, 0.0, 0.001 * i, 0.0};
  c.computation_delay = i % 2 == 1;
  return c;
}

template <typename P>
class DriveLanesTest : public ::testing::Test {};
TYPED_TEST_SUITE(DriveLanesTest, lane_test::LaneCounts);

TYPED_TEST(DriveLanesTest, EveryLaneHasTheBitsOfItsDrivesAlone) {
  constexpr int K = TypeParam::value;
  constexpr double kPlantStep = 1e-3;  // [s]
  for (InstructionSet isa : lane_test::SupportedInstructionSets()) {
    std::mt19937_64 rng(K);
    std::uniform_real_distribution<double> torque(-12.0, 12.0);
    std::vector<ActuatorModel> alone;
    for (int i = 0; i < K; ++i) alone.emplace_back(DrivesOfLane(i), kPlantStep);
    DriveLanes<K> lanes;
    for (int i = 0; i < K; ++i) lanes.SetLane(alone[static_cast<std::size_t>(i)], i);
    for (int command = 0; command < 60; ++command) {
      Vec4<Lanes<K>> tau;
      Mask<K> active{};
      std::vector<std::array<bool, 4>> saturated_alone(K);
      for (int i = 0; i < K; ++i) {
        const auto li = static_cast<std::size_t>(i);
        const Eigen::Vector4d t(torque(rng), torque(rng), torque(rng), torque(rng));
        for (int r = 0; r < 4; ++r) tau[r].Set(i, t[r]);
        const bool on = (command + i) % 7 != 0;  // every lane is left out at some commands
        active.Set(i, on);
        if (on) {
          saturated_alone[li] = alone[li].Command(t);
          alone[li].Step();
        }
      }
      std::array<Mask<K>, 4> saturated{};
      CommandDriveLanes<K>(isa, tau, active, &lanes, &saturated);
      for (int extra = 0; extra < command % 3; ++extra) {  // more plant steps per command
        StepDriveLanes<K>(isa, active, &lanes);
        for (int i = 0; i < K; ++i) {
          if (active[i]) alone[static_cast<std::size_t>(i)].Step();
        }
      }
      for (int i = 0; i < K; ++i) {
        const auto li = static_cast<std::size_t>(i);
        for (int r = 0; r < 4; ++r) {
          const auto lr = static_cast<std::size_t>(r);
          if (active[i]) {
            EXPECT_EQ(saturated[lr][i], saturated_alone[li][lr]) << "lane " << i << " drive " << r;
          }
          EXPECT_TRUE(SameBits(lanes.state.applied[r][i], alone[li].applied()[r]))
              << "lane " << i << " drive " << r << ", command " << command << ", "
              << InstructionSetName(isa);
          EXPECT_TRUE(SameBits(lanes.state.command[r][i], alone[li].state().command[r]));
        }
      }
    }
  }
}

}  // namespace
}  // namespace adrc
