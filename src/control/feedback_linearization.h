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

#include <Eigen/Core>

#include "adrc_runtime/torque_law.h"
#include "src/control/controller_gains.h"
#include "src/control/linearization_point.h"
#include "src/model/mobile_manipulator.h"
#include "src/model/simd_lanes.h"
#include "src/model/small_linear_solve.h"
#include "src/model/small_products.h"

namespace adrc {

/// Solves J x = b for the task Jacobian's block structure (J(2:3, 2:3) = 0) by two 2×2 solves:
/// J = [Pa A; P 0] (rows x_a, y_a, x_c, y_c; columns wheels, joints), the platform point C
/// depends on the wheels only (Cramer's rule twice). On double or Lanes<K>.
template <typename T>
Vec4<T> SolveTaskJacobianOf(const Mat4<T>& J, const Vec4<T>& b) {
  Vec4<T> x;
  adrc_runtime::SolveTaskJacobian<T>(J, b, x);
  return x;
}

/// v̇ = J^# b with the damped inverse J^# = Jᵀ (J Jᵀ + λ² I)⁻¹ at σ_min < ε (header comment):
/// adrc_runtime::DampedTaskAcceleration, in the order of Eigen's J Jᵀ, LLT and Jᵀ y on double
/// with SSE2.
Eigen::Vector4d DampedTaskAcceleration(const Eigen::Matrix4d& J, const Eigen::Vector4d& b,
                                       double sigma_min, double threshold, double max_damping);

/// Smallest singular value of a 4×4 matrix (SmallestSingularValueOf, linearization_point.h).
double SmallestSingularValue(const Eigen::Matrix4d& J);

/// The torque limits and the damping of the singularity-robust inverse, per lane.
template <typename T>
struct TorqueLawOf {
  T torque_limit[4] = {};      ///< [N·m], infinity = no limit
  T dls_threshold = T(0.0);    ///< ε [m/rad]
  T dls_max_damping = T(0.0);  ///< λ_max [m/rad]
};

/// The options as the torque law takes them.
TorqueLawOf<double> MakeTorqueLaw(const FeedbackLinearizationOptions& options);

template <typename T>
struct LinearizationResultOf {
  Vec4<T> torque;     ///< after limits
  Vec4<T> u_applied;  ///< task acceleration the nominal model predicts for `torque`
  MaskOf<T> saturated{};
};
using LinearizationResult = LinearizationResultOf<double>;

/// τ = Mr J^#(u − J̇ v) + h at a prepared point, clipped, with u_applied (header comment), on
/// double or Lanes<K>: each lane gets the bits of the double (the damped lanes lane by lane).
/// The body is adrc_runtime::LinearizationTorque (adrc_runtime/torque_law.h), which the
/// deployed controller runs too.
template <typename T>
LinearizationResultOf<T> LinearizationTorqueOf(const TorqueLawOf<T>& law,
                                               const LinearizationPointOf<T>& point,
                                               const Vec4<T>& u) {
  LinearizationResultOf<T> out;
  out.saturated = adrc_runtime::LinearizationTorque<T>(law, point, u, out.torque, out.u_applied);
  return out;
}

class FeedbackLinearization {
 public:
  FeedbackLinearization(const ModelParams& nominal, const FeedbackLinearizationOptions& options);

  /// Evaluates the nominal model at (q, v).
  void Prepare(const Vec5<double>& q, const Eigen::Vector4d& v, LinearizationPoint* point) const;
  /// τ for the auxiliary input u (desired Ẍ) at a prepared point.
  LinearizationResult Torque(const LinearizationPoint& point, const Eigen::Vector4d& u) const {
    return LinearizationTorqueOf(torque_law_, point, u);
  }

  const ModelParams& model() const { return model_; }

 private:
  ModelParams model_;
  ReducedDynamicsConstants<double> constants_;  // of model_, for Prepare
  TorqueLawOf<double> torque_law_;
};

}  // namespace adrc
