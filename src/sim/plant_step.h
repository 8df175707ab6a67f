#pragma once
// The plant's state and its fixed-step RK4, templated on the scalar so that one run (double)
// and K runs at once (Lanes<K>, src/model/simd_lanes.h) execute the same operations in the
// same order: lane i of a batched step has the bits of the scalar step of run i.
//
//   q̇ = S(q) v,   Mr(q) v̇ = τ + J_a(q)ᵀ F − h(q, v)      (mobile_manipulator.h)
//   RK4 with τ and F held over the step h:  x ← x + h/6 (k1 + 2 k2 + 2 k3 + k4).
// Dimensions: q ∈ R⁵ [m, m, rad, rad, rad], v ∈ R⁴ [rad/s], τ ∈ R⁴ [N·m], F ∈ R² [N], h [s].

#include <Eigen/Core>

#include "src/model/mobile_manipulator.h"
#include "src/model/small_linear_solve.h"

namespace adrc {

template <typename T>
struct PlantStateOf {
  Vec5<T> q = Vec5<T>::Zero();
  Vec4<T> v = Vec4<T>::Zero();
};

/// The plant derivative (q̇, v̇) with the parameter products of p precomputed
/// (k = ReducedDynamicsConstants(p)); the upper triangle of Mr is never read.
template <typename T>
inline void PlantDerivativeOf(const ModelParameters<T>& p, const ReducedDynamicsConstants<T>& k,
                              const PlantStateOf<T>& x, const Vec4<T>& torque, const Vec2<T>& force,
                              PlantStateOf<T>* dx) {
  const ConfigurationTrig<T> trig = ComputeTrig(x.q);
  const T c = trig.cphi, s = trig.sphi;
  const Vec2<T> force_body(c * force[0] + s * force[1], -s * force[0] + c * force[1]);
  Vec4<T> force_torque;
  const ReducedDynamics<T> dyn =
      ComputeReducedDynamics(p, k, trig, x.v, &force_body, &force_torque);
  // q̇ = S(q) v, written out (S is sparse) with the platform twist (V, ω).
  const Vec2<T> twist = PlatformTwist(p, x.v);
  const T V = twist[0], w = twist[1];
  dx->q << V * c - p.d * w * s, V * s + p.d * w * c, w, x.v[2], x.v[3];
  dx->v = SolveSpd4<T>(dyn.mass, torque - dyn.bias + force_torque);
}

/// One RK4 step of length h with τ and F held; the four derivatives share k.
template <typename T>
inline void Rk4StepOf(const ModelParameters<T>& p, const ReducedDynamicsConstants<T>& k, double h,
                      const Vec4<T>& torque, const Vec2<T>& force, PlantStateOf<T>* x) {
  const T half_h(0.5 * h), full_h(h), sixth_h(h / 6.0), two(2.0);
  PlantStateOf<T> k1, k2, k3, k4, tmp;
  PlantDerivativeOf(p, k, *x, torque, force, &k1);
  tmp.q = x->q + half_h * k1.q;
  tmp.v = x->v + half_h * k1.v;
  PlantDerivativeOf(p, k, tmp, torque, force, &k2);
  tmp.q = x->q + half_h * k2.q;
  tmp.v = x->v + half_h * k2.v;
  PlantDerivativeOf(p, k, tmp, torque, force, &k3);
  tmp.q = x->q + full_h * k3.q;
  tmp.v = x->v + full_h * k3.v;
  PlantDerivativeOf(p, k, tmp, torque, force, &k4);
  x->q += sixth_h * (k1.q + two * k2.q + two * k3.q + k4.q);
  x->v += sixth_h * (k1.v + two * k2.v + two * k3.v + k4.v);
}

}  // namespace adrc
