#pragma once
// The covariance of the identified parameters in parameter units (identifier.h, step 5):
//
//   Cov(θ_a, θ_b) = σ̂² · s_a · s_b · C_ab,    corr_ab = Cov_ab / √(Cov_aa Cov_bb)
//
// with C = (JᵀJ)⁺ the unscaled covariance of the whitened problem in scaled units x = θ / s
// (ceres::Covariance, ceres_support.h), σ̂² the residual variance factor and s_j the scales.
// A zero variance gives correlation 1 on the diagonal and 0 off it.

#include <Eigen/Core>
#include <vector>

namespace adrc {

struct ParameterCovariance {
  Eigen::MatrixXd unscaled;     ///< C = (JᵀJ)⁺, scaled units, before σ̂² (NaN if it failed)
  Eigen::MatrixXd covariance;   ///< parameter units
  Eigen::MatrixXd correlation;  ///< of `covariance`
};

/// Cov and corr from the unscaled covariance, σ̂² and the scales s (size = rows of unscaled).
ParameterCovariance ScaleCovariance(const Eigen::MatrixXd& unscaled, double sigma2,
                                    const std::vector<double>& scale);

/// corr_ab = Cov_ab / √(Cov_aa Cov_bb) (1 / 0 where the product is not > 0).
Eigen::MatrixXd CorrelationMatrix(const Eigen::MatrixXd& covariance);

}  // namespace adrc
