#pragma once
// Identifiability of the requested parameters from the data, decided on the problem itself
// (docs/identification.md §4): nothing about the model's structure is hard-coded.
//
// Input: the whitened residual Jacobian J (rows: residuals divided by their coordinate's
// residual standard deviation; columns: parameters in scaled units x_j = θ_j / s_j, s_j the
// parameter's scale), and the residual variance factor σ̂² (≈ 1 after whitening).
//
//  1. Columns with ‖J_j‖ ≤ ε_zero · max ‖J‖ have no effect on the residuals ("not excited").
//  2. Column-pivoted Householder QR, J Π = Q R: the pivot order puts the most influential
//     parameters first; the numerical rank r is the number of |R_ii| > ε_rank |R_11|. The
//     first r pivots form the base set B, the others the dependent set D.
//  3. Practical identifiability: with D fixed, Cov(x_B) = σ̂² (J_Bᵀ J_B)⁻¹; while the largest
//     standard deviation exceeds `max_scaled_std` (in units of the parameter's scale, e.g. 0.5
//     = 50 %), that parameter moves to D and B is re-factored.
//  4. The dependent columns are expressed in the base ones by least squares,
//     J_D ≈ J_B β. Fixing x_D at its prior value, the base estimate converges to
//       x̂_i = x_i + Σ_j β_ij (x_j − x_j,prior),
//     i.e. what the data determine is the combination x_i + Σ_j β_ij x_j — in parameter units
//     θ_i + Σ_j β_ij (s_i / s_j) θ_j (e.g. "m0 + m1": only the sum acts on the robot).
//  3b. Errors in variables: given N, the part of J due to the measurement noise in the data
//     (estimated by rebuilding J from the log with fresh noise of the estimated level added,
//     N = J' − J), a direction u of the parameters is dominated by noise when the fraction
//     λ(u) = ‖N u‖² / ‖J u‖² exceeds `max_noise_fraction`: its regressor is mostly noise, and
//     because the same noise is in the residual, least squares shrinks that direction towards
//     zero by ≈ λ while reporting a small standard deviation (a garbage estimate that looks
//     good). Columns with λ(e_j) above the limit go to D first; then, while the largest
//     generalized eigenvalue of (N_BᵀN_B, J_BᵀJ_B) exceeds it, the base parameter contributing
//     most to its eigenvector goes to D.
//  5. Condition numbers of the column-equilibrated Jacobian (each column scaled to unit norm,
//     which is within √p of the optimal diagonal scaling): of all requested parameters (∞ if
//     rank deficient) and of the base set.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace adrc {

enum class DependenceKind {
  kNotExcited,         ///< the column is (numerically) zero
  kLinearlyDependent,  ///< beyond the numerical rank of J
  kPoorlyExcited,      ///< standard deviation above the threshold
  kNoiseDominated,     ///< regressor dominated by measurement noise (errors in variables)
};

struct IdentifiabilityOptions {
  double zero_column_tolerance = 1e-10;  ///< ε_zero, relative to the largest column norm
  double rank_tolerance = 1e-8;          ///< ε_rank, relative to |R_11|
  double max_scaled_std = 0.5;           ///< threshold of step 3 (units of the parameter scale)
  double max_noise_fraction = 0.05;      ///< threshold of step 3b
};

struct IdentifiabilityAnalysis {
  std::vector<int> base;                     ///< columns of J, in column order
  std::vector<int> dependent;                ///< columns of J, in column order
  std::vector<DependenceKind> dependence;    ///< per dependent column
  std::vector<double> dependent_scaled_std;  ///< std it would have in B (∞ if not excited)
  Eigen::MatrixXd beta;                      ///< |B| × |D|, scaled units: J_D ≈ J_B β
  int numerical_rank = 0;
  double condition_all = 0.0;           ///< κ of all columns, equilibrated (∞ if rank deficient)
  double condition_base = 0.0;          ///< κ of the base columns, equilibrated
  std::vector<double> singular_values;  ///< of the equilibrated J (all columns), descending
  /// λ(e_j) per column of J (0 without a noise Jacobian): the errors-in-variables attenuation
  /// of parameter j's estimate towards zero if it were identified alone.
  std::vector<double> noise_fraction;
};

/// `noise_jacobian` (same shape as `jacobian`, may be null) is N of step 3b.
IdentifiabilityAnalysis AnalyzeIdentifiability(const Eigen::MatrixXd& jacobian, double sigma2,
                                               const IdentifiabilityOptions& options,
                                               const Eigen::MatrixXd* noise_jacobian = nullptr);

/// Condition number σ_max/σ_min of J with unit-norm columns (∞ when σ_min = 0); zero columns
/// make it ∞.
double EquilibratedConditionNumber(const Eigen::MatrixXd& jacobian,
                                   std::vector<double>* singular_values = nullptr);

}  // namespace adrc
