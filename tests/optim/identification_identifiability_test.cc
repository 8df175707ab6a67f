// The identifiability analysis (optim/identification/identifiability.h) on Jacobians whose
// structure is known: independent, linearly dependent, unexcited and poorly excited columns,
// the noise-dominated test and the equilibrated condition number.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "optim/identification/identifiability.h"

namespace adrc {
namespace {

// rows × cols with independent N(0, 1) entries times `norm` / √rows (column norms ≈ norm).
Eigen::MatrixXd RandomColumns(int rows, int cols, double norm, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::MatrixXd J(rows, cols);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) J(i, j) = n(rng) * norm / std::sqrt(double(rows));
  }
  return J;
}

TEST(Identifiability, WellExcitedIndependentColumnsAreAllIdentifiable) {
  const Eigen::MatrixXd J = RandomColumns(400, 4, 100.0, 1);
  const IdentifiabilityAnalysis a = AnalyzeIdentifiability(J, 1.0, IdentifiabilityOptions{});
  EXPECT_EQ(a.base, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_TRUE(a.dependent.empty());
  EXPECT_EQ(a.numerical_rank, 4);
  EXPECT_TRUE(std::isfinite(a.condition_all));
  EXPECT_DOUBLE_EQ(a.condition_all, a.condition_base);
}

TEST(Identifiability, ARankDeficientRegressorIsReportedAsNotIdentifiable) {
  Eigen::MatrixXd J = RandomColumns(400, 4, 100.0, 2);
  J.col(3) = 0.25 * J.col(0) + 0.25 * J.col(1);  // only a combination acts
  const IdentifiabilityAnalysis a = AnalyzeIdentifiability(J, 1.0, IdentifiabilityOptions{});
  EXPECT_EQ(a.numerical_rank, 3);
  ASSERT_EQ(a.dependent.size(), 1u);
  EXPECT_EQ(a.base.size(), 3u);
  EXPECT_EQ(a.dependence[0], DependenceKind::kLinearlyDependent);
  EXPECT_EQ(a.condition_all, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isfinite(a.condition_base));
  // J_D = J_B β: the dependent column is recovered from the base columns.
  Eigen::MatrixXd JB(J.rows(), 3);
  for (int b = 0; b < 3; ++b) JB.col(b) = J.col(a.base[static_cast<std::size_t>(b)]);
  EXPECT_LT((JB * a.beta.col(0) - J.col(a.dependent[0])).norm(), 1e-9 * J.col(3).norm());
}

TEST(Identifiability, AZeroColumnIsNotExcited) {
  Eigen::MatrixXd J = RandomColumns(300, 3, 100.0, 3);
  J.col(1).setZero();
  const IdentifiabilityAnalysis a = AnalyzeIdentifiability(J, 1.0, IdentifiabilityOptions{});
  EXPECT_EQ(a.base, (std::vector<int>{0, 2}));
  ASSERT_EQ(a.dependent, (std::vector<int>{1}));
  EXPECT_EQ(a.dependence[0], DependenceKind::kNotExcited);
}

TEST(Identifiability, AColumnWhoseStdExceedsTheLimitIsPoorlyExcited) {
  // Orthogonal columns of norms 100, 100, 1: with σ̂² = 1 the third one's std is 1 scale unit,
  // above the limit 0.5; the others' are 0.01.
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(30, 3);
  for (int i = 0; i < 10; ++i) {
    J(i, 0) = 100.0 / std::sqrt(10.0);
    J(10 + i, 1) = 100.0 / std::sqrt(10.0);
    J(20 + i, 2) = 1.0 / std::sqrt(10.0);
  }
  const IdentifiabilityAnalysis a = AnalyzeIdentifiability(J, 1.0, IdentifiabilityOptions{});
  EXPECT_EQ(a.base, (std::vector<int>{0, 1}));
  ASSERT_EQ(a.dependent, (std::vector<int>{2}));
  EXPECT_EQ(a.dependence[0], DependenceKind::kPoorlyExcited);
  EXPECT_NEAR(a.dependent_scaled_std[0], 1.0, 1e-9);
  // With a 100× smaller σ̂² the same column is identifiable.
  EXPECT_TRUE(AnalyzeIdentifiability(J, 1e-4, IdentifiabilityOptions{}).dependent.empty());
}

TEST(Identifiability, AColumnDominatedByNoiseIsHeldBack) {
  const Eigen::MatrixXd J = RandomColumns(400, 3, 100.0, 4);
  Eigen::MatrixXd N = Eigen::MatrixXd::Zero(J.rows(), J.cols());
  N.col(2) = 0.5 * RandomColumns(400, 1, 100.0, 5);  // λ(e_2) ≈ 0.25 > 0.05
  const IdentifiabilityAnalysis a = AnalyzeIdentifiability(J, 1.0, IdentifiabilityOptions{}, &N);
  ASSERT_EQ(a.dependent, (std::vector<int>{2}));
  EXPECT_EQ(a.dependence[0], DependenceKind::kNoiseDominated);
  EXPECT_GT(a.noise_fraction[2], 0.1);
  EXPECT_EQ(a.noise_fraction[0], 0.0);
}

TEST(Identifiability, EquilibratedConditionNumberIgnoresColumnScaling) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(4, 2);
  J(0, 0) = 1.0;
  J(1, 1) = 1e6;  // orthogonal: κ = 1 after scaling the columns to unit norm
  EXPECT_NEAR(EquilibratedConditionNumber(J), 1.0, 1e-12);
  J(0, 1) = 1e6;  // unit columns (1, 0) and (1, 1)/√2: Gram eigenvalues 1 ± 1/√2
  std::vector<double> sv;
  const double kappa = EquilibratedConditionNumber(J, &sv);
  ASSERT_EQ(sv.size(), 2u);
  EXPECT_NEAR(kappa, sv[0] / sv[1], 1e-12);
  EXPECT_NEAR(kappa, std::sqrt((1.0 + std::sqrt(0.5)) / (1.0 - std::sqrt(0.5))), 1e-9);
  J.col(1).setZero();
  EXPECT_EQ(EquilibratedConditionNumber(J), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace adrc
