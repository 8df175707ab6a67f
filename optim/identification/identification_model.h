#pragma once
// The residuals of model identification, templated on the scalar so that `double` (reports,
// tests) and `ceres::Jet` (automatic differentiation) run the same code. Ceres-free.
//
// Equation error (inverse dynamics), per equation k (docs/identification.md §3): the reduced
// dynamics Mr v̇ + h + τ_c − τ − J_aᵀF = 0, filtered with the Savitzky–Golay kernel w_j of the
// window (differentiator.h) and evaluated on every log interval j by the midpoint rule:
//
//   r_dyn,k(θ) = Σ_j w_j [ Mr(q_j; θ) a_j + h(q_j, v_j; θ) − J_a(q_j; θ)ᵀ F_j ]
//                + F_c ⊙ Σ_j w_j tanh(v_j / v_ε) − τ̄_k,        τ̄_k = Σ_j w_j τ_j
//
// (4 components: θ̇_l, θ̇_r, θ̇1, θ̇2) with q_j, v_j the interval midpoints, a_j = Δv_j/Δt_j the
// interval's mean acceleration (exact: Δv = ∫ v̇ dt) and τ_j, F_j the inputs on the interval.
// For constant Mr the first term is Mr times the Savitzky–Golay derivative of v; in general
// the error is O(Δt²) per interval whatever the window length. If the geometry r, b, d is
// identified, three kinematic components are appended:
//
//   r_kin,k(θ) = Σ_j w_j [ Δ(x_c, y_c, φ)_j / Δt_j − S_{1:3}(q_j; r, b, d) v_j ]
//
// Output error (simulation), per segment: the reduced state z = (φ, θ1, θ2, v) (Mr and h do not
// depend on x_c, y_c; φ enters only through the world-to-body rotation of F) follows
//
//   φ̇ = r (θ̇_r − θ̇_l) / (2b),  θ̇1 = v_3,  θ̇2 = v_4,
//   v̇ = Mr(q; θ)⁻¹ (τ + J_aᵀ F − h(q, v; θ) − F_c ⊙ tanh(v / v_ε)),
//
// integrated by classical RK4 over each log interval with the inputs held (zero-order hold) or
// interpolated linearly, exactly as the simulator integrates the plant (Rk4Step).

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <vector>

#include "optim/identification/identification_parameters.h"
#include "src/model/mobile_manipulator.h"
#include "src/model/small_linear_solve.h"

namespace adrc {

/// One log interval [t_i, t_{i+1}] as the equation-error residual uses it (midpoint values).
struct IntervalSample {
  ConfigurationTrig<double> trig;                  ///< of q_mid
  Vec5<double> q = Vec5<double>::Zero();           ///< (q_i + q_{i+1}) / 2, angles unwrapped
  Vec4<double> v = Vec4<double>::Zero();           ///< (v_i + v_{i+1}) / 2
  Vec4<double> accel = Vec4<double>::Zero();       ///< (v_{i+1} − v_i) / (t_{i+1} − t_i)
  Vec2<double> force_body = Vec2<double>::Zero();  ///< F on the interval in the platform frame
  Eigen::Vector3d platform_rate = Eigen::Vector3d::Zero();  ///< Δ(x_c, y_c, φ) / Δt
  Vec4<double> coulomb_sign = Vec4<double>::Zero();         ///< tanh(v / v_ε)
};

/// One equation of the equation-error problem (built by BuildEquationSamples): the dynamics
/// filtered by the kernel weights w_j over the intervals [first, first + count).
struct EquationSample {
  double t = 0.0;                 ///< centre time [s]
  std::size_t row = 0;            ///< log sample index of the centre
  std::size_t first = 0;          ///< first interval (index into the interval table)
  int count = 0;                  ///< number of intervals
  std::size_t weight_offset = 0;  ///< offset of w_first … into the weight table
  // Kernel averages (Σ_j w_j x_j): the measured side and the values for reports.
  Vec5<double> q = Vec5<double>::Zero();                    ///< q̄
  Vec4<double> v = Vec4<double>::Zero();                    ///< v̄
  Vec4<double> vdot = Vec4<double>::Zero();                 ///< v̇ estimate (Savitzky–Golay)
  Eigen::Vector3d platform_rate = Eigen::Vector3d::Zero();  ///< (ẋ_c, ẏ_c, φ̇) estimate
  Vec4<double> tau = Vec4<double>::Zero();                  ///< τ̄
  Vec2<double> force = Vec2<double>::Zero();                ///< F̄ (world frame)
  Vec4<double> coulomb_basis = Vec4<double>::Zero();        ///< Σ_j w_j tanh(v_j / v_ε)
};

/// The interval and weight tables the equations point into.
struct EquationData {
  std::vector<IntervalSample> intervals;
  std::vector<double> weights;
  std::vector<EquationSample> equations;
};

/// sin/cos of a data configuration, as scalars of type T (no Jet trigonometry needed).
template <typename T>
ConfigurationTrig<T> CastTrig(const ConfigurationTrig<double>& d) {
  return ConfigurationTrig<T>{T(d.cphi), T(d.sphi), T(d.c1),   T(d.s1),
                              T(d.c2),   T(d.s2),   T(d.cpsi), T(d.spsi)};
}

/// Mr a + h − J_aᵀ F of one interval (the model side, without Coulomb friction).
template <typename T>
Vec4<T> IntervalModelTorque(const IdentifiedParameters<T>& p, const IntervalSample& s) {
  const ConfigurationTrig<T> trig = CastTrig<T>(s.trig);
  const Vec4<T> v = s.v.template cast<T>();
  const Vec2<T> fb = s.force_body.template cast<T>();
  Vec4<T> force_torque;
  const ReducedDynamics<T> dyn = ComputeReducedDynamics(p.model, trig, v, &fb, &force_torque);
  return dyn.mass * s.accel.template cast<T>() + dyn.bias - force_torque;
}

/// The model-predicted filtered torque Σ_j w_j (Mr a_j + h_j − J_aᵀF_j) + F_c ⊙ Σ_j w_j
/// tanh(v_j/v_ε) of equation `e` (what τ̄ should be).
template <typename T>
Vec4<T> PredictedTorque(const IdentifiedParameters<T>& p, const EquationData& data,
                        const EquationSample& e) {
  Vec4<T> sum = Vec4<T>::Zero();
  for (int j = 0; j < e.count; ++j) {
    const double w = data.weights[e.weight_offset + static_cast<std::size_t>(j)];
    sum += T(w) * IntervalModelTorque(p, data.intervals[e.first + static_cast<std::size_t>(j)]);
  }
  for (int i = 0; i < 4; ++i)
    sum[i] += p.coulomb[static_cast<std::size_t>(i)] * T(e.coulomb_basis[i]);
  return sum;
}

/// The four dynamic residual components r_dyn = predicted − τ̄ (see the header comment).
template <typename T>
Vec4<T> DynamicsResidual(const IdentifiedParameters<T>& p, const EquationData& data,
                         const EquationSample& e) {
  return PredictedTorque(p, data, e) - e.tau.template cast<T>();
}

/// The three kinematic residual components Σ_j w_j (Δ(x_c, y_c, φ)/Δt − S_{1:3}(q_j) v_j).
template <typename T>
Eigen::Matrix<T, 3, 1> KinematicsResidual(const ModelParameters<T>& p, const EquationData& data,
                                          const EquationSample& e) {
  Eigen::Matrix<T, 3, 1> r = Eigen::Matrix<T, 3, 1>::Zero();
  for (int j = 0; j < e.count; ++j) {
    const IntervalSample& s = data.intervals[e.first + static_cast<std::size_t>(j)];
    const T w(data.weights[e.weight_offset + static_cast<std::size_t>(j)]);
    const T c(s.trig.cphi), sn(s.trig.sphi);
    const Vec2<T> twist = PlatformTwist(p, Vec4<T>(s.v.template cast<T>()));
    const T V = twist[0], om = twist[1];
    r[0] += w * (T(s.platform_rate[0]) - (V * c - p.d * om * sn));
    r[1] += w * (T(s.platform_rate[1]) - (V * sn + p.d * om * c));
    r[2] += w * (T(s.platform_rate[2]) - om);
  }
  return r;
}

/// The point form Mr(q) v̇ + h(q, v) + F_c ⊙ tanh(v/v_ε) − τ − J_aᵀ F at one state (used by the
/// excitation design, where the reference gives v̇ exactly).
template <typename T>
Vec4<T> PointDynamicsResidual(const IdentifiedParameters<T>& p, const Vec5<double>& q,
                              const Vec4<double>& v, const Vec4<double>& vdot,
                              const Vec4<double>& tau, const Vec2<double>& force,
                              double coulomb_velocity) {
  IntervalSample s;
  s.trig = ComputeTrig(q);
  s.q = q;
  s.v = v;
  s.accel = vdot;
  s.force_body << s.trig.cphi * force[0] + s.trig.sphi * force[1],
      -s.trig.sphi * force[0] + s.trig.cphi * force[1];
  Vec4<T> r = IntervalModelTorque(p, s) - tau.template cast<T>();
  for (int i = 0; i < 4; ++i) {
    r[i] += p.coulomb[static_cast<std::size_t>(i)] * T(std::tanh(v[i] / coulomb_velocity));
  }
  return r;
}

/// Reduced simulation state z = (φ, θ1, θ2, θ̇_l, θ̇_r, θ̇1, θ̇2).
template <typename T>
using ReducedState = Eigen::Matrix<T, 7, 1>;

/// ż for the reduced state under torque τ and world-frame end-effector force F.
template <typename T>
ReducedState<T> ReducedDerivative(const IdentifiedParameters<T>& p, const ReducedState<T>& z,
                                  const Vec4<T>& tau, const Vec2<T>& force,
                                  double coulomb_velocity) {
  using std::cos;
  using std::sin;
  using std::tanh;
  ConfigurationTrig<T> trig;
  trig.cphi = cos(z[0]);
  trig.sphi = sin(z[0]);
  trig.c1 = cos(z[1]);
  trig.s1 = sin(z[1]);
  trig.c2 = cos(z[2]);
  trig.s2 = sin(z[2]);
  trig.cpsi = trig.cphi * trig.c1 - trig.sphi * trig.s1;
  trig.spsi = trig.sphi * trig.c1 + trig.cphi * trig.s1;
  const Vec4<T> v = z.template tail<4>();
  const Vec2<T> force_body(trig.cphi * force[0] + trig.sphi * force[1],
                           -trig.sphi * force[0] + trig.cphi * force[1]);
  Vec4<T> force_torque;
  const ReducedDynamics<T> dyn =
      ComputeReducedDynamics(p.model, trig, v, &force_body, &force_torque);
  Vec4<T> rhs = tau + force_torque - dyn.bias;
  for (int i = 0; i < 4; ++i) {
    rhs[i] -= p.coulomb[static_cast<std::size_t>(i)] * tanh(v[i] / T(coulomb_velocity));
  }
  ReducedState<T> dz;
  dz[0] = PlatformTwist(p.model, v)[1];  // φ̇ = ω
  dz[1] = v[2];
  dz[2] = v[3];
  dz.template tail<4>() = SolveSpd4<T>(dyn.mass, rhs);
  return dz;
}

/// One RK4 step of length h; the inputs at the start (τ0, F0) and end (τ1, F1) of the step are
/// interpolated linearly (pass τ1 = τ0, F1 = F0 for a zero-order hold).
template <typename T>
void ReducedRk4Step(const IdentifiedParameters<T>& p, double h, const Vec4<double>& tau0,
                    const Vec4<double>& tau1, const Vec2<double>& force0,
                    const Vec2<double>& force1, double coulomb_velocity, ReducedState<T>* z) {
  const Vec4<T> ta = tau0.template cast<T>();
  const Vec4<T> tm = (0.5 * (tau0 + tau1)).template cast<T>();
  const Vec4<T> tb = tau1.template cast<T>();
  const Vec2<T> fa = force0.template cast<T>();
  const Vec2<T> fm = (0.5 * (force0 + force1)).template cast<T>();
  const Vec2<T> fb = force1.template cast<T>();
  const T hh(h);
  const ReducedState<T> k1 = ReducedDerivative(p, *z, ta, fa, coulomb_velocity);
  const ReducedState<T> k2 =
      ReducedDerivative(p, ReducedState<T>(*z + (T(0.5) * hh) * k1), tm, fm, coulomb_velocity);
  const ReducedState<T> k3 =
      ReducedDerivative(p, ReducedState<T>(*z + (T(0.5) * hh) * k2), tm, fm, coulomb_velocity);
  const ReducedState<T> k4 =
      ReducedDerivative(p, ReducedState<T>(*z + hh * k3), tb, fb, coulomb_velocity);
  *z += (hh / T(6)) * (k1 + T(2) * k2 + T(2) * k3 + k4);
}

}  // namespace adrc
