// FastPower on Lanes<K> (src/model/fast_power_lanes.h) gives every lane the bits of the scalar
// adrc_runtime::FastPower, for K = 2, 4, 8 on every instruction set this CPU has: log-uniform a
// over 1e-12…1e12 with θ in (0, 1), the edges of the fast path (2^±1000, |θ log a| = 700), and
// the fallback lanes (0, subnormal, negative, ±inf, NaN, large θ) mixed with fast lanes in the
// same vector.
#include "src/model/fast_power_lanes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "adrc_runtime/fast_power.h"
#include "src/model/instruction_set.h"
#include "tests/model/lane_test_util.h"

namespace adrc {
namespace {

using lane_test::SameBits;

constexpr std::size_t kEdgeCases = 18;  // the first entries of Inputs()

std::vector<std::pair<double, double>> Inputs() {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::pair<double, double>> in = {
      {1.0, 0.5},       {4.0, 0.5}, {0x1p-1000, 0.5}, {0x1p1000, 0.5}, {0x1p1001, 0.5},
      {0x1p-1001, 0.5}, {0.0, 0.5}, {1e-310, 0.5},    {-3.0, 0.5},     {inf, 0.5},
      {nan, 0.5},       {2.0, nan}, {1e300, 1.1},     {1e-300, 1.1},   {2.0, 1e4}};
  // |θ log a| at 700, the fast path's edge, from either side.
  const double theta_edge = 700.0 / (900.0 * std::log(2.0));
  for (double t : {theta_edge, std::nextafter(theta_edge, 0.0), std::nextafter(theta_edge, 2.0)})
    in.emplace_back(0x1p900, t);
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> log10_a(-12.0, 12.0);
  std::uniform_real_distribution<double> theta(1e-6, 1.0);
  for (int i = 0; i < 4000; ++i) in.emplace_back(std::pow(10.0, log10_a(rng)), theta(rng));
  return in;
}

template <typename P>
class FastPowerLanes : public ::testing::Test {};
TYPED_TEST_SUITE(FastPowerLanes, lane_test::LaneCounts);

TYPED_TEST(FastPowerLanes, EveryLaneHasTheScalarBits) {
  constexpr int K = TypeParam::value;
  const std::vector<std::pair<double, double>> inputs = Inputs();
  std::mt19937_64 rng(K);
  std::uniform_int_distribution<std::size_t> pick(0, inputs.size() - 1);
  std::bernoulli_distribution edge(0.1);
  for (InstructionSet isa : lane_test::SupportedInstructionSets()) {
    int mixed_vectors = 0;
    const std::size_t vectors = inputs.size() / K + 2000 / K;
    for (std::size_t t = 0; t < vectors; ++t) {
      double a[K], theta[K];
      int slow = 0;
      for (int i = 0; i < K; ++i) {
        const std::size_t in_order = t * K + static_cast<std::size_t>(i);
        // After the inputs in order, random ones with an edge case now and then.
        const std::size_t j = in_order < inputs.size() ? in_order
                              : edge(rng)              ? pick(rng) % kEdgeCases
                                                       : pick(rng);
        a[i] = inputs[j].first;
        theta[i] = inputs[j].second;
        slow += !(a[i] > 0x1p-1000 && a[i] < 0x1p1000 && theta[i] > 0 && theta[i] < 1);
      }
      mixed_vectors += slow > 0 && slow < K;
      Lanes<K> got;
      RunForInstructionSet(
          isa, [&] { got = FastPower(lane_test::LanesOf<K>(a), lane_test::LanesOf<K>(theta)); });
      for (int i = 0; i < K; ++i) {
        EXPECT_TRUE(SameBits(got[i], adrc_runtime::FastPower(a[i], theta[i])))
            << InstructionSetName(isa) << ", lane " << i << ", a = " << a[i]
            << ", θ = " << theta[i];
      }
      if (::testing::Test::HasFailure()) return;
    }
    EXPECT_GT(mixed_vectors, 20) << InstructionSetName(isa);  // fallback lanes beside fast ones
  }
}

}  // namespace
}  // namespace adrc
