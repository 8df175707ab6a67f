// FastSinCos on Lanes<K> (src/model/fast_sincos_lanes.h) gives every lane the bits of the scalar
// adrc_runtime::FastSinCos, sine and cosine, for K = 2, 4, 8 on every instruction set this CPU
// has: random angles up to 1e5 rad of both signs (every quadrant), ±0, the rounding ties
// x·2/π = n + 1/2, subnormals, and the fallback lanes (|x| ≥ 1e5, ±inf, NaN; std::sin/std::cos)
// mixed with fast lanes in the same vector.
#include "src/model/fast_sincos_lanes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "adrc_runtime/fast_sincos.h"
#include "src/model/instruction_set.h"
#include "tests/model/lane_test_util.h"

namespace adrc {
namespace {

using lane_test::SameBits;

std::vector<double> Angles() {
  constexpr double kHalfPi = 1.57079632679489661923;
  std::vector<double> x = {0.0,
                           -0.0,
                           std::numeric_limits<double>::denorm_min(),
                           -std::numeric_limits<double>::min(),
                           1e-300,
                           kHalfPi,
                           -kHalfPi,
                           2 * kHalfPi,
                           0.5 * kHalfPi,  // x·2/π ≈ 1/2: the round-to-nearest tie region
                           -2.5 * kHalfPi,
                           99999.99999999999,
                           -99999.99999999999,
                           1e5,
                           -1e5,
                           std::nextafter(1e5, 0.0),
                           std::nextafter(-1e5, 0.0),
                           1e7,
                           -3e12,
                           1e300,
                           std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN(),
                           -std::numeric_limits<double>::quiet_NaN()};
  for (int n = -9; n <= 9; ++n) {  // y = x·2/π near n + 1/2, on either side of the tie
    const double tie = (n + 0.5) * kHalfPi;
    x.push_back(tie);
    x.push_back(std::nextafter(tie, 1e9));
    x.push_back(std::nextafter(tie, -1e9));
  }
  std::mt19937_64 rng(5);
  for (double range : {0.8, 4.0, 100.0, 9e4, 1.2e5}) {
    std::uniform_real_distribution<double> u(-range, range);
    for (int i = 0; i < 1000; ++i) x.push_back(u(rng));
  }
  return x;
}

template <typename P>
class FastSinCosLanes : public ::testing::Test {};
TYPED_TEST_SUITE(FastSinCosLanes, lane_test::LaneCounts);

TYPED_TEST(FastSinCosLanes, EveryLaneHasTheScalarBits) {
  constexpr int K = TypeParam::value;
  const std::vector<double> angles = Angles();
  std::mt19937_64 rng(K);
  std::uniform_int_distribution<std::size_t> pick(0, angles.size() - 1);
  for (InstructionSet isa : lane_test::SupportedInstructionSets()) {
    int fallback_lanes = 0, mixed_vectors = 0;
    // Every angle once in lane order (so each one visits each lane position across K), then
    // random draws.
    const std::size_t vectors = angles.size() / K + 2000 / K;
    for (std::size_t t = 0; t < vectors; ++t) {
      double x[K];
      int slow = 0;
      for (int i = 0; i < K; ++i) {
        const std::size_t in_order = t * K + static_cast<std::size_t>(i);
        x[i] = in_order < angles.size() ? angles[in_order] : angles[pick(rng)];
        slow += !(std::abs(x[i]) < 1e5);
      }
      fallback_lanes += slow;
      mixed_vectors += slow > 0 && slow < K;
      const Lanes<K> lx = lane_test::LanesOf<K>(x);
      Lanes<K> s, c;
      RunForInstructionSet(isa, [&] { FastSinCos(lx, &s, &c); });
      for (int i = 0; i < K; ++i) {
        double want_s, want_c;
        adrc_runtime::FastSinCos(x[i], &want_s, &want_c);
        EXPECT_TRUE(SameBits(s[i], want_s))
            << "sin, " << InstructionSetName(isa) << ", lane " << i << ", x = " << x[i];
        EXPECT_TRUE(SameBits(c[i], want_c))
            << "cos, " << InstructionSetName(isa) << ", lane " << i << ", x = " << x[i];
      }
      if (::testing::Test::HasFailure()) return;
    }
    EXPECT_GT(fallback_lanes, 100) << InstructionSetName(isa);  // the test covers the fallback
    EXPECT_GT(mixed_vectors, 20) << InstructionSetName(isa);
  }
}

}  // namespace
}  // namespace adrc
