#pragma once
// Feedback linearization with the controller's nominal model (paper eq. 8), written in the
// wheel/joint rates v rather than in X, which needs no J⁻¹ time derivative and no inverse of
// the constraint-projected task-space inertia:
//
//   Ẍ = J v̇ + J̇ v  ⇒  choose  v̇_d = J^#(u − J̇ v),   τ = Mr v̇_d + h      (⇒ Ẍ = u if J invertible)
//
// This equals eq. (8) τ = B̄⁻¹(M̄ u + C̄ Ẋ + Ḡ) wherever J is invertible (M̄ = J⁻ᵀ Mr J⁻¹, …).
// Singularity-robust inverse (damped least squares with variable damping, Nakamura 1986):
//   J^# = Jᵀ (J Jᵀ + λ² I)⁻¹,   λ² = λ_max² (1 − (σ_min/ε)²)  if σ_min < ε,  else 0,
// with σ_min the smallest singular value of J (exact: smallest root of the characteristic
// polynomial of JᵀJ, by Laguerre's method from 0, which converges monotonically).
//
// Torque limits: τ is clipped per actuator; the observer must then see what was applied, so
// the result also carries u_applied = J v̇_a + J̇ v with v̇_a = Mr⁻¹(τ_clipped − h) (v̇_a = v̇_d
// when nothing is clipped), the task acceleration the nominal model predicts for the torque
// actually sent. Near a singularity u_applied ≠ u as well, since J J^# ≠ I.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>

#include "src/control/controller_gains.h"
#include "src/control/linearization_point.h"
#include "src/model/mobile_manipulator.h"

namespace adrc {

/// Solves J x = b for the task Jacobian's block structure (J(2:3, 2:3) = 0) by two 2×2 solves.
Eigen::Vector4d SolveTaskJacobian(const Eigen::Matrix4d& J, const Eigen::Vector4d& b);

/// Smallest singular value of a 4×4 matrix (SmallestSingularValueOf, linearization_point.h).
double SmallestSingularValue(const Eigen::Matrix4d& J);

struct LinearizationResult {
  Eigen::Vector4d torque;     ///< after limits
  Eigen::Vector4d u_applied;  ///< task acceleration the nominal model predicts for `torque`
  bool saturated = false;
};

class FeedbackLinearization {
 public:
  FeedbackLinearization(const ModelParams& nominal, const FeedbackLinearizationOptions& options)
      : model_(nominal), constants_(nominal), options_(options) {}

  /// Evaluates the nominal model at (q, v).
  void Prepare(const Vec5<double>& q, const Eigen::Vector4d& v, LinearizationPoint* point) const;
  /// τ for the auxiliary input u (desired Ẍ) at a prepared point.
  LinearizationResult Torque(const LinearizationPoint& point, const Eigen::Vector4d& u) const;

  const ModelParams& model() const { return model_; }

 private:
  ModelParams model_;
  ReducedDynamicsConstants<double> constants_;  // of model_, for Prepare
  FeedbackLinearizationOptions options_;
};

}  // namespace adrc
