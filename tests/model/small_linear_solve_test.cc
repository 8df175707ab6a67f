// The 4×4 SPD solve of src/model/small_linear_solve.h (SolveSpd4: the plant's RK4, the
// controllers' feedback linearization, the identification model): it solves A x = b to the
// condition number's bound on random SPD matrices from well to badly conditioned, with a
// residual at rounding, reads only the lower triangle, and gives NaN for a matrix that is not
// positive definite.
#include "src/model/small_linear_solve.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <random>

namespace adrc {
namespace {

// B Bᵀ + ε I with B random: condition numbers from about 10 to 1e8 as ε shrinks.
Eigen::Matrix4d RandomSpd(std::mt19937_64& rng, double epsilon) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Matrix4d B;
  for (int i = 0; i < 16; ++i) B.data()[i] = u(rng);
  return B * B.transpose() + epsilon * Eigen::Matrix4d::Identity();
}

double Condition(const Eigen::Matrix4d& A) {
  const Eigen::Vector4d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(A).eigenvalues();
  return ev.maxCoeff() / ev.minCoeff();
}

TEST(SmallLinearSolve, MatchesEigensCholeskyToTheConditionNumbersBoundWithAResidualAtRounding) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  const double eps = std::numeric_limits<double>::epsilon();
  for (double epsilon : {1.0, 1e-2, 1e-4, 1e-6}) {
    for (int trial = 0; trial < 200; ++trial) {
      const Eigen::Matrix4d A = RandomSpd(rng, epsilon);
      const Eigen::Vector4d b(u(rng), u(rng), u(rng), u(rng));
      const Eigen::Vector4d reference = A.llt().solve(b);
      const Eigen::Vector4d x = SolveSpd4<double>(A, b);
      ASSERT_LE((x - reference).norm(), 16.0 * eps * Condition(A) * reference.norm())
          << "epsilon " << epsilon << " trial " << trial;
      ASSERT_LE((A * x - b).norm(), 64.0 * eps * (A.norm() * x.norm() + b.norm()))
          << "epsilon " << epsilon << " trial " << trial;
    }
  }
}

TEST(SmallLinearSolve, OnlyTheLowerTriangleIsRead) {
  std::mt19937_64 rng(3);
  const Eigen::Matrix4d A = RandomSpd(rng, 0.5);
  Eigen::Matrix4d garbage_above = A;
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) garbage_above(i, j) = 1e300;
  }
  const Eigen::Vector4d b(1.0, -2.0, 3.0, -4.0);
  EXPECT_EQ(SolveSpd4<double>(garbage_above, b), SolveSpd4<double>(A, b));
}

TEST(SmallLinearSolve, AMatrixThatIsNotPositiveDefiniteGivesNaN) {
  Eigen::Matrix4d A = Eigen::Matrix4d::Identity();
  A(2, 2) = -1.0;
  const Eigen::Vector4d b(1.0, 1.0, 1.0, 1.0);
  EXPECT_TRUE(SolveSpd4<double>(A, b).array().isNaN().any());
}

}  // namespace
}  // namespace adrc
