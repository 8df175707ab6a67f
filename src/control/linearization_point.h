#pragma once
// The nominal model at the measured (q, v), as every control law needs it each period, and
// σ_min(J), templated on the scalar so that one controller (double) and K lanes of the batched
// loop (Lanes<K>, src/model/simd_lanes.h) run the same operations in the same order:
//
//   X(q), J(q), J̇ v (ComputeTaskKinematics),  Ẋ = J v,  Mr(q), h(q, v) (ComputeReducedDynamics),
//   σ_min(J) = √λ_min(JᵀJ), λ_min the smallest root of the characteristic polynomial of JᵀJ:
//     λ⁴ − e1 λ³ + e2 λ² − e3 λ + e4,  e1 = p1, e2 = (e1 p1 − p2)/2, e3 = (e2 p1 − e1 p2 + p3)/3,
//     e4 = det(J)²,  p_k = tr((JᵀJ)^k)   (Newton's identities),
//   found by Laguerre's method from 0 (adrc_runtime/characteristic_quartic.h; per lane with
//   masks in characteristic_quartic_lanes.h).
// The bodies are the runtime's (adrc_runtime/nominal_model.h), which the deployed controller
// runs too; the products in adrc_runtime/small_matrix.h's order (Eigen's on double with SSE2).
// Dimensions: q ∈ R⁵, v ∈ R⁴, X, Ẋ, J̇ v ∈ R⁴, J, Mr ∈ R⁴ˣ⁴.

#include "adrc_runtime/nominal_model.h"
#include "src/control/characteristic_quartic_lanes.h"
#include "src/model/mobile_manipulator.h"
#include "src/model/small_products.h"

namespace adrc {

template <typename T>
struct LinearizationPointOf {
  Vec4<T> task_position;          ///< X(q)
  Vec4<T> task_velocity;          ///< Ẋ = J v
  Mat4<T> jacobian;               ///< J
  Vec4<T> jacobian_rate_times_v;  ///< J̇ v
  ReducedDynamics<T> dynamics;    ///< Mr, h
  T sigma_min = T(0.0);
};

/// Everything the control laws need from the nominal model at the measured (q, v).
using LinearizationPoint = LinearizationPointOf<double>;

/// Smallest singular value of a 4×4 matrix (see the header comment for the method).
template <typename T>
T SmallestSingularValueOf(const Mat4<T>& J) {
  return adrc_runtime::SmallestSingularValueOf<T>(J);
}

/// The nominal model at (q, v); k = ReducedDynamicsConstants(model).
template <typename T>
void PrepareLinearizationPoint(const ModelParameters<T>& model,
                               const ReducedDynamicsConstants<T>& k, const Vec5<T>& q,
                               const Vec4<T>& v, LinearizationPointOf<T>* point) {
  adrc_runtime::PrepareLinearizationPoint(model, k, q, v, ComputeTrig(q), point);
}

}  // namespace adrc
