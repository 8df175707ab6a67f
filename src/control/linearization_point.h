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
// Dimensions: q ∈ R⁵, v ∈ R⁴, X, Ẋ, J̇ v ∈ R⁴, J, Mr ∈ R⁴ˣ⁴.

#include "adrc_runtime/characteristic_quartic.h"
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

inline double SmallestRootOfQuartic(double e1, double e2, double e3, double e4) {
  return adrc_runtime::SmallestRootOfCharacteristicQuartic(e1, e2, e3, e4);
}

/// Smallest singular value of a 4×4 matrix (see the header comment for the method).
template <typename T>
T SmallestSingularValueOf(const Mat4<T>& J) {
  using std::sqrt;
  const Mat4<T> G = Gram4(J);
  const Mat4<T> G2 = MatMul4(G, G);
  const T p1 = Trace4(G);
  const T p2 = Trace4(G2);
  const T p3 = SumTimesTransposed4(G2, G);  // tr(G³) = Σ (G²)_ij G_ji
  const T e1 = p1;
  const T e2 = T(0.5) * (e1 * p1 - p2);
  const T e3 = (e2 * p1 - e1 * p2 + p3) / T(3.0);
  const T det = J.determinant();
  const T e4 = det * det;
  using std::max;
  return sqrt(max(SmallestRootOfQuartic(e1, e2, e3, e4), T(0.0)));
}

/// The nominal model at (q, v); k = ReducedDynamicsConstants(model).
template <typename T>
void PrepareLinearizationPoint(const ModelParameters<T>& model,
                               const ReducedDynamicsConstants<T>& k, const Vec5<T>& q,
                               const Vec4<T>& v, LinearizationPointOf<T>* point) {
  const ConfigurationTrig<T> trig = ComputeTrig(q);
  const TaskKinematics<T> kin = ComputeTaskKinematics(model, q, v, trig);
  point->task_position = kin.position;
  point->jacobian = kin.jacobian;
  point->task_velocity = MatVec4(kin.jacobian, v);
  point->jacobian_rate_times_v = kin.jacobian_rate_times_v;
  point->dynamics = ComputeReducedDynamics(model, k, trig, v);
  point->sigma_min = SmallestSingularValueOf(point->jacobian);
}

}  // namespace adrc
