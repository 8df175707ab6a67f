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
#include "src/model/simd_lanes.h"
#include "src/model/small_linear_solve.h"
#include "src/model/small_products.h"

namespace adrc {

/// Solves J x = b for the task Jacobian's block structure (J(2:3, 2:3) = 0) by two 2×2 solves:
/// J = [Pa A; P 0] (rows x_a, y_a, x_c, y_c; columns wheels, joints), the platform point C
/// depends on the wheels only (Cramer's rule twice). On double or Lanes<K>.
template <typename T>
Vec4<T> SolveTaskJacobianOf(const Mat4<T>& J, const Vec4<T>& b) {
  const T det_p = J(2, 0) * J(3, 1) - J(2, 1) * J(3, 0);
  const T w0 = (b[2] * J(3, 1) - J(2, 1) * b[3]) / det_p;
  const T w1 = (J(2, 0) * b[3] - b[2] * J(3, 0)) / det_p;
  const T r0 = b[0] - J(0, 0) * w0 - J(0, 1) * w1;
  const T r1 = b[1] - J(1, 0) * w0 - J(1, 1) * w1;
  const T det_a = J(0, 2) * J(1, 3) - J(0, 3) * J(1, 2);
  Vec4<T> x;
  x << w0, w1, (r0 * J(1, 3) - J(0, 3) * r1) / det_a, (J(0, 2) * r1 - r0 * J(1, 2)) / det_a;
  return x;
}

/// v̇ = J^# b with the damped inverse J^# = Jᵀ (J Jᵀ + λ² I)⁻¹ at σ_min < ε (header comment).
/// Out of line on purpose: the lane kernels call it for their damped lanes, and it keeps the
/// bits of its own compilation (Eigen's LLT) whatever instruction set they are compiled for.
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
template <typename T>
LinearizationResultOf<T> LinearizationTorqueOf(const TorqueLawOf<T>& law,
                                               const LinearizationPointOf<T>& point,
                                               const Vec4<T>& u) {
  const Mat4<T>& J = point.jacobian;
  const Vec4<T> rhs = u - point.jacobian_rate_times_v;
  const MaskOf<T> damped = point.sigma_min < law.dls_threshold;
  Vec4<T> vdot;
  if constexpr (kLaneCount<T> == 1) {
    vdot = damped ? DampedTaskAcceleration(J, rhs, point.sigma_min, law.dls_threshold,
                                           law.dls_max_damping)
                  : SolveTaskJacobianOf(J, rhs);
  } else {
    vdot = SolveTaskJacobianOf(J, rhs);
    for (int l = 0; l < kLaneCount<T> && AnyLane(damped); ++l) {
      if (!LaneOf(damped, l)) continue;
      Eigen::Matrix4d Jl;
      Eigen::Vector4d rhs_l;
      for (int i = 0; i < 4; ++i) {
        rhs_l[i] = LaneValue(rhs[i], l);
        for (int j = 0; j < 4; ++j) Jl(i, j) = LaneValue(J(i, j), l);
      }
      const Eigen::Vector4d d = DampedTaskAcceleration(Jl, rhs_l, LaneValue(point.sigma_min, l),
                                                       LaneValue(law.dls_threshold, l),
                                                       LaneValue(law.dls_max_damping, l));
      for (int i = 0; i < 4; ++i) SetLaneValue(&vdot[i], l, d[i]);
    }
  }
  LinearizationResultOf<T> out;
  if constexpr (kLaneCount<T> == 1) {
    // Eigen's products and branches on double (the association MatVec4 writes out,
    // small_products.h): one body with the lanes' selects cost the single run 0.5–2.5 %.
    out.torque.noalias() = point.dynamics.mass * vdot;
    out.torque += point.dynamics.bias;
    for (int i = 0; i < 4; ++i) {
      const double lim = law.torque_limit[i];
      if (out.torque[i] > lim) {
        out.torque[i] = lim;
        out.saturated = true;
      } else if (out.torque[i] < -lim) {
        out.torque[i] = -lim;
        out.saturated = true;
      }
    }
    if (out.saturated) vdot = SolveSpd4<T>(point.dynamics.mass, out.torque - point.dynamics.bias);
    out.u_applied.noalias() = J * vdot;
    out.u_applied += point.jacobian_rate_times_v;
    return out;
  }
  out.torque = MatVec4(point.dynamics.mass, vdot);
  out.torque += point.dynamics.bias;
  // The drives at a limit counted as numbers, not as a | of masks: GCC 12 compiles a | of
  // Mask<8> comparisons lane by lane in the AVX-512 entry point (docs/speed.md). |τ_i| > lim
  // is τ_i > lim or τ_i < −lim for lim ≥ 0, false for NaN as both are. Counting from above and
  // below themselves (Select(above, 1, Select(below, 1, 0))) is compiled lane by lane as well.
  using std::abs;
  T at_limit(0.0);
  for (int i = 0; i < 4; ++i) {
    const T lim = law.torque_limit[i];
    at_limit = at_limit + Select(abs(out.torque[i]) > lim, T(1.0), T(0.0));
    const MaskOf<T> above = out.torque[i] > lim;
    const MaskOf<T> below = out.torque[i] < -lim;
    out.torque[i] = Select(above, lim, Select(below, -lim, out.torque[i]));
  }
  const MaskOf<T> saturated = at_limit > T(0.0);
  if (AnyLane(saturated)) {
    const Vec4<T> held = SolveSpd4<T>(point.dynamics.mass, out.torque - point.dynamics.bias);
    for (int i = 0; i < 4; ++i) vdot[i] = Select(saturated, held[i], vdot[i]);
  }
  out.u_applied = MatVec4(J, vdot);
  out.u_applied += point.jacobian_rate_times_v;
  out.saturated = saturated;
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
