// The written-out 4×4 products (src/model/small_products.h) have the bits of the Eigen 3.4
// expressions they replace, on double: MatVec4 = A*x, Gram4 = Aᵀ*A, MatMul4 = A*B,
// Trace4 = A.trace(), SumTimesTransposed4 = A.cwiseProduct(Bᵀ).sum(), Determinant4 =
// A.determinant(); over random matrices of
// mixed magnitudes (where another association would round differently), fully random ones and
// ones with the task Jacobian's zero lower-right 2×2 block. And on Lanes<K> (K = 2, 4, 8, every
// instruction set this CPU has) each lane has the bits of the double function on its matrices.
#include "src/model/small_products.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "src/model/instruction_set.h"
#include "tests/model/lane_test_util.h"

namespace adrc {
namespace {

using lane_test::SameBits;
using Matrix4 = Eigen::Matrix4d;
using Vector4 = Eigen::Vector4d;
template <int K>
using Mat4Lanes = Eigen::Matrix<Lanes<K>, 4, 4>;

// Coefficients m·2^e, m uniform in (−1, 1), e in [−spread, spread]; the lower-right 2×2 block
// zero if `jacobian_shape`.
Matrix4 RandomMatrix(std::mt19937_64& rng, int spread, bool jacobian_shape) {
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-spread, spread);
  Matrix4 a;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) a(i, j) = std::ldexp(mantissa(rng), exponent(rng));
  if (jacobian_shape) a.bottomRightCorner<2, 2>().setZero();
  return a;
}

Vector4 RandomVector(std::mt19937_64& rng, int spread) {
  return RandomMatrix(rng, spread, false).col(0);
}

struct Case {
  int spread;
  bool jacobian_shape;
};
constexpr Case kCases[] = {{0, false}, {0, true}, {8, false}, {8, true}, {30, false}};

// For failure messages only (formatting the matrices on every trial would dominate the time).
std::string Context(const Case& c, int trial, const Matrix4& a, const Matrix4& b) {
  std::ostringstream out;
  out.precision(17);
  out << ", spread " << c.spread << ", jacobian shape " << c.jacobian_shape << ", trial " << trial
      << "\nA =\n"
      << a << "\nB =\n"
      << b;
  return out.str();
}

TEST(SmallProducts, HaveTheBitsOfTheEigenExpressionsOnDouble) {
  std::mt19937_64 rng(17);
  for (const Case& c : kCases) {
    for (int trial = 0; trial < 2000; ++trial) {
      const Matrix4 a = RandomMatrix(rng, c.spread, c.jacobian_shape);
      const Matrix4 b = RandomMatrix(rng, c.spread, c.jacobian_shape);
      const Vector4 x = RandomVector(rng, c.spread);
      const Vector4 ax = a * x;
      const Matrix4 gram = a.transpose() * a;
      const Matrix4 ab = a * b;
      const double trace = a.trace();
      const double sum = (a.cwiseProduct(b.transpose())).sum();
      EXPECT_TRUE(SameBits(MatVec4(a, x), ax)) << "MatVec4" << Context(c, trial, a, b);
      EXPECT_TRUE(SameBits(Gram4(a), gram)) << "Gram4" << Context(c, trial, a, b);
      EXPECT_TRUE(SameBits(MatMul4(a, b), ab)) << "MatMul4" << Context(c, trial, a, b);
      EXPECT_TRUE(SameBits(Trace4(a), trace)) << "Trace4" << Context(c, trial, a, b);
      EXPECT_TRUE(SameBits(SumTimesTransposed4(a, b), sum))
          << "SumTimesTransposed4" << Context(c, trial, a, b);
      EXPECT_TRUE(SameBits(Determinant4(a), a.determinant()))
          << "Determinant4" << Context(c, trial, a, b);
      if (::testing::Test::HasFailure()) return;
    }
  }
}

// The other association would differ: the test above can tell them apart.
TEST(SmallProducts, TheInputsDistinguishAssociations) {
  std::mt19937_64 rng(17);
  int differ = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Matrix4 a = RandomMatrix(rng, 8, false);
    const Vector4 x = RandomVector(rng, 8);
    const double left = ((a(0, 0) * x[0] + a(0, 1) * x[1]) + a(0, 2) * x[2]) + a(0, 3) * x[3];
    const double pairs = (a(0, 0) * x[0] + a(0, 1) * x[1]) + (a(0, 2) * x[2] + a(0, 3) * x[3]);
    differ += left != pairs;
  }
  EXPECT_GT(differ, 200);
}

template <typename P>
class SmallProductsLanes : public ::testing::Test {};
TYPED_TEST_SUITE(SmallProductsLanes, lane_test::LaneCounts);

TYPED_TEST(SmallProductsLanes, EveryLaneHasTheBitsOfTheDoubleFunction) {
  constexpr int K = TypeParam::value;
  using L = Lanes<K>;
  std::mt19937_64 rng(K);
  for (InstructionSet isa : lane_test::SupportedInstructionSets()) {
    for (const Case& c : kCases) {
      for (int trial = 0; trial < 100; ++trial) {
        std::vector<Matrix4> a, b;
        std::vector<Vector4> x;
        for (int i = 0; i < K; ++i) {
          a.push_back(RandomMatrix(rng, c.spread, c.jacobian_shape));
          b.push_back(RandomMatrix(rng, c.spread, c.jacobian_shape));
          x.push_back(RandomVector(rng, c.spread));
        }
        const Mat4Lanes<K> la = lane_test::LanesOf<K>(a), lb = lane_test::LanesOf<K>(b);
        const Eigen::Matrix<L, 4, 1> lx = lane_test::LanesOf<K>(x);
        Eigen::Matrix<L, 4, 1> ax;
        Mat4Lanes<K> gram, ab;
        L trace, sum;
        RunForInstructionSet(isa, [&] {
          ax = MatVec4(la, lx);
          gram = Gram4(la);
          ab = MatMul4(la, lb);
          trace = Trace4(la);
          sum = SumTimesTransposed4(la, lb);
        });
        for (int i = 0; i < K; ++i) {
          const auto k = static_cast<std::size_t>(i);
          SCOPED_TRACE(::testing::Message()
                       << InstructionSetName(isa) << ", lane " << i << ", spread " << c.spread);
          EXPECT_TRUE(SameBits(lane_test::LaneOf(ax, i), MatVec4(a[k], x[k]))) << "MatVec4";
          EXPECT_TRUE(SameBits(lane_test::LaneOf(gram, i), Gram4(a[k]))) << "Gram4";
          EXPECT_TRUE(SameBits(lane_test::LaneOf(ab, i), MatMul4(a[k], b[k]))) << "MatMul4";
          EXPECT_TRUE(SameBits(trace[i], Trace4(a[k]))) << "Trace4";
          EXPECT_TRUE(SameBits(sum[i], SumTimesTransposed4(a[k], b[k]))) << "SumTimesTransposed4";
        }
        if (::testing::Test::HasFailure()) return;
      }
    }
  }
}

}  // namespace
}  // namespace adrc
