#pragma once
// Kinematics and Lagrange dynamics of the differential-drive platform with a turret (link 1,
// yaw about z at the platform's centre of mass C) and a pitching link 2. Full derivation in
// docs/model.md; the symbols here are the ones used there.
//
//   q = [x_c, y_c, φ, θ1, θ2]ᵀ ∈ R⁵        generalized coordinates (m, m, rad, rad, rad)
//   v = [θ̇_l, θ̇_r, θ̇1, θ̇2]ᵀ ∈ R⁴          wheel and joint rates (rad/s)
//   X = [x_a, y_a, x_c, y_c]ᵀ ∈ R⁴          task coordinates (m)
//   q̇ = S(q) v,   A(q) q̇ = 0 with A = [−sin φ, cos φ, −d, 0, 0]          (paper eqs. 1, 2, 4)
//   Ẋ = J(q) v                                                           (paper eq. 5)
//   Mr(q) v̇ + h(q, v) = τ + J_aᵀ F,
//     Mr = Sᵀ M S,   h = Sᵀ (M Ṡ v + c(q, q̇)) + Sᵀ G + F_v v                (paper eq. 3 projected)
// with M the 5×5 inertia matrix, c = C(q, q̇) q̇ the Coriolis/centrifugal vector, G gravity,
// τ = [τ_l, τ_r, τ1, τ2] (so Sᵀ B = I), F the external force on the end effector and J_a the
// first two rows of J.
//
// Every function is a small free function templated on the scalar, so `double` and `ceres::Jet`
// run the same code. All sizes are fixed; nothing allocates.

#include <Eigen/Core>
#include <cmath>

#include "adrc_runtime/nominal_model.h"
#include "src/model/fast_sincos.h"
#include "src/model/fast_sincos_lanes.h"
#include "src/model/model_parameters.h"
#include "src/model/task_space.h"

namespace adrc {

template <typename T>
using Vec2 = Eigen::Matrix<T, 2, 1>;
template <typename T>
using Vec4 = Eigen::Matrix<T, 4, 1>;
template <typename T>
using Vec5 = Eigen::Matrix<T, 5, 1>;
template <typename T>
using Mat4 = Eigen::Matrix<T, 4, 4>;
template <typename T>
using Mat5 = Eigen::Matrix<T, 5, 5>;
template <typename T>
using Mat54 = Eigen::Matrix<T, 5, 4>;

/// Indices into q and v (X: src/model/task_space.h).
enum QIndex { kXc = 0, kYc = 1, kPhi = 2, kTheta1 = 3, kTheta2 = 4 };
enum VIndex { kWheelLeft = 0, kWheelRight = 1, kJoint1 = 2, kJoint2 = 3 };

/// sin/cos of the configuration's angles, computed once and shared by the fast functions
/// (ψ = φ + θ1 by the angle-addition formulas): the runtime's (adrc_runtime/nominal_model.h).
using adrc_runtime::ConfigurationTrig;

template <typename T>
ConfigurationTrig<T> ComputeTrig(const Vec5<T>& q) {
  using std::cos;
  using std::sin;
  ConfigurationTrig<T> t;
  t.cphi = cos(q[kPhi]);
  t.sphi = sin(q[kPhi]);
  t.c1 = cos(q[kTheta1]);
  t.s1 = sin(q[kTheta1]);
  t.c2 = cos(q[kTheta2]);
  t.s2 = sin(q[kTheta2]);
  t.cpsi = t.cphi * t.c1 - t.sphi * t.s1;
  t.spsi = t.sphi * t.c1 + t.cphi * t.s1;
  return t;
}

/// ComputeTrig with FastSinCos (about 1 ulp) for the scalars that have it: double and
/// Lanes<K> (the double function's bits per lane).
template <typename T>
ConfigurationTrig<T> ComputeTrigWithFastSinCos(const Vec5<T>& q) {
  return adrc_runtime::ComputeTrigWithFastSinCos<T>(q);
}

/// The double overload (preferred over the template).
inline ConfigurationTrig<double> ComputeTrig(const Vec5<double>& q) {
  return ComputeTrigWithFastSinCos(q);
}

/// The Lanes<K> overload.
template <int K>
ConfigurationTrig<Lanes<K>> ComputeTrig(const Vec5<Lanes<K>>& q) {
  return ComputeTrigWithFastSinCos(q);
}

/// Nonholonomic constraint row A(q) (1×5): A q̇ = 0.
template <typename T>
Eigen::Matrix<T, 1, 5> ConstraintMatrix(const ModelParameters<T>& p, const Vec5<T>& q) {
  using std::cos;
  using std::sin;
  Eigen::Matrix<T, 1, 5> a;
  a << -sin(q[kPhi]), cos(q[kPhi]), -p.d, T(0), T(0);
  return a;
}

/// S(q) (5×4), a basis of the null space of A(q): q̇ = S v.
///   ẋ_c = V cos φ − d ω sin φ,  ẏ_c = V sin φ + d ω cos φ,  φ̇ = ω,
///   V = r (θ̇_l + θ̇_r) / 2,  ω = r (θ̇_r − θ̇_l) / (2b).
template <typename T>
Mat54<T> VelocityMap(const ModelParameters<T>& p, const Vec5<T>& q) {
  using std::cos;
  using std::sin;
  const T c = cos(q[kPhi]), s = sin(q[kPhi]);
  const T hv = p.r / T(2);          // ∂V/∂θ̇_{l,r}
  const T hw = p.r / (T(2) * p.b);  // ∂ω/∂θ̇_r = −∂ω/∂θ̇_l
  Mat54<T> S = Mat54<T>::Zero();
  S(0, 0) = hv * c + p.d * hw * s;
  S(0, 1) = hv * c - p.d * hw * s;
  S(1, 0) = hv * s - p.d * hw * c;
  S(1, 1) = hv * s + p.d * hw * c;
  S(2, 0) = -hw;
  S(2, 1) = hw;
  S(3, 2) = T(1);
  S(4, 3) = T(1);
  return S;
}

/// Platform forward speed V and yaw rate ω from the wheel rates.
template <typename T>
Vec2<T> PlatformTwist(const ModelParameters<T>& p, const Vec4<T>& v) {
  return Vec2<T>(p.r * (v[kWheelLeft] + v[kWheelRight]) / T(2),
                 p.r * (v[kWheelRight] - v[kWheelLeft]) / (T(2) * p.b));
}

/// Ṡ(q, q̇) v (5): the part of q̈ that does not depend on v̇.
template <typename T>
Vec5<T> VelocityMapRateTimesV(const ModelParameters<T>& p, const Vec5<T>& q, const Vec4<T>& v) {
  using std::cos;
  using std::sin;
  const Vec2<T> tw = PlatformTwist(p, v);
  const T V = tw[0], w = tw[1];
  const T c = cos(q[kPhi]), s = sin(q[kPhi]);
  Vec5<T> out = Vec5<T>::Zero();
  out[0] = -V * w * s - p.d * w * w * c;
  out[1] = V * w * c - p.d * w * w * s;
  return out;
}

/// Inertia matrix M(q) (5×5), symmetric positive definite:
///   T = ½ q̇ᵀ M q̇ = ½ m (ẋ² + ẏ²) + ½ J0 φ̇² + ½ Iψ ψ̇² + ½ I2 θ̇2²
///       + K [−sin θ2 θ̇2 (ẋ cos ψ + ẏ sin ψ) + cos θ2 ψ̇ (−ẋ sin ψ + ẏ cos ψ)],
/// m = m0 + m1 + m2, ψ = φ + θ1, K = m2 l2/2, I2 = J2 + m2 l2²/4, Iψ = J1 + I2 cos² θ2.
template <typename T>
Mat5<T> InertiaMatrix(const ModelParameters<T>& p, const Vec5<T>& q) {
  using std::cos;
  using std::sin;
  const T m = p.m0 + p.m1 + p.m2;
  const T a = p.l2 / T(2);
  const T K = p.m2 * a;
  const T I2 = p.J2 + p.m2 * a * a;
  const T psi = q[kPhi] + q[kTheta1];
  const T cp = cos(psi), sp = sin(psi), c2 = cos(q[kTheta2]), s2 = sin(q[kTheta2]);
  const T Ipsi = p.J1 + I2 * c2 * c2;
  Mat5<T> M = Mat5<T>::Zero();
  M(0, 0) = m;
  M(1, 1) = m;
  M(0, 2) = M(2, 0) = M(0, 3) = M(3, 0) = -K * c2 * sp;
  M(1, 2) = M(2, 1) = M(1, 3) = M(3, 1) = K * c2 * cp;
  M(0, 4) = M(4, 0) = -K * s2 * cp;
  M(1, 4) = M(4, 1) = -K * s2 * sp;
  M(2, 2) = p.J0 + Ipsi;
  M(2, 3) = M(3, 2) = Ipsi;
  M(3, 3) = Ipsi;
  M(4, 4) = I2;
  return M;
}

/// Coriolis and centrifugal vector c(q, q̇) = C(q, q̇) q̇ (5), from Lagrange's equations of T:
///   c_x = −K cos θ2 cos ψ (θ̇2² + ψ̇²) + 2K sin θ2 sin ψ ψ̇ θ̇2
///   c_y = −K cos θ2 sin ψ (θ̇2² + ψ̇²) − 2K sin θ2 cos ψ ψ̇ θ̇2
///   c_φ = c_θ1 = −2 I2 cos θ2 sin θ2 θ̇2 ψ̇,   c_θ2 = I2 cos θ2 sin θ2 ψ̇².
template <typename T>
Vec5<T> CoriolisVector(const ModelParameters<T>& p, const Vec5<T>& q, const Vec5<T>& qd) {
  using std::cos;
  using std::sin;
  const T a = p.l2 / T(2);
  const T K = p.m2 * a;
  const T I2 = p.J2 + p.m2 * a * a;
  const T psi = q[kPhi] + q[kTheta1];
  const T cp = cos(psi), sp = sin(psi), c2 = cos(q[kTheta2]), s2 = sin(q[kTheta2]);
  const T psid = qd[kPhi] + qd[kTheta1];
  const T t2d = qd[kTheta2];
  const T sq = t2d * t2d + psid * psid;
  Vec5<T> c;
  c[0] = -K * c2 * cp * sq + T(2) * K * s2 * sp * psid * t2d;
  c[1] = -K * c2 * sp * sq - T(2) * K * s2 * cp * psid * t2d;
  c[2] = T(-2) * I2 * c2 * s2 * t2d * psid;
  c[3] = c[2];
  c[4] = I2 * c2 * s2 * psid * psid;
  return c;
}

/// Gravity vector G(q) = ∂U/∂q (5), U = m2 g (l1 + l2/2 sin θ2).
template <typename T>
Vec5<T> GravityVector(const ModelParameters<T>& p, const Vec5<T>& q) {
  using std::cos;
  Vec5<T> G = Vec5<T>::Zero();
  G[kTheta2] = p.m2 * p.g * (p.l2 / T(2)) * cos(q[kTheta2]);
  return G;
}

/// Task coordinates X(q) = [x_a, y_a, x_c, y_c]:
///   x_a = x_c + l2 cos θ2 cos ψ,  y_a = y_c + l2 cos θ2 sin ψ.
template <typename T>
Vec4<T> TaskPosition(const ModelParameters<T>& p, const Vec5<T>& q) {
  using std::cos;
  using std::sin;
  const T psi = q[kPhi] + q[kTheta1];
  const T reach = p.l2 * cos(q[kTheta2]);
  return Vec4<T>(q[kXc] + reach * cos(psi), q[kYc] + reach * sin(psi), q[kXc], q[kYc]);
}

/// X(q), J(q) and J̇(q, v) v together, sharing the trigonometry (the controller needs all
/// three each step): adrc_runtime::ComputeTaskKinematics (adrc_runtime/nominal_model.h), the
/// one implementation of X, J and J̇ v. With ψ = φ + θ1, ρ = l2 cos θ2:
///   J = [S_xy + ∂(x_a, y_a)/∂ψ S_φ, ∂(x_a, y_a)/∂θ1, ∂(x_a, y_a)/∂θ2 ; S_xy, 0, 0]
///       with ∂(x_a, y_a)/∂ψ = ρ (−sin ψ, cos ψ), ∂(x_a, y_a)/∂θ2 = −l2 sin θ2 (cos ψ, sin ψ),
///       S_xy, S_φ the platform rows of S(q) (wheel columns only);
///   J̇ v = Ṡ_xy v + l2 [−cos θ2 (θ̇2² + ψ̇²) (cos ψ, sin ψ) + 2 sin θ2 θ̇2 ψ̇ (sin ψ, −cos ψ)]
///       on the end-effector rows, Ṡ_xy v on the platform rows.
template <typename T>
struct TaskKinematics {
  Vec4<T> position;               ///< X(q)
  Mat4<T> jacobian;               ///< J(q)
  Vec4<T> jacobian_rate_times_v;  ///< J̇ v
};

template <typename T>
TaskKinematics<T> ComputeTaskKinematics(const ModelParameters<T>& p, const Vec5<T>& q,
                                        const Vec4<T>& v, const ConfigurationTrig<T>& trig) {
  TaskKinematics<T> k;
  adrc_runtime::ComputeTaskKinematics(p, q, v, trig, k.position, k.jacobian,
                                      k.jacobian_rate_times_v);
  return k;
}

template <typename T>
TaskKinematics<T> ComputeTaskKinematics(const ModelParameters<T>& p, const Vec5<T>& q,
                                        const Vec4<T>& v) {
  return ComputeTaskKinematics(p, q, v, ComputeTrig(q));
}

/// Task Jacobian J(q) (4×4): Ẋ = J v (ComputeTaskKinematics' J).
///   |det J| = (r² d / 2b) · l2² |sin θ2 cos θ2|: singular at θ2 = 0 and θ2 = ±90° (arm vertical).
template <typename T>
Mat4<T> TaskJacobian(const ModelParameters<T>& p, const Vec5<T>& q) {
  return ComputeTaskKinematics(p, q, Vec4<T>::Zero().eval()).jacobian;
}

/// J̇(q, v) v (4): the task acceleration at v̇ = 0, so that Ẍ = J v̇ + J̇ v
/// (ComputeTaskKinematics' J̇ v).
template <typename T>
Vec4<T> TaskJacobianRateTimesV(const ModelParameters<T>& p, const Vec5<T>& q, const Vec4<T>& v) {
  return ComputeTaskKinematics(p, q, v).jacobian_rate_times_v;
}

/// The reduced (constraint-free) dynamics in v: Mr v̇ + h = τ + J_aᵀ F.
template <typename T>
struct ReducedDynamics {
  Mat4<T> mass;  ///< Mr = Sᵀ M S (4×4, SPD)
  Vec4<T> bias;  ///< h = Sᵀ (M Ṡ v + c) + Sᵀ G + F_v v (4)
};

/// Reference implementation straight from the definition (full 5×5 M, S, c): slow, used by
/// the tests to check the fast body-frame form below.
template <typename T>
ReducedDynamics<T> ComputeReducedDynamicsReference(const ModelParameters<T>& p, const Vec5<T>& q,
                                                   const Vec4<T>& v) {
  const Mat54<T> S = VelocityMap(p, q);
  const Mat5<T> M = InertiaMatrix(p, q);
  const Vec5<T> qd = S * v;
  const Eigen::Matrix<T, 4, 5> StM = S.transpose() * M;
  ReducedDynamics<T> out;
  out.mass.noalias() = StM * S;
  out.bias.noalias() = StM * VelocityMapRateTimesV(p, q, v);
  out.bias.noalias() += S.transpose() * (CoriolisVector(p, q, qd) + GravityVector(p, q));
  for (int i = 0; i < 4; ++i) out.bias[i] += p.viscous[static_cast<std::size_t>(i)] * v[i];
  return out;
}

/// The parameter products ComputeReducedDynamics needs (m = m0 + m1 + m2, a = l2/2, K = m2 a,
/// I2 = J2 + m2 a², hv = r/2, hw = r/2b and the constant factors of its products), computed
/// once per parameter set (adrc_runtime/nominal_model.h).
using adrc_runtime::ReducedDynamicsConstants;

/// The same quantities, fast: Mr and h do not depend on (x_c, y_c, φ) (the plane's translations
/// and rotations are symmetries), so they are evaluated in the platform frame (φ = 0, ψ = θ1)
/// and in quasi-velocities w = [V, ω, θ̇1, θ̇2] = T v, T = [r/2 r/2 0 0; −r/2b r/2b 0 0; 0 0 1 0;
/// 0 0 0 1], where S_w = ∂q̇/∂w at φ = 0 is constant and sparse:
///   Mr_w = S_wᵀ M S_w,   h_w = S_wᵀ (M Ṡ_w w + c + G),   Mr = Tᵀ Mr_w T,  h = Tᵀ h_w + F_v v.
/// Only sin/cos of θ1 and θ2 are needed. If `force_body` is given (the end-effector force in
/// the platform frame, F_b = R(φ)ᵀ F), also returns J_aᵀ F in `force_torque`. `k` holds the
/// products of p alone (ReducedDynamicsConstants(p)); the hot paths compute it once per run.
/// The body is adrc_runtime::ComputeReducedDynamics and EndEffectorForceTorque
/// (adrc_runtime/nominal_model.h), shared with the deployed controller.
template <typename T>
ReducedDynamics<T> ComputeReducedDynamics(const ModelParameters<T>& p,
                                          const ReducedDynamicsConstants<T>& k,
                                          const ConfigurationTrig<T>& trig, const Vec4<T>& v,
                                          const Vec2<T>* force_body = nullptr,
                                          Vec4<T>* force_torque = nullptr) {
  ReducedDynamics<T> out;
  adrc_runtime::ComputeReducedDynamics(p, k, trig, v, out.mass, out.bias);
  if (force_body != nullptr && force_torque != nullptr) {
    adrc_runtime::EndEffectorForceTorque(p, k, trig, (*force_body)[0], (*force_body)[1],
                                         *force_torque);
  }
  return out;
}

/// The same with the constants of p computed here.
template <typename T>
ReducedDynamics<T> ComputeReducedDynamics(const ModelParameters<T>& p,
                                          const ConfigurationTrig<T>& trig, const Vec4<T>& v,
                                          const Vec2<T>* force_body = nullptr,
                                          Vec4<T>* force_torque = nullptr) {
  return ComputeReducedDynamics(p, ReducedDynamicsConstants<T>(p), trig, v, force_body,
                                force_torque);
}

/// Convenience form: q in, optional world-frame force.
template <typename T>
ReducedDynamics<T> ComputeReducedDynamics(const ModelParameters<T>& p, const Vec5<T>& q,
                                          const Vec4<T>& v, const Vec2<T>* force = nullptr,
                                          Vec4<T>* force_torque = nullptr) {
  const ConfigurationTrig<T> trig = ComputeTrig(q);
  if (force == nullptr) return ComputeReducedDynamics(p, trig, v);
  const Vec2<T> fb(trig.cphi * (*force)[0] + trig.sphi * (*force)[1],
                   -trig.sphi * (*force)[0] + trig.cphi * (*force)[1]);
  return ComputeReducedDynamics(p, trig, v, &fb, force_torque);
}

/// Generalized force J_aᵀ F (4) of a horizontal force F = [F_x, F_y] on the end effector.
template <typename T>
Vec4<T> EndEffectorForceToJointTorque(const Mat4<T>& J, const Vec2<T>& force) {
  return J.template topRows<2>().transpose() * force;
}

/// Kinetic energy ½ q̇ᵀ M q̇ [J] and potential energy m2 g (l1 + l2/2 sin θ2) [J].
template <typename T>
T KineticEnergy(const ModelParameters<T>& p, const Vec5<T>& q, const Vec4<T>& v) {
  const Vec5<T> qd = VelocityMap(p, q) * v;
  return T(0.5) * qd.dot(InertiaMatrix(p, q) * qd);
}

template <typename T>
T PotentialEnergy(const ModelParameters<T>& p, const Vec5<T>& q) {
  using std::sin;
  return p.m2 * p.g * (p.l1 + p.l2 / T(2) * sin(q[kTheta2]));
}

}  // namespace adrc
