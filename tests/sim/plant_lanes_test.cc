// Rk4StepLanes<K> (src/sim/plant_lanes.h) advances lane i with the bits Rk4Step gives run i
// alone, step after step (q and v compared after each of 150 consecutive steps, 4 sets of runs),
// for K = 2, 4, 8 on every instruction set this CPU has, each lane with its own plant parameters,
// initial state, torques and end-effector force (new ones every step).
#include "src/sim/plant_lanes.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "src/model/instruction_set.h"
#include "src/model/lane_parameters.h"
#include "src/sim/closed_loop_simulator.h"
#include "tests/model/lane_test_util.h"

namespace adrc {
namespace {

using lane_test::SameBits;

PlantState RandomState(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> position(-3.0, 3.0), angle(-3.0, 3.0),
      elevation(-1.4, 1.4), rate(-4.0, 4.0);
  PlantState x;
  x.q << position(rng), position(rng), angle(rng), angle(rng), elevation(rng);
  x.v << rate(rng), rate(rng), rate(rng), rate(rng);
  return x;
}

template <typename P>
class PlantLanes : public ::testing::Test {};
TYPED_TEST_SUITE(PlantLanes, lane_test::LaneCounts);

TYPED_TEST(PlantLanes, EveryLaneStepsWithTheBitsOfItsScalarRk4) {
  constexpr int K = TypeParam::value;
  using L = Lanes<K>;
  constexpr double kStep = 1e-3;  // [s]
  std::mt19937_64 rng(K);
  std::uniform_real_distribution<double> torque(-20.0, 20.0), force(-30.0, 30.0);
  for (int batch = 0; batch < 4; ++batch) {
    for (InstructionSet isa : lane_test::SupportedInstructionSets()) {
      PlantLaneParameters<K> lanes_p;
      std::vector<ModelParams> params;
      std::vector<PlantState> x;
      PlantStateOf<L> lanes_x;
      for (int i = 0; i < K; ++i) {
        params.push_back(lane_test::RandomModelParameters(rng, 0.3, 1.0));
        x.push_back(RandomState(rng));
        lanes_p.SetLane(params.back(), i);
        for (int j = 0; j < 5; ++j) lanes_x.q[j].Set(i, x.back().q[j]);
        for (int j = 0; j < 4; ++j) lanes_x.v[j].Set(i, x.back().v[j]);
      }
      for (int step = 0; step < 150; ++step) {
        std::vector<Eigen::Vector4d> tau;
        std::vector<Eigen::Vector2d> f;
        for (int i = 0; i < K; ++i) {
          tau.emplace_back(torque(rng), torque(rng), torque(rng), torque(rng));
          f.emplace_back(force(rng), force(rng));
        }
        Rk4StepLanes<K>(isa, lanes_p, kStep, lane_test::LanesOf<K>(tau), lane_test::LanesOf<K>(f),
                        &lanes_x);
        for (int i = 0; i < K; ++i) {
          const auto k = static_cast<std::size_t>(i);
          Rk4Step(params[k], kStep, tau[k], f[k], &x[k]);
          EXPECT_TRUE(SameBits(lane_test::LaneOf(lanes_x.q, i), x[k].q))
              << "q, " << InstructionSetName(isa) << ", lane " << i << ", step " << step;
          EXPECT_TRUE(SameBits(lane_test::LaneOf(lanes_x.v, i), x[k].v))
              << "v, " << InstructionSetName(isa) << ", lane " << i << ", step " << step;
        }
        if (::testing::Test::HasFailure()) return;
      }
    }
  }
}

}  // namespace
}  // namespace adrc
