// SmallestRootOfCharacteristicQuartic on Lanes<K> (src/control/characteristic_quartic_lanes.h)
// gives every lane the bits of adrc_runtime::SmallestRootOfCharacteristicQuartic on that lane's
// coefficients, for K = 2, 4, 8 on every instruction set this CPU has, with lanes that stop at
// different iterations side by side: real-rooted quartics whose roots span many magnitudes
// (smallest root from 1e-14 to 1e3, double and quadruple roots), the singular cases e3 ≤ 0 and
// e4 ≤ 0 (root 0, −0.0 included), NaN and ±inf coefficients, and random coefficients of any sign
// (complex roots: Laguerre's steps stop being positive or the 20 iterations run out).
#include "src/control/characteristic_quartic_lanes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "adrc_runtime/characteristic_quartic.h"
#include "src/model/instruction_set.h"
#include "tests/model/lane_test_util.h"

namespace adrc {
namespace {

using Coefficients = std::array<double, 4>;  // e1, e2, e3, e4

// λ⁴ − e1 λ³ + e2 λ² − e3 λ + e4 = Π (λ − r_i): the elementary symmetric polynomials of r.
Coefficients FromRoots(const std::array<double, 4>& r) {
  return {r[0] + r[1] + r[2] + r[3],
          r[0] * r[1] + r[0] * r[2] + r[0] * r[3] + r[1] * r[2] + r[1] * r[3] + r[2] * r[3],
          r[0] * r[1] * r[2] + r[0] * r[1] * r[3] + r[0] * r[2] * r[3] + r[1] * r[2] * r[3],
          r[0] * r[1] * r[2] * r[3]};
}

std::vector<Coefficients> Quartics() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<Coefficients> e = {{1.0, 1.0, 0.0, 1.0},
                                 {1.0, 1.0, -1.0, 1.0},
                                 {1.0, 1.0, 1.0, 0.0},
                                 {1.0, 1.0, 1.0, -0.0},
                                 {4.0, 6.0, 4.0, -1e-30},
                                 {nan, 1.0, 1.0, 1.0},
                                 {1.0, nan, 1.0, 1.0},
                                 {1.0, 1.0, nan, 1.0},
                                 {1.0, 1.0, 1.0, nan},
                                 {inf, 1.0, 1.0, 1.0},
                                 {1.0, 1.0, inf, 1.0},
                                 {1.0, 1.0, 1.0, inf},
                                 FromRoots({1.0, 1.0, 1.0, 1.0}),
                                 FromRoots({2.0, 2.0, 5.0, 7.0}),
                                 FromRoots({1e-7, 1.0, 1.0, 3.0})};
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> decade(-14.0, 3.0);
  for (int i = 0; i < 1500; ++i) {
    std::array<double, 4> r;
    r[0] = std::pow(10.0, decade(rng));
    for (int k = 1; k < 4; ++k) r[k] = r[0] + std::pow(10.0, decade(rng) + 11.0 * unit(rng));
    std::shuffle(r.begin(), r.end(), rng);
    e.push_back(FromRoots(r));
  }
  std::uniform_real_distribution<double> any(-10.0, 10.0);
  for (int i = 0; i < 300; ++i) e.push_back({any(rng), any(rng), any(rng), any(rng)});
  return e;
}

template <typename P>
class CharacteristicQuarticLanes : public ::testing::Test {};
TYPED_TEST_SUITE(CharacteristicQuarticLanes, lane_test::LaneCounts);

TYPED_TEST(CharacteristicQuarticLanes, EveryLaneHasTheScalarBits) {
  constexpr int K = TypeParam::value;
  const std::vector<Coefficients> quartics = Quartics();
  std::mt19937_64 rng(K);
  std::uniform_int_distribution<std::size_t> pick(0, quartics.size() - 1);
  for (InstructionSet isa : lane_test::SupportedInstructionSets()) {
    int positive = 0, zero = 0;
    const std::size_t vectors = quartics.size() / K + 1000 / K;
    for (std::size_t t = 0; t < vectors; ++t) {
      double e[4][K];
      Coefficients lane_e[K];
      for (int i = 0; i < K; ++i) {
        const std::size_t in_order = t * K + static_cast<std::size_t>(i);
        lane_e[i] = quartics[in_order < quartics.size() ? in_order : pick(rng)];
        for (int k = 0; k < 4; ++k) e[k][i] = lane_e[i][static_cast<std::size_t>(k)];
      }
      const Lanes<K> e1 = lane_test::LanesOf<K>(e[0]), e2 = lane_test::LanesOf<K>(e[1]),
                     e3 = lane_test::LanesOf<K>(e[2]), e4 = lane_test::LanesOf<K>(e[3]);
      Lanes<K> root;
      RunForInstructionSet(isa,
                           [&] { root = SmallestRootOfCharacteristicQuartic(e1, e2, e3, e4); });
      for (int i = 0; i < K; ++i) {
        const Coefficients& c = lane_e[i];
        const double want =
            adrc_runtime::SmallestRootOfCharacteristicQuartic(c[0], c[1], c[2], c[3]);
        positive += want > 0.0;
        zero += want == 0.0;
        EXPECT_TRUE(lane_test::SameBits(root[i], want))
            << InstructionSetName(isa) << ", lane " << i << ", e = " << c[0] << ", " << c[1] << ", "
            << c[2] << ", " << c[3];
      }
      if (::testing::Test::HasFailure()) return;
    }
    // The inputs reach each kind of result.
    EXPECT_GT(positive, 1000) << InstructionSetName(isa);
    EXPECT_GT(zero, 10) << InstructionSetName(isa);
  }
}

// The roots found are the smallest roots (so the bit-for-bit test above is on meaningful
// results): within 1e-9 relative of the smallest of four well-separated roots.
TEST(CharacteristicQuarticLanes, FindsTheSmallestRoot) {
  const Coefficients e = FromRoots({0.25, 1.5, 4.0, 9.0});
  double e1[2] = {e[0], e[0]}, e2[2] = {e[1], e[1]}, e3[2] = {e[2], e[2]}, e4[2] = {e[3], 0.0};
  const Lanes<2> root =
      SmallestRootOfCharacteristicQuartic(lane_test::LanesOf<2>(e1), lane_test::LanesOf<2>(e2),
                                          lane_test::LanesOf<2>(e3), lane_test::LanesOf<2>(e4));
  EXPECT_NEAR(root[0], 0.25, 0.25e-9);
  EXPECT_EQ(root[1], 0.0);
}

}  // namespace
}  // namespace adrc
