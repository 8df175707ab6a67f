#pragma once
// The stages of the equation-error method (identifier.h, steps 1–5), each a free function on
// plain data:
//   ScaleParameters            s_j and the lower bounds of x_j = θ_j / s_j;
//   SolveEquationErrorPass1    every requested parameter free, coordinate i divided by the RMS
//                              of τ̄_i; the residual standard deviations σ_i and the whitened,
//                              scaled Jacobian J at the solution;
//   NoiseJacobian              N = J' − J from a copy of the log with fresh measurement noise
//                              (errors in variables, identifiability.h step 3b);
//   SolveEquationErrorPass2    only the base set free, whitened by σ_i, robust loss; σ̂² and the
//                              covariance (covariance.h);
//   EquationFit                the per-coordinate statistics of the residuals of an estimate.
// Includes Ceres (through equation_problem.h): include only from .cc files.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <vector>

#include "optim/identification/covariance.h"
#include "optim/identification/differentiator.h"
#include "optim/identification/equation_problem.h"
#include "optim/identification/identification_log.h"
#include "optim/identification/identification_options.h"
#include "optim/identification/identification_result.h"

namespace adrc {

/// The requested parameters in scaled units x_j = θ_j / s_j.
struct ParameterScaling {
  std::vector<int> indices;   ///< parameter indices (kIdentificationParameterNames)
  std::vector<double> scale;  ///< s_j: |prior|, or for friction (prior 0) the mean diagonal
                              ///< inertia of the coordinate × 1 s⁻¹ (viscous) or 1 s⁻² (Coulomb)
  std::vector<double> lower;  ///< lower bound of x_j: 1e-6 for positive parameters, else 0
};

ParameterScaling ScaleParameters(const EquationData& data,
                                 const IdentifiedParameters<double>& prior,
                                 const std::vector<int>& requested);

/// Pass 1: every requested parameter free, unwhitened, no robust loss, from the prior.
struct EquationErrorPass1 {
  identification_internal::EquationContext context;  ///< weights: 1 / RMS of the measurement
  identification_internal::Regressor regressor;      ///< unweighted, all requested parameters
  std::vector<double> x;                             ///< solution, scaled units
  std::array<double, 7> sigma{};  ///< σ_i: residual std per coordinate (whitens pass 2)
  Eigen::MatrixXd jacobian;       ///< whitened (rows / σ_i), scaled Jacobian at x
  double sigma2 = 1.0;            ///< residual variance factor for the identifiability analysis
  CeresRunSummary summary;
};

/// `data` must outlive the result (its context points to it).
EquationErrorPass1 SolveEquationErrorPass1(const EquationData& data,
                                           const IdentifiedParameters<double>& prior,
                                           const ParameterScaling& scaling, bool kinematics,
                                           const IdentificationOptions& options);

/// The noise part N of the whitened Jacobian of pass 1 (same shape), from the equations of a
/// copy of `log` with fresh noise of the estimated level `equations.noise_std` on φ, θ1, θ2 and
/// v; empty when the noisy copy gives a different number of equations.
Eigen::MatrixXd NoiseJacobian(const IdentificationLog& log, const EquationSampleSet& equations,
                              const EquationErrorPass1& pass1, const ParameterScaling& scaling,
                              const IdentificationOptions& options);

/// Pass 2: the base columns `base` (positions in scaling.indices) free, the others at the
/// prior, residuals whitened by pass1.sigma, robust loss options.loss.
struct EquationErrorPass2 {
  IdentifiedParameters<double> estimate;
  std::vector<double> x;                  ///< solution of the base parameters, scaled units
  std::vector<double> lower;              ///< their lower bounds
  double residual_variance_factor = 1.0;  ///< σ̂² with the robust weights ρ'(s_k)
  std::size_t num_downweighted = 0;       ///< equations with ρ' < 0.5
  ParameterCovariance covariance;         ///< over `base`
  bool covariance_computed = false;       ///< false: ceres::Covariance failed (NaN)
  CeresRunSummary summary;
};

EquationErrorPass2 SolveEquationErrorPass2(const EquationData& data,
                                           const IdentifiedParameters<double>& prior,
                                           const ParameterScaling& scaling,
                                           const EquationErrorPass1& pass1,
                                           const std::vector<int>& base,
                                           const IdentificationOptions& options);

/// Residual statistics per coordinate (τ_l, τ_r, τ_1, τ_2, and ẋ_c, ẏ_c, φ̇ with `kinematics`)
/// of `estimate` on every equation; the model torque of each equation in `predicted_torque`.
std::vector<CoordinateFit> EquationFit(const EquationData& data,
                                       const IdentifiedParameters<double>& estimate,
                                       bool kinematics, const std::array<double, 7>& whitening_std,
                                       std::vector<Vec4<double>>* predicted_torque);

/// Equation-error residuals (unwhitened, 4 per equation) of `params` on `data`.
std::vector<Vec4<double>> EquationErrorResiduals(const EquationData& data,
                                                 const IdentifiedParameters<double>& params);

}  // namespace adrc
