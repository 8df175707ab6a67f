#pragma once
// The robot's model as the controller evaluates it each period: the task kinematics X(q), J(q),
// J̇ v, the reduced dynamics Mr(q), h(q, v) and σ_min(J). The one implementation, shared by the
// runtime (double, plain arrays) and the workbench (double, Lanes<K> and ceres::Jet on Eigen
// matrices: src/model/mobile_manipulator.h, src/control/linearization_point.h); derivation in
// docs/model.md, with the symbols used here.
//
//   q = [x_c, y_c, φ, θ1, θ2] (m, m, rad, rad, rad),  v = [θ̇_l, θ̇_r, θ̇1, θ̇2] (rad/s),
//   X = [x_a, y_a, x_c, y_c] (m),  ψ = φ + θ1,  ρ = l2 cos θ2,  hv = r/2,  hw = r/(2b).
//   ComputeTaskKinematics:
//     X = [x_c + ρ cos ψ, y_c + ρ sin ψ, x_c, y_c],
//     J = [S_xy + ∂(x_a, y_a)/∂ψ S_φ, ∂(x_a, y_a)/∂θ1, ∂(x_a, y_a)/∂θ2 ; S_xy, 0, 0] (4×4)
//         with ∂(x_a, y_a)/∂ψ = ρ (−sin ψ, cos ψ), ∂(x_a, y_a)/∂θ2 = −l2 sin θ2 (cos ψ, sin ψ),
//         S_xy, S_φ the platform rows of S(q) (wheel columns only);
//     J̇ v = Ṡ_xy v + l2 [−cos θ2 (θ̇2² + ψ̇²) (cos ψ, sin ψ) + 2 sin θ2 θ̇2 ψ̇ (sin ψ, −cos ψ)]
//         on the end-effector rows, Ṡ_xy v on the platform rows.
//   ComputeReducedDynamics: Mr v̇ + h = τ (+ J_aᵀ F), Mr = Sᵀ M S (4×4 SPD) [kg·m²],
//     h = Sᵀ (M Ṡ v + c + G) + F_v v (4) [N·m], evaluated in the platform frame (φ = 0, ψ = θ1;
//     Mr and h do not depend on x_c, y_c, φ) and in the quasi-velocities w = [V, ω, θ̇1, θ̇2] = T v,
//     T = [hv hv 0 0; −hw hw 0 0; 0 0 1 0; 0 0 0 1]:  Mr = Tᵀ Mr_w T,  h = Tᵀ h_w + F_v v.
//   EndEffectorForceTorque: J_aᵀ F of a horizontal end-effector force F_b in the platform frame.
//   SmallestSingularValueOf: σ_min(J) = √λ_min(JᵀJ), λ_min the smallest root of
//     λ⁴ − e1 λ³ + e2 λ² − e3 λ + e4,  e1 = p1, e2 = (e1 p1 − p2)/2, e3 = (e2 p1 − e1 p2 + p3)/3,
//     e4 = det(J)²,  p_k = tr((JᵀJ)^k) (Newton's identities), by Laguerre's method from 0
//     (characteristic_quartic.h).
//   PrepareLinearizationPoint: all of the above at the measured (q, v), and Ẋ = J v.
//
// Templated on the scalar T, the parameter struct P (members m0 … g, viscous[std::size_t]:
// the runtime's ModelParams or the workbench's ModelParameters<T>) and the vector and matrix
// types (x[i], A(i, j)). The products and sums are written in the order the workbench had
// them; the 4×4 products in small_matrix.h's order.
//
// C++17, standard library only.

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "adrc_runtime/characteristic_quartic.h"
#include "adrc_runtime/fast_sincos.h"
#include "adrc_runtime/small_matrix.h"

namespace adrc_runtime {

/// sin/cos of the configuration's angles (ψ = φ + θ1 by the angle-addition formulas).
template <typename T>
struct ConfigurationTrig {
  T cphi, sphi, c1, s1, c2, s2, cpsi, spsi;
};

/// ConfigurationTrig with FastSinCos (about 1 ulp, libm-independent): for double and, by
/// argument-dependent lookup of FastSinCos, Lanes<K> (the double function's bits per lane).
template <typename T, typename Q>
ConfigurationTrig<T> ComputeTrigWithFastSinCos(const Q& q) {
  ConfigurationTrig<T> t;
  FastSinCos(q[2], &t.sphi, &t.cphi);
  FastSinCos(q[3], &t.s1, &t.c1);
  FastSinCos(q[4], &t.s2, &t.c2);
  t.cpsi = t.cphi * t.c1 - t.sphi * t.s1;
  t.spsi = t.sphi * t.c1 + t.cphi * t.s1;
  return t;
}

/// The parameter products ComputeReducedDynamics needs (m = m0 + m1 + m2, a = l2/2, K = m2 a,
/// I2 = J2 + m2 a², hv = r/2, hw = r/2b and the constant factors of its products), computed
/// once per parameter set, each evaluated left to right.
template <typename T>
struct ReducedDynamicsConstants {
  template <typename P>
  explicit ReducedDynamicsConstants(const P& p)
      : m(p.m0 + p.m1 + p.m2),
        a(p.l2 / T(2)),
        K(p.m2 * a),
        neg_K(-K),
        two_K(T(2) * K),
        I2(p.J2 + p.m2 * a * a),
        neg_two_I2(T(-2) * I2),
        hv(p.r / T(2)),
        hw(p.r / (T(2) * p.b)),
        hv_hv(hv * hv),
        two_hv_hw(T(2) * hv * hw),
        hw_hw(hw * hw),
        neg_d(-p.d),
        two_d(T(2) * p.d),
        d_d_m(p.d * p.d * m),
        gravity(p.m2 * p.g * a) {}
  T m, a, K, neg_K, two_K, I2, neg_two_I2, hv, hw, hv_hv, two_hv_hw, hw_hw, neg_d, two_d, d_d_m;
  T gravity;  ///< m2 g a
};

/// X, J and J̇ v (the header comment) into `position`, `jacobian`, `rate_times_v`.
template <typename T, typename P, typename Q, typename VVec, typename Vec, typename Mat>
void ComputeTaskKinematics(const P& p, const Q& q, const VVec& v, const ConfigurationTrig<T>& trig,
                           Vec& position, Mat& J, Vec& rate_times_v) {
  const T cphi = trig.cphi, sphi = trig.sphi;
  const T cp = trig.cpsi, sp = trig.spsi, c2 = trig.c2, s2 = trig.s2;
  const T hv = p.r / T(2), hw = p.r / (T(2) * p.b);
  const T reach = p.l2 * c2;
  position[0] = q[0] + reach * cp;
  position[1] = q[1] + reach * sp;
  position[2] = q[0];
  position[3] = q[1];
  // Platform columns: ∂(ẋ_c, ẏ_c, φ̇)/∂(θ̇_l, θ̇_r).
  const T sx[2] = {hv * cphi + p.d * hw * sphi, hv * cphi - p.d * hw * sphi};
  const T sy[2] = {hv * sphi - p.d * hw * cphi, hv * sphi + p.d * hw * cphi};
  const T sw[2] = {-hw, hw};
  const T dxa_dpsi = -reach * sp, dya_dpsi = reach * cp;
  const T dxa_dt2 = -p.l2 * s2 * cp, dya_dt2 = -p.l2 * s2 * sp;
  for (int c = 0; c < 2; ++c) {
    J(0, c) = sx[c] + dxa_dpsi * sw[c];
    J(1, c) = sy[c] + dya_dpsi * sw[c];
    J(2, c) = sx[c];
    J(3, c) = sy[c];
  }
  J(0, 2) = dxa_dpsi;
  J(1, 2) = dya_dpsi;
  J(0, 3) = dxa_dt2;
  J(1, 3) = dya_dt2;
  J(2, 2) = J(2, 3) = J(3, 2) = J(3, 3) = T(0);
  // J̇ v: platform part Ṡ v, arm part from ρ̈ at zero joint accelerations.
  const T V = hv * (v[0] + v[1]);
  const T w = hw * (v[1] - v[0]);
  const T psid = w + v[2];
  const T t2d = v[3];
  const T sq = t2d * t2d + psid * psid;
  const T ax_c = -V * w * sphi - p.d * w * w * cphi;
  const T ay_c = V * w * cphi - p.d * w * w * sphi;
  const T ax = p.l2 * (-c2 * cp * sq + T(2) * s2 * sp * t2d * psid);
  const T ay = p.l2 * (-c2 * sp * sq - T(2) * s2 * cp * t2d * psid);
  rate_times_v[0] = ax_c + ax;
  rate_times_v[1] = ay_c + ay;
  rate_times_v[2] = ax_c;
  rate_times_v[3] = ay_c;
}

/// Mr and h (the header comment) into `mass` (both triangles) and `bias`; k = the constants
/// of p.
template <typename T, typename P, typename VVec, typename Mat, typename Vec>
void ComputeReducedDynamics(const P& p, const ReducedDynamicsConstants<T>& k,
                            const ConfigurationTrig<T>& trig, const VVec& v, Mat& mass, Vec& bias) {
  const T c1 = trig.c1, s1 = trig.s1;
  const T c2 = trig.c2, s2 = trig.s2;
  const T m = k.m;
  const T I2 = k.I2;
  const T Ipsi = p.J1 + I2 * c2 * c2;
  const T hv = k.hv;
  const T hw = k.hw;
  const T V = hv * (v[0] + v[1]);
  const T w = hw * (v[1] - v[0]);
  const T psid = w + v[2];
  const T t2d = v[3];
  const T d = p.d;
  // Non-zero entries of M at ψ = θ1 that couple the platform with the arm.
  const T Mxpsi = k.neg_K * c2 * s1, Mypsi = k.K * c2 * c1;
  const T Mxt2 = k.neg_K * s2 * c1, Myt2 = k.neg_K * s2 * s1;
  // Mr_w = S_wᵀ M S_w (upper triangle), S_w columns: x ; d·y + φ ; θ1 ; θ2.
  const T Mw00 = m, Mw01 = Mxpsi, Mw02 = Mxpsi, Mw03 = Mxt2;
  const T Mw11 = k.d_d_m + k.two_d * Mypsi + p.J0 + Ipsi;
  const T Mw12 = d * Mypsi + Ipsi, Mw13 = d * Myt2;
  const T Mw22 = Ipsi, Mw23 = T(0), Mw33 = I2;
  // a = M Ṡ_w w + c + G at φ = 0, with Ṡ_w w = [−d ω², V ω, 0, 0, 0].
  const T ax0 = k.neg_d * w * w, ay0 = V * w;
  const T sq = t2d * t2d + psid * psid;
  const T cx = k.neg_K * c2 * c1 * sq + k.two_K * s2 * s1 * psid * t2d;
  const T cy = k.neg_K * c2 * s1 * sq - k.two_K * s2 * c1 * psid * t2d;
  const T cpsi = k.neg_two_I2 * c2 * s2 * t2d * psid;
  const T ct2 = I2 * c2 * s2 * psid * psid;
  const T a_x = m * ax0 + cx;
  const T a_y = m * ay0 + cy;
  const T a_psi = Mxpsi * ax0 + Mypsi * ay0 + cpsi;  // φ and θ1 rows are equal
  const T a_t2 = Mxt2 * ax0 + Myt2 * ay0 + ct2 + k.gravity * c2;
  const T hw0 = a_x, hw1 = d * a_y + a_psi, hw2 = a_psi, hw3 = a_t2;
  // Back to v: Mr = Tᵀ Mr_w T, h = Tᵀ h_w (+ friction).
  mass(0, 0) = k.hv_hv * Mw00 - k.two_hv_hw * Mw01 + k.hw_hw * Mw11;
  mass(1, 1) = k.hv_hv * Mw00 + k.two_hv_hw * Mw01 + k.hw_hw * Mw11;
  mass(0, 1) = mass(1, 0) = k.hv_hv * Mw00 - k.hw_hw * Mw11;
  mass(0, 2) = mass(2, 0) = hv * Mw02 - hw * Mw12;
  mass(1, 2) = mass(2, 1) = hv * Mw02 + hw * Mw12;
  mass(0, 3) = mass(3, 0) = hv * Mw03 - hw * Mw13;
  mass(1, 3) = mass(3, 1) = hv * Mw03 + hw * Mw13;
  mass(2, 2) = Mw22;
  mass(2, 3) = mass(3, 2) = Mw23;
  mass(3, 3) = Mw33;
  bias[0] = hv * hw0 - hw * hw1;
  bias[1] = hv * hw0 + hw * hw1;
  bias[2] = hw2;
  bias[3] = hw3;
  for (int i = 0; i < 4; ++i) bias[i] += p.viscous[static_cast<std::size_t>(i)] * v[i];
}

/// J_aᵀ F (4) [N·m] of the end-effector force F_b = (fx, fy) [N] in the platform frame
/// (F_b = R(φ)ᵀ F); k = ReducedDynamicsConstants(p).
template <typename T, typename P, typename Vec>
void EndEffectorForceTorque(const P& p, const ReducedDynamicsConstants<T>& k,
                            const ConfigurationTrig<T>& trig, const T& fx, const T& fy,
                            Vec& force_torque) {
  const T c1 = trig.c1, s1 = trig.s1;
  const T c2 = trig.c2, s2 = trig.s2;
  const T hv = k.hv, hw = k.hw;
  const T q_psi = p.l2 * c2 * (-s1 * fx + c1 * fy);
  const T q_t2 = -p.l2 * s2 * (c1 * fx + s1 * fy);
  const T w0 = fx, w1 = p.d * fy + q_psi;
  force_torque[0] = hv * w0 - hw * w1;
  force_torque[1] = hv * w0 + hw * w1;
  force_torque[2] = q_psi;
  force_torque[3] = q_t2;
}

/// σ_min(J) of a 4×4 matrix (the header comment). SmallestRootOfCharacteristicQuartic is the
/// double one of characteristic_quartic.h, or the lanes' one by argument-dependent lookup.
/// Always inlined (as the small products it calls): the runtime's Prepare called it and
/// SumTimesTransposed4 out of line, 4 % of a Step() (BM_RuntimeStep, paired).
template <typename T, typename Mat>
[[gnu::always_inline]] inline T SmallestSingularValueOf(const Mat& J) {
  using std::max;
  using std::sqrt;
  Matrix4Of<T> G, G2;
  Gram4(J, G);
  MatMul4(G, G, G2);
  const T p1 = Trace4(G);
  const T p2 = Trace4(G2);
  const T p3 = SumTimesTransposed4(G2, G);  // tr(G³) = Σ (G²)_ij G_ji
  const T e1 = p1;
  const T e2 = T(0.5) * (e1 * p1 - p2);
  const T e3 = (e2 * p1 - e1 * p2 + p3) / T(3.0);
  const T det = Determinant4(J);
  const T e4 = det * det;
  return sqrt(max(SmallestRootOfCharacteristicQuartic(e1, e2, e3, e4), T(0.0)));
}

/// The nominal model at the measured (q, v) with its trigonometry: `point` has the members
/// task_position (X), task_velocity (Ẋ = J v), jacobian (J), jacobian_rate_times_v (J̇ v),
/// dynamics.mass (Mr), dynamics.bias (h) and sigma_min (σ_min(J)).
template <typename T, typename P, typename Q, typename VVec, typename Point>
void PrepareLinearizationPoint(const P& p, const ReducedDynamicsConstants<T>& k, const Q& q,
                               const VVec& v, const ConfigurationTrig<T>& trig, Point* point) {
  ComputeTaskKinematics(p, q, v, trig, point->task_position, point->jacobian,
                        point->jacobian_rate_times_v);
  MatVec4(point->jacobian, v, point->task_velocity);
  ComputeReducedDynamics(p, k, trig, v, point->dynamics.mass, point->dynamics.bias);
  point->sigma_min = SmallestSingularValueOf<T>(point->jacobian);
}

}  // namespace adrc_runtime
