// Lanes<K> (src/model/simd_lanes.h) is the scalar double lane by lane, to the bit, for K = 2, 4,
// 8 on every instruction set this CPU has: + − × ÷ (and the compound forms), unary −, sqrt, abs,
// copysign, max, min (NaN and ±0 as std::max / std::min treat them: (a < b) ? b : a), the
// comparisons and IsFinite (as std::isfinite), Select, Map, the broadcast constructor; the masks'
// Any, All, !, &, |. Operands: every pair of ±0, ±inf, NaNs of both signs, subnormals, ±DBL_MAX,
// ..., and random pairs. One allowance: when both operands of + − × ÷ are NaN, which NaN comes out
// depends on the operand order the compiler picks (x86 returns the first), so the result need only
// be NaN.
#include "src/model/simd_lanes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <tuple>
#include <utility>
#include <vector>

#include "src/model/instruction_set.h"
#include "tests/model/lane_test_util.h"

namespace adrc {
namespace {

using lane_test::SameBits;

double FromBits(std::uint64_t b) { return std::bit_cast<double>(b); }

// Special values: ±0, ±1, ±inf, NaNs of both signs and two payloads, subnormals, ±DBL_MAX, ...
std::vector<double> SpecialOperands() {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  return {0.0,
          -0.0,
          1.0,
          -1.0,
          0.5,
          3.0,
          kInf,
          -kInf,
          std::numeric_limits<double>::quiet_NaN(),
          -std::numeric_limits<double>::quiet_NaN(),
          FromBits(0x7ff8000000000123ULL),
          FromBits(0xfff80000000abcdeULL),
          std::numeric_limits<double>::denorm_min(),
          -std::numeric_limits<double>::denorm_min(),
          std::numeric_limits<double>::min(),
          std::numeric_limits<double>::max(),
          -std::numeric_limits<double>::max(),
          1e-300,
          -2.5e300};
}

// Every pair of special operands, then random pairs of every magnitude and sign (some equal), in
// a random order so that each pair lands in any lane.
std::vector<std::pair<double, double>> OperandPairs() {
  const std::vector<double> special = SpecialOperands();
  std::vector<std::pair<double, double>> pairs;
  for (double a : special)
    for (double b : special) pairs.emplace_back(a, b);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-60, 60);
  for (int i = 0; i < 1000; ++i) {
    const double a = std::ldexp(mantissa(rng), exponent(rng));
    pairs.emplace_back(a, i % 10 == 0 ? a : std::ldexp(mantissa(rng), exponent(rng)));
  }
  std::shuffle(pairs.begin(), pairs.end(), rng);
  return pairs;
}

template <int K>
struct Results {
  Lanes<K> sum, difference, product, quotient, negated, compound;
  Lanes<K> root, magnitude, signed_a, maximum, minimum, selected, mapped, broadcast;
  Mask<K> less, less_equal, greater, greater_equal, equal, finite;
};

template <int K>
Results<K> Evaluate(const Lanes<K>& a, const Lanes<K>& b, double scalar) {
  Results<K> r;
  r.sum = a + b;
  r.difference = a - b;
  r.product = a * b;
  r.quotient = a / b;
  r.negated = -a;
  r.compound = a;
  r.compound += b;
  r.compound *= b;
  r.compound -= a;
  r.compound /= b;
  r.root = sqrt(a);
  r.magnitude = abs(a);
  r.signed_a = copysign(a, b);
  r.maximum = max(a, b);
  r.minimum = min(a, b);
  r.less = a < b;
  r.less_equal = a <= b;
  r.greater = a > b;
  r.greater_equal = a >= b;
  r.equal = a == b;
  r.finite = IsFinite(a);
  r.selected = Select(r.less, a, b);
  r.mapped = Map(a, [](double x) { return std::exp(x); });
  r.broadcast = Lanes<K>(scalar);
  return r;
}

// Bits, or NaN from two NaN operands (see the header comment).
::testing::AssertionResult SameArithmetic(double got, double want, double a, double b) {
  if (std::isnan(a) && std::isnan(b) && std::isnan(got) && std::isnan(want)) {
    return ::testing::AssertionSuccess();
  }
  return SameBits(got, want);
}

double Compound(double a, double b) {
  double c = a;
  c += b;
  c *= b;
  c -= a;
  c /= b;
  return c;
}

template <typename P>
class SimdLanes : public ::testing::Test {};
TYPED_TEST_SUITE(SimdLanes, lane_test::LaneCounts);

TYPED_TEST(SimdLanes, EveryOperationHasTheScalarBitsInEveryLane) {
  constexpr int K = TypeParam::value;
  const std::vector<std::pair<double, double>> pairs = OperandPairs();
  for (InstructionSet isa : lane_test::SupportedInstructionSets()) {
    for (std::size_t first = 0; first + K <= pairs.size(); first += K) {
      double a[K], b[K];
      for (int i = 0; i < K; ++i) std::tie(a[i], b[i]) = pairs[first + static_cast<std::size_t>(i)];
      const double scalar = pairs[first].second;
      const Lanes<K> la = lane_test::LanesOf<K>(a), lb = lane_test::LanesOf<K>(b);
      Results<K> r;
      RunForInstructionSet(isa, [&] { r = Evaluate(la, lb, scalar); });
      for (int i = 0; i < K; ++i) {
        const double x = a[i], y = b[i];
        SCOPED_TRACE(::testing::Message()
                     << InstructionSetName(isa) << ", lane " << i
                     << ", a = " << lane_test::Describe(x) << ", b = " << lane_test::Describe(y));
        EXPECT_TRUE(SameArithmetic(r.sum[i], x + y, x, y)) << "+";
        EXPECT_TRUE(SameArithmetic(r.difference[i], x - y, x, y)) << "-";
        EXPECT_TRUE(SameArithmetic(r.product[i], x * y, x, y)) << "*";
        EXPECT_TRUE(SameArithmetic(r.quotient[i], x / y, x, y)) << "/";
        EXPECT_TRUE(SameArithmetic(r.compound[i], Compound(x, y), x, y)) << "compound";
        EXPECT_TRUE(SameBits(r.negated[i], -x)) << "unary -";
        EXPECT_TRUE(SameBits(r.root[i], std::sqrt(x))) << "sqrt";
        EXPECT_TRUE(SameBits(r.magnitude[i], std::abs(x))) << "abs";
        EXPECT_TRUE(SameBits(r.signed_a[i], std::copysign(x, y))) << "copysign";
        EXPECT_TRUE(SameBits(r.maximum[i], std::max(x, y))) << "max";
        EXPECT_TRUE(SameBits(r.minimum[i], std::min(x, y))) << "min";
        EXPECT_TRUE(SameBits(r.selected[i], x < y ? x : y)) << "Select";
        EXPECT_TRUE(SameBits(r.mapped[i], std::exp(x))) << "Map";
        EXPECT_TRUE(SameBits(r.broadcast[i], scalar)) << "broadcast";
        EXPECT_EQ(r.less[i], x < y);
        EXPECT_EQ(r.less_equal[i], x <= y);
        EXPECT_EQ(r.greater[i], x > y);
        EXPECT_EQ(r.greater_equal[i], x >= y);
        EXPECT_EQ(r.equal[i], x == y);
        EXPECT_EQ(r.finite[i], std::isfinite(x));
      }
      if (::testing::Test::HasFailure()) return;
    }
  }
}

// The cases the std functions are specified on, spelled out.
TYPED_TEST(SimdLanes, SignedZerosNansAndInfinitiesAsTheStdFunctions) {
  constexpr int K = TypeParam::value;
  using L = Lanes<K>;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(SameBits(abs(L(-0.0))[K - 1], 0.0));
  EXPECT_TRUE(SameBits(abs(L(-nan))[0], nan));
  EXPECT_TRUE(SameBits(copysign(L(2.0), L(-0.0))[K - 1], -2.0));
  EXPECT_TRUE(SameBits(copysign(L(-0.0), L(0.0))[0], 0.0));
  EXPECT_TRUE(SameBits(copysign(L(0.0), L(-nan))[0], -0.0));
  EXPECT_TRUE(SameBits(max(L(0.0), L(-0.0))[0], 0.0));   // std::max returns a when equal
  EXPECT_TRUE(SameBits(max(L(-0.0), L(0.0))[0], -0.0));  // ...whichever zero it is
  EXPECT_TRUE(SameBits(min(L(-0.0), L(0.0))[0], -0.0));
  EXPECT_TRUE(SameBits(min(L(0.0), L(-0.0))[0], 0.0));
  EXPECT_TRUE(std::isnan(max(L(nan), L(1.0))[0]));  // (nan < 1) is false: a
  EXPECT_TRUE(SameBits(max(L(1.0), L(nan))[0], 1.0));
  EXPECT_TRUE(std::isnan(min(L(nan), L(1.0))[0]));
  EXPECT_TRUE(SameBits(min(L(1.0), L(nan))[0], 1.0));
  EXPECT_TRUE(SameBits(max(L(0.0), L(-inf))[0], 0.0));
  EXPECT_FALSE(IsFinite(L(inf))[0]);
  EXPECT_FALSE(IsFinite(L(-inf))[0]);
  EXPECT_FALSE(IsFinite(L(nan))[0]);
  EXPECT_FALSE(IsFinite(L(-nan))[0]);
  EXPECT_TRUE(IsFinite(L(std::numeric_limits<double>::max()))[0]);
  EXPECT_TRUE(IsFinite(L(-std::numeric_limits<double>::denorm_min()))[0]);
  EXPECT_TRUE(std::isnan(sqrt(L(-1.0))[0]));
  EXPECT_TRUE(SameBits(sqrt(L(-0.0))[0], -0.0));
  EXPECT_TRUE(SameBits(L()[K - 1], 0.0));
}

TYPED_TEST(SimdLanes, MasksCombineLaneByLane) {
  constexpr int K = TypeParam::value;
  double a[K], b[K];
  for (int i = 0; i < K; ++i) a[i] = i, b[i] = (i % 3 == 0) ? i : -1.0;  // lanes 0, 3, 6 equal
  const Lanes<K> la = lane_test::LanesOf<K>(a), lb = lane_test::LanesOf<K>(b);
  const Mask<K> equal = la == lb, none = la < lb, every = la >= lb;
  EXPECT_TRUE(equal.Any());
  EXPECT_FALSE(equal.All());
  EXPECT_FALSE(none.Any());
  EXPECT_FALSE(none.All());
  EXPECT_TRUE(every.All());
  EXPECT_TRUE((!none).All());
  for (int i = 0; i < K; ++i) {
    EXPECT_EQ(equal[i], i % 3 == 0) << i;
    EXPECT_EQ((!equal)[i], i % 3 != 0) << i;
    EXPECT_EQ((equal & every)[i], i % 3 == 0) << i;
    EXPECT_EQ((equal | none)[i], i % 3 == 0) << i;
    EXPECT_EQ((equal & none)[i], false) << i;
  }
  Mask<K> one_lane = none;
  one_lane.bits[K - 1] = -1;
  EXPECT_TRUE(one_lane.Any());
  EXPECT_FALSE(one_lane.All());
}

TYPED_TEST(SimdLanes, GatherLanesTakesEachLaneFromItsOwnEntryOnEveryInstructionSet) {
  constexpr int K = TypeParam::value;
  Lanes<K> table[7];
  for (int e = 0; e < 7; ++e) {
    for (int l = 0; l < K; ++l) table[e].Set(l, 100.0 * e + l + 0.25);
  }
  table[3].Set(0, -0.0);
  table[5].Set(K - 1, std::numeric_limits<double>::quiet_NaN());
  int index[K];
  for (int l = 0; l < K; ++l) index[l] = (3 * l + 5) % 7;  // 5, 1, 4, 0, 3, 6, 2, 5
  index[0] = 3;
  index[K - 1] = 5;
  for (InstructionSet isa : lane_test::SupportedInstructionSets()) {
    Lanes<K> got;
    RunForInstructionSet(isa, [&] {
      got = GatherLanes<K>([&](int l) -> const Lanes<K>& { return table[index[l]]; });
    });
    for (int l = 0; l < K; ++l) {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(got[l]),
                std::bit_cast<std::uint64_t>(table[index[l]][l]))
          << InstructionSetName(isa) << " lane " << l;
    }
  }
}

}  // namespace
}  // namespace adrc
