#pragma once
// Feedback linearization with the controller's nominal model (paper eq. 8), in the wheel/joint
// rates v, at a prepared point (nominal_model.h): the one implementation, shared by the runtime
// (double) and the workbench (double and Lanes<K>: src/control/feedback_linearization.h).
//
//   Ẍ = J v̇ + J̇ v  ⇒  v̇_d = J^#(u − J̇ v),   τ = Mr v̇_d + h,   clipped to ±torque_limit [N·m]
//   J^# = J⁻¹ (two 2×2 solves, SolveTaskJacobian)                    if σ_min(J) ≥ ε,
//         Jᵀ (J Jᵀ + λ² I)⁻¹, λ² = λ_max² (1 − (σ_min/ε)²)          if σ_min(J) < ε
//   (damped least squares with variable damping, Nakamura 1986; ε, λ_max in m/rad).
//   The observers must see what was applied: u_applied = J v̇_a + J̇ v with
//   v̇_a = Mr⁻¹ (τ_clipped − h) (= v̇_d when nothing is clipped) [m/s²].
// Dimensions: u, τ, u_applied ∈ R⁴ (channels [x_a, y_a, x_c, y_c], actuators [τ_l, τ_r, τ1, τ2]).
//
// Operation order: J J^T summed sequentially, Jᵀ y as (t0 + t2) + (t1 + t3), the Cholesky solve
// as Eigen 3.4's LLT (linear_solve.h), Mr v̇ and J v̇ as small_matrix.h's MatVec4: the orders
// Eigen uses on double with SSE2, which the workbench had; on Lanes<K> every lane gets the
// double's bits (the damped lanes lane by lane; branches become masks).
//
// C++17, standard library only.

#include <cmath>
#include <cstddef>

#include "adrc_runtime/lane_ops.h"
#include "adrc_runtime/linear_solve.h"
#include "adrc_runtime/small_matrix.h"

namespace adrc_runtime {

/// v̇ = J^# b with the damped inverse J^# = Jᵀ (J Jᵀ + λ² I)⁻¹ (the header comment), on double,
/// for any 4×4 matrix type (J(i, j)) and vectors (b[i]).
template <typename Mat, typename VecB, typename VecOut>
void DampedTaskAccelerationOf(const Mat& J, const VecB& b, double sigma_min, double threshold,
                              double max_damping, VecOut& vdot) {
  const double ratio = sigma_min / threshold;
  const double damping2 = max_damping * max_damping * (1.0 - ratio * ratio);
  double JJt[4][4];
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      JJt[i][j] = J(i, 0) * J(j, 0) + J(i, 1) * J(j, 1) + J(i, 2) * J(j, 2) + J(i, 3) * J(j, 3);
    }
    JJt[i][i] += damping2;
  }
  Vector4Of<double> y;
  SolveSpd4AsEigenLlt(JJt, b, y);
  for (int i = 0; i < 4; ++i) {
    vdot[i] = (J(0, i) * y[0] + J(2, i) * y[2]) + (J(1, i) * y[1] + J(3, i) * y[3]);
  }
}

/// The same out of line: the lanes call it for their damped lanes only, one lane at a time.
[[gnu::noinline]] inline void DampedTaskAcceleration(const Matrix4Of<double>& J,
                                                     const Vector4Of<double>& b, double sigma_min,
                                                     double threshold, double max_damping,
                                                     Vector4Of<double>* vdot) {
  DampedTaskAccelerationOf(J, b, sigma_min, threshold, max_damping, *vdot);
}

/// τ (clipped) and u_applied for the auxiliary input u at `point` (nominal_model.h's
/// PrepareLinearizationPoint members); returns where a limit was active. `law` has
/// torque_limit[std::size_t] (infinity = no limit), dls_threshold (ε) and dls_max_damping
/// (λ_max).
template <typename T, typename Law, typename Point, typename U, typename Vec>
MaskOf<T> LinearizationTorque(const Law& law, const Point& point, const U& u, Vec& torque,
                              Vec& u_applied) {
  const auto& J = point.jacobian;
  const auto& mass = point.dynamics.mass;
  const auto& bias = point.dynamics.bias;
  Vector4Of<T> rhs;
  for (int i = 0; i < 4; ++i) rhs[i] = u[i] - point.jacobian_rate_times_v[i];
  const MaskOf<T> damped = point.sigma_min < law.dls_threshold;
  Vector4Of<T> vdot;
  if constexpr (kLaneCount<T> == 1) {
    if (damped) {
      DampedTaskAccelerationOf(J, rhs, point.sigma_min, law.dls_threshold, law.dls_max_damping,
                               vdot);
    } else {
      SolveTaskJacobian<T>(J, rhs, vdot);
    }
    // Branches on double: the lanes' selects cost the single run 0.5–2.5 %.
    MatVec4(mass, vdot, torque);
    bool saturated = false;
    for (int i = 0; i < 4; ++i) {
      torque[i] += bias[i];
      const double lim = law.torque_limit[static_cast<std::size_t>(i)];
      if (torque[i] > lim) {
        torque[i] = lim;
        saturated = true;
      } else if (torque[i] < -lim) {
        torque[i] = -lim;
        saturated = true;
      }
    }
    if (saturated) {
      Vector4Of<T> net;
      for (int i = 0; i < 4; ++i) net[i] = torque[i] - bias[i];
      SolveSpd4<T>(mass, net, vdot);
    }
    MatVec4(J, vdot, u_applied);
    for (int i = 0; i < 4; ++i) u_applied[i] += point.jacobian_rate_times_v[i];
    return saturated;
  } else {
    SolveTaskJacobian<T>(J, rhs, vdot);
    for (int l = 0; l < kLaneCount<T> && AnyLane(damped); ++l) {
      if (!LaneOf(damped, l)) continue;
      Matrix4Of<double> Jl;
      Vector4Of<double> rhs_l, d;
      for (int i = 0; i < 4; ++i) {
        rhs_l[i] = LaneValue(rhs[i], l);
        for (int j = 0; j < 4; ++j) Jl(i, j) = LaneValue(J(i, j), l);
      }
      DampedTaskAcceleration(Jl, rhs_l, LaneValue(point.sigma_min, l),
                             LaneValue(law.dls_threshold, l), LaneValue(law.dls_max_damping, l),
                             &d);
      for (int i = 0; i < 4; ++i) SetLaneValue(&vdot[i], l, d[i]);
    }
    MatVec4(mass, vdot, torque);
    for (int i = 0; i < 4; ++i) torque[i] += bias[i];
    // The drives at a limit counted as numbers, not as a | of masks: GCC 12 compiles a | of
    // Mask<8> comparisons lane by lane in the AVX-512 entry point. |τ_i| > lim is τ_i > lim or
    // τ_i < −lim for lim ≥ 0, false for NaN as both are. Counting from above and below
    // themselves (Select(above, 1, Select(below, 1, 0))) is compiled lane by lane as well.
    using std::abs;
    T at_limit(0.0);
    for (int i = 0; i < 4; ++i) {
      const T lim = law.torque_limit[static_cast<std::size_t>(i)];
      at_limit = at_limit + Select(abs(torque[i]) > lim, T(1.0), T(0.0));
      const MaskOf<T> above = torque[i] > lim;
      const MaskOf<T> below = torque[i] < -lim;
      torque[i] = Select(above, lim, Select(below, -lim, torque[i]));
    }
    const MaskOf<T> saturated = at_limit > T(0.0);
    if (AnyLane(saturated)) {
      Vector4Of<T> net, held;
      for (int i = 0; i < 4; ++i) net[i] = torque[i] - bias[i];
      SolveSpd4<T>(mass, net, held);
      for (int i = 0; i < 4; ++i) vdot[i] = Select(saturated, held[i], vdot[i]);
    }
    MatVec4(J, vdot, u_applied);
    for (int i = 0; i < 4; ++i) u_applied[i] += point.jacobian_rate_times_v[i];
    return saturated;
  }
}

}  // namespace adrc_runtime
