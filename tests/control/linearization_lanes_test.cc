// PrepareLinearizationLanes<K> + ExtractLane (src/control/linearization_lanes.h) give lane i the
// bits FeedbackLinearization::Prepare gives run i alone (X, Ẋ, J, J̇ v, Mr, h, σ_min(J)), for
// K = 2, 4, 8 on every instruction set this CPU has, each lane with its own nominal parameters
// (LaneModel::SetLane), q and v: random configurations, and θ2 at and near 90° (J singular:
// σ_min ≈ 1e-17 at θ2 = π/2 in double, about proportional to |θ2 − π/2| nearby) beside regular
// lanes.
#include "src/control/linearization_lanes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "src/control/feedback_linearization.h"
#include "src/model/instruction_set.h"
#include "src/model/lane_parameters.h"
#include "tests/model/lane_test_util.h"

namespace adrc {
namespace {

using lane_test::SameBits;

// Random q; θ2 random in (−1.5, 1.5) rad or 90° (±π/2) plus 0 or ±10^−(3…15).
Vec5<double> RandomConfiguration(std::mt19937_64& rng) {
  constexpr double kHalfPi = 1.57079632679489661923;
  std::uniform_real_distribution<double> position(-5.0, 5.0), angle(-10.0, 10.0),
      elevation(-1.5, 1.5), unit(0.0, 1.0);
  Vec5<double> q(position(rng), position(rng), angle(rng), angle(rng), elevation(rng));
  if (unit(rng) < 0.4) {
    const double offset = unit(rng) < 0.3 ? 0.0 : std::pow(10.0, -3.0 - 12.0 * unit(rng));
    q[kTheta2] = (unit(rng) < 0.5 ? kHalfPi : -kHalfPi) + (unit(rng) < 0.5 ? offset : -offset);
  }
  return q;
}

Eigen::Vector4d RandomRates(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> rate(-8.0, 8.0);
  return Eigen::Vector4d(rate(rng), rate(rng), rate(rng), rate(rng));
}

::testing::AssertionResult SamePoint(const LinearizationPoint& got,
                                     const LinearizationPoint& want) {
  const std::pair<const char*, ::testing::AssertionResult> fields[] = {
      {"task_position", SameBits(got.task_position, want.task_position)},
      {"task_velocity", SameBits(got.task_velocity, want.task_velocity)},
      {"jacobian", SameBits(got.jacobian, want.jacobian)},
      {"jacobian_rate_times_v", SameBits(got.jacobian_rate_times_v, want.jacobian_rate_times_v)},
      {"mass", SameBits(got.dynamics.mass, want.dynamics.mass)},
      {"bias", SameBits(got.dynamics.bias, want.dynamics.bias)},
      {"sigma_min", SameBits(got.sigma_min, want.sigma_min)}};
  for (const auto& [name, result] : fields) {
    if (!result) return ::testing::AssertionFailure() << name << " " << result.message();
  }
  return ::testing::AssertionSuccess();
}

template <typename P>
class LinearizationLanes : public ::testing::Test {};
TYPED_TEST_SUITE(LinearizationLanes, lane_test::LaneCounts);

TYPED_TEST(LinearizationLanes, EveryLaneHasTheBitsOfItsScalarPrepare) {
  constexpr int K = TypeParam::value;
  using L = Lanes<K>;
  std::mt19937_64 rng(K);
  const FeedbackLinearizationOptions options;
  for (InstructionSet isa : lane_test::SupportedInstructionSets()) {
    int singular = 0, near_singular = 0, regular = 0;
    for (int trial = 0; trial < 800 / K; ++trial) {
      NominalLaneParameters<K> nominal;
      std::vector<ModelParams> params;
      std::vector<Vec5<double>> q;
      std::vector<Eigen::Vector4d> v;
      for (int i = 0; i < K; ++i) {
        params.push_back(lane_test::RandomModelParameters(rng, 0.2, 0.5));
        q.push_back(RandomConfiguration(rng));
        v.push_back(RandomRates(rng));
        nominal.SetLane(params.back(), i);
      }
      const Vec5<L> lq = lane_test::LanesOf<K>(q);
      const Vec4<L> lv = lane_test::LanesOf<K>(v);
      LinearizationPointOf<L> lanes;
      PrepareLinearizationLanes<K>(isa, nominal, lq, lv, &lanes);
      for (int i = 0; i < K; ++i) {
        const auto k = static_cast<std::size_t>(i);
        LinearizationPoint got, want;
        ExtractLane<K>(lanes, i, &got);
        FeedbackLinearization(params[k], options).Prepare(q[k], v[k], &want);
        EXPECT_TRUE(SamePoint(got, want))
            << InstructionSetName(isa) << ", lane " << i
            << ", q = " << q[k].transpose().format(Eigen::IOFormat(17))
            << ", v = " << v[k].transpose();
        singular += want.sigma_min < 1e-12;
        near_singular += want.sigma_min >= 1e-12 && want.sigma_min < 1e-4;
        regular += want.sigma_min >= 1e-4;
      }
      if (::testing::Test::HasFailure()) return;
    }
    // Lanes on, near and away from the singularity.
    EXPECT_GT(singular, 5) << InstructionSetName(isa);
    EXPECT_GT(near_singular, 5) << InstructionSetName(isa);
    EXPECT_GT(regular, 50) << InstructionSetName(isa);
  }
}

}  // namespace
}  // namespace adrc
