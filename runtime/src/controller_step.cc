// The real-time part of adrc_runtime::Controller: Reset() and Step() with the nominal model,
// the observers, fal, the fuzzy scheduler and the feedback linearization. Kept in its own
// translation unit so that its code size can be measured alone (bench/runtime_controller_bench.cc).
//
// Bit-exact agreement with the workbench. Every formula is the workbench's, written in the same
// operation order (src/model/mobile_manipulator.h, src/control/*.{h,cc}). Where the workbench
// uses an Eigen 3.4 fixed-size product or reduction, the summation order is the one Eigen's
// evaluators use on x86-64 with SSE2 (2-double packets), established by comparing bit patterns
// on random inputs:
//   A·x, A·B (column-major lhs):  Σ_k sequentially, ((p0 + p1) + p2) + p3
//   Aᵀ·x, Aᵀ·B (transposed lhs):  (p0 + p2) + (p1 + p3)   (packet of 2, then horizontal add)
//   trace, sum of 16 products:    pairwise halves, (d0 + d1) + (d2 + d3), …
//   4×4 determinant:              Eigen's cofactor expansion by 2×2 minors (Determinant.h)
//   LLT (unblocked, dynamic blocks) and its two unrolled triangular solves: see Cholesky4().
// With AVX or FMA enabled Eigen's orders change and the agreement becomes rounding-level.

#include <algorithm>
#include <cmath>
#include <limits>

#include "adrc_runtime/characteristic_quartic.h"
#include "adrc_runtime/controller.h"
#include "adrc_runtime/fast_power.h"
#include "adrc_runtime/fast_sincos.h"

namespace adrc_runtime {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Sum of 4 terms in Eigen's transposed-product order.
inline double SumPacketOrder(double p0, double p1, double p2, double p3) {
  return (p0 + p2) + (p1 + p3);
}

// Han's fal (eq. 13) with the precomputed slope δ^(θ−1) (src/control/fal.h).
inline double Fal(double xi, double theta, double delta, double slope) {
  const double a = std::abs(xi);
  if (a <= delta) return xi * slope;
  const double m = FastPower(a, theta);
  return xi > 0 ? m : -m;
}

// Smallest singular value of J (src/control/feedback_linearization.cc): the smallest root of
// det(λI − JᵀJ) = λ⁴ − e1 λ³ + e2 λ² − e3 λ + e4 by Laguerre's method from λ = 0.
double SmallestSingularValue(const double J[4][4]) {
  double G[4][4];
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      G[i][j] = SumPacketOrder(J[0][i] * J[0][j], J[1][i] * J[1][j], J[2][i] * J[2][j],
                               J[3][i] * J[3][j]);
    }
  }
  double G2[4][4];
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      G2[i][j] = G[i][0] * G[0][j] + G[i][1] * G[1][j] + G[i][2] * G[2][j] + G[i][3] * G[3][j];
    }
  }
  const double p1 = (G[0][0] + G[1][1]) + (G[2][2] + G[3][3]);
  const double p2 = (G2[0][0] + G2[1][1]) + (G2[2][2] + G2[3][3]);
  // tr(G³) = Σ (G²)_ij G_ji, the 16 terms in column-major order, summed in pairwise halves.
  double t[16];
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) t[j * 4 + i] = G2[i][j] * G[j][i];
  }
  const double p3 = (((t[0] + t[1]) + (t[2] + t[3])) + ((t[4] + t[5]) + (t[6] + t[7]))) +
                    (((t[8] + t[9]) + (t[10] + t[11])) + ((t[12] + t[13]) + (t[14] + t[15])));
  const double e1 = p1;
  const double e2 = 0.5 * (e1 * p1 - p2);
  const double e3 = (e2 * p1 - e1 * p2 + p3) / 3.0;
  // det J by 2×2 minors of the first two columns (Eigen's determinant_impl<4>).
  auto det2 = [&](int i0, int i1) { return J[i0][0] * J[i1][1] - J[i1][0] * J[i0][1]; };
  auto det3 = [&](int i0, double d0, int i1, double d1, int i2, double d2) {
    return J[i0][2] * d0 + (-J[i1][2] * d1 + J[i2][2] * d2);
  };
  const double d2_01 = det2(0, 1), d2_02 = det2(0, 2), d2_03 = det2(0, 3);
  const double d2_12 = det2(1, 2), d2_13 = det2(1, 3), d2_23 = det2(2, 3);
  const double d3_0 = det3(1, d2_23, 2, d2_13, 3, d2_12);
  const double d3_1 = det3(0, d2_23, 2, d2_03, 3, d2_02);
  const double d3_2 = det3(0, d2_13, 1, d2_03, 3, d2_01);
  const double d3_3 = det3(0, d2_12, 1, d2_02, 2, d2_01);
  const double det = (-J[0][3] * d3_0 + J[1][3] * d3_1) + (-J[2][3] * d3_2 + J[3][3] * d3_3);
  const double e4 = det * det;
  return std::sqrt(std::max(SmallestRootOfCharacteristicQuartic(e1, e2, e3, e4), 0.0));
}

// Solves A x = b for the SPD A (lower triangle read) as Eigen's LLT<Matrix4d>::solve does:
// the unblocked in-place Cholesky (stops, leaving the rest of A as is, at the first pivot
// ≤ 0, like Eigen), then L y = b and Lᵀ x = y with Eigen's unrolled triangular solvers
// (forward: the dot products summed as t0 + (t1 + t2); backward: (t0 + t1) + t2).
void Cholesky4Solve(double a[4][4], const double b[4], double x[4]) {
  for (int k = 0; k < 4; ++k) {
    double x_kk = a[k][k];
    if (k > 0) {
      double norm2 = a[k][0] * a[k][0];
      for (int j = 1; j < k; ++j) norm2 += a[k][j] * a[k][j];
      x_kk -= norm2;
    }
    if (x_kk <= 0.0) break;
    a[k][k] = x_kk = std::sqrt(x_kk);
    if (k > 0) {
      for (int i = k + 1; i < 4; ++i) {
        double dot = a[i][0] * a[k][0];
        for (int j = 1; j < k; ++j) dot += a[i][j] * a[k][j];
        a[i][k] -= dot;
      }
    }
    for (int i = k + 1; i < 4; ++i) a[i][k] /= x_kk;
  }
  double y[4];
  y[0] = b[0] / a[0][0];
  y[1] = (b[1] - a[1][0] * y[0]) / a[1][1];
  y[2] = (b[2] - (a[2][0] * y[0] + a[2][1] * y[1])) / a[2][2];
  y[3] = (b[3] - (a[3][0] * y[0] + (a[3][1] * y[1] + a[3][2] * y[2]))) / a[3][3];
  x[3] = y[3] / a[3][3];
  x[2] = (y[2] - a[3][2] * x[3]) / a[2][2];
  x[1] = (y[1] - (a[2][1] * x[2] + a[3][1] * x[3])) / a[1][1];
  x[0] = (y[0] - ((a[1][0] * x[1] + a[2][0] * x[2]) + a[3][0] * x[3])) / a[0][0];
}

// src/model/small_linear_solve.h SolveSpd4: Cholesky A = L Lᵀ on the lower triangle.
void SolveSpd4(const double A[4][4], const double b[4], double x[4]) {
  double L[4][4] = {};
  double inv_diag[4];
  for (int j = 0; j < 4; ++j) {
    double diag = A[j][j];
    for (int k = 0; k < j; ++k) diag -= L[j][k] * L[j][k];
    L[j][j] = std::sqrt(diag);
    inv_diag[j] = 1.0 / L[j][j];
    for (int i = j + 1; i < 4; ++i) {
      double sum = A[i][j];
      for (int k = 0; k < j; ++k) sum -= L[i][k] * L[j][k];
      L[i][j] = sum * inv_diag[j];
    }
  }
  double y[4];
  for (int i = 0; i < 4; ++i) {
    double sum = b[i];
    for (int k = 0; k < i; ++k) sum -= L[i][k] * y[k];
    y[i] = sum * inv_diag[i];
  }
  for (int i = 3; i >= 0; --i) {
    double sum = y[i];
    for (int k = i + 1; k < 4; ++k) sum -= L[k][i] * x[k];
    x[i] = sum * inv_diag[i];
  }
}

// y = A x with A column-major-evaluated: Σ_k sequentially.
inline void MatVec(const double A[4][4], const double x[4], double y[4]) {
  for (int i = 0; i < 4; ++i) {
    y[i] = A[i][0] * x[0] + A[i][1] * x[1] + A[i][2] * x[2] + A[i][3] * x[3];
  }
}

}  // namespace

void Controller::Prepare(const Measurement& m, Point* pt) const noexcept {
  const ModelParams& p = model_;
  const double* q = m.q.data();
  const double* v = m.v.data();
  // ComputeTrig.
  double cphi, sphi, c1, s1, c2, s2;
  FastSinCos(q[2], &sphi, &cphi);
  FastSinCos(q[3], &s1, &c1);
  FastSinCos(q[4], &s2, &c2);
  const double cp = cphi * c1 - sphi * s1;  // cos ψ, ψ = φ + θ1
  const double sp = sphi * c1 + cphi * s1;  // sin ψ
  // ComputeTaskKinematics: X, J, J̇ v.
  const double hv = p.r / 2.0, hw = p.r / (2.0 * p.b);
  const double reach = p.l2 * c2;
  pt->position[0] = q[0] + reach * cp;
  pt->position[1] = q[1] + reach * sp;
  pt->position[2] = q[0];
  pt->position[3] = q[1];
  const double sx[2] = {hv * cphi + p.d * hw * sphi, hv * cphi - p.d * hw * sphi};
  const double sy[2] = {hv * sphi - p.d * hw * cphi, hv * sphi + p.d * hw * cphi};
  const double sw[2] = {-hw, hw};
  const double dxa_dpsi = -reach * sp, dya_dpsi = reach * cp;
  const double dxa_dt2 = -p.l2 * s2 * cp, dya_dt2 = -p.l2 * s2 * sp;
  double(&J)[4][4] = pt->jacobian;
  for (int c = 0; c < 2; ++c) {
    J[0][c] = sx[c] + dxa_dpsi * sw[c];
    J[1][c] = sy[c] + dya_dpsi * sw[c];
    J[2][c] = sx[c];
    J[3][c] = sy[c];
  }
  J[0][2] = dxa_dpsi;
  J[1][2] = dya_dpsi;
  J[0][3] = dxa_dt2;
  J[1][3] = dya_dt2;
  J[2][2] = J[2][3] = J[3][2] = J[3][3] = 0.0;
  {
    const double V = hv * (v[0] + v[1]);
    const double w = hw * (v[1] - v[0]);
    const double psid = w + v[2];
    const double t2d = v[3];
    const double sq = t2d * t2d + psid * psid;
    const double ax_c = -V * w * sphi - p.d * w * w * cphi;
    const double ay_c = V * w * cphi - p.d * w * w * sphi;
    const double ax = p.l2 * (-c2 * cp * sq + 2.0 * s2 * sp * t2d * psid);
    const double ay = p.l2 * (-c2 * sp * sq - 2.0 * s2 * cp * t2d * psid);
    pt->jrv[0] = ax_c + ax;
    pt->jrv[1] = ay_c + ay;
    pt->jrv[2] = ax_c;
    pt->jrv[3] = ay_c;
  }
  MatVec(J, v, pt->velocity);
  // ComputeReducedDynamics (body frame, quasi-velocities w = [V, ω, θ̇1, θ̇2]).
  {
    const double mt = p.m0 + p.m1 + p.m2;
    const double a = p.l2 / 2.0;
    const double K = p.m2 * a;
    const double I2 = p.J2 + p.m2 * a * a;
    const double Ipsi = p.J1 + I2 * c2 * c2;
    const double V = hv * (v[0] + v[1]);
    const double w = hw * (v[1] - v[0]);
    const double psid = w + v[2];
    const double t2d = v[3];
    const double d = p.d;
    const double Mxpsi = -K * c2 * s1, Mypsi = K * c2 * c1;
    const double Mxt2 = -K * s2 * c1, Myt2 = -K * s2 * s1;
    double Mw[4][4];
    Mw[0][0] = mt;
    Mw[0][1] = Mxpsi;
    Mw[0][2] = Mxpsi;
    Mw[0][3] = Mxt2;
    Mw[1][1] = d * d * mt + 2.0 * d * Mypsi + p.J0 + Ipsi;
    Mw[1][2] = d * Mypsi + Ipsi;
    Mw[1][3] = d * Myt2;
    Mw[2][2] = Ipsi;
    Mw[2][3] = 0.0;
    Mw[3][3] = I2;
    const double ax0 = -d * w * w, ay0 = V * w;
    const double sq = t2d * t2d + psid * psid;
    const double cx = -K * c2 * c1 * sq + 2.0 * K * s2 * s1 * psid * t2d;
    const double cy = -K * c2 * s1 * sq - 2.0 * K * s2 * c1 * psid * t2d;
    const double cpsi = -2.0 * I2 * c2 * s2 * t2d * psid;
    const double ct2 = I2 * c2 * s2 * psid * psid;
    const double a_x = mt * ax0 + cx;
    const double a_y = mt * ay0 + cy;
    const double a_psi = Mxpsi * ax0 + Mypsi * ay0 + cpsi;
    const double a_t2 = Mxt2 * ax0 + Myt2 * ay0 + ct2 + p.m2 * p.g * a * c2;
    const double hwv[4] = {a_x, d * a_y + a_psi, a_psi, a_t2};
    double(&M)[4][4] = pt->mass;
    const double A00 = Mw[0][0], A01 = Mw[0][1], A11 = Mw[1][1];
    M[0][0] = hv * hv * A00 - 2.0 * hv * hw * A01 + hw * hw * A11;
    M[1][1] = hv * hv * A00 + 2.0 * hv * hw * A01 + hw * hw * A11;
    M[0][1] = M[1][0] = hv * hv * A00 - hw * hw * A11;
    for (int j = 2; j < 4; ++j) {
      M[0][j] = M[j][0] = hv * Mw[0][j] - hw * Mw[1][j];
      M[1][j] = M[j][1] = hv * Mw[0][j] + hw * Mw[1][j];
    }
    M[2][2] = Mw[2][2];
    M[2][3] = M[3][2] = Mw[2][3];
    M[3][3] = Mw[3][3];
    pt->bias[0] = hv * hwv[0] - hw * hwv[1];
    pt->bias[1] = hv * hwv[0] + hw * hwv[1];
    pt->bias[2] = hwv[2];
    pt->bias[3] = hwv[3];
    for (int i = 0; i < 4; ++i) pt->bias[i] += p.viscous[static_cast<std::size_t>(i)] * v[i];
  }
  pt->sigma_min = SmallestSingularValue(J);
}

bool Controller::Torque(const Point& pt, const double u[4], double torque[4],
                        double u_applied[4]) const noexcept {
  const Linearization& lin = gains_.linearization;
  const double(&J)[4][4] = pt.jacobian;
  double rhs[4];
  for (int i = 0; i < 4; ++i) rhs[i] = u[i] - pt.jrv[i];
  double vdot[4];
  const double eps = lin.dls_threshold;
  if (pt.sigma_min < eps) {
    // Damped least squares: v̇ = Jᵀ (J Jᵀ + λ² I)⁻¹ rhs.
    const double ratio = pt.sigma_min / eps;
    const double damping2 = lin.dls_max_damping * lin.dls_max_damping * (1.0 - ratio * ratio);
    double JJt[4][4];
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {
        JJt[i][j] = J[i][0] * J[j][0] + J[i][1] * J[j][1] + J[i][2] * J[j][2] + J[i][3] * J[j][3];
      }
      JJt[i][i] += damping2;
    }
    double y[4];
    Cholesky4Solve(JJt, rhs, y);
    for (int i = 0; i < 4; ++i) {
      vdot[i] = SumPacketOrder(J[0][i] * y[0], J[1][i] * y[1], J[2][i] * y[2], J[3][i] * y[3]);
    }
  } else {
    // J = [Pa A; P 0]: two 2×2 solves by Cramer's rule (SolveTaskJacobian).
    const double det_p = J[2][0] * J[3][1] - J[2][1] * J[3][0];
    const double w0 = (rhs[2] * J[3][1] - J[2][1] * rhs[3]) / det_p;
    const double w1 = (J[2][0] * rhs[3] - rhs[2] * J[3][0]) / det_p;
    const double r0 = rhs[0] - J[0][0] * w0 - J[0][1] * w1;
    const double r1 = rhs[1] - J[1][0] * w0 - J[1][1] * w1;
    const double det_a = J[0][2] * J[1][3] - J[0][3] * J[1][2];
    vdot[0] = w0;
    vdot[1] = w1;
    vdot[2] = (r0 * J[1][3] - J[0][3] * r1) / det_a;
    vdot[3] = (J[0][2] * r1 - r0 * J[1][2]) / det_a;
  }
  MatVec(pt.mass, vdot, torque);
  bool saturated = false;
  for (int i = 0; i < 4; ++i) {
    torque[i] += pt.bias[i];
    const double lim = lin.torque_limit[static_cast<std::size_t>(i)];
    if (torque[i] > lim) {
      torque[i] = lim;
      saturated = true;
    } else if (torque[i] < -lim) {
      torque[i] = -lim;
      saturated = true;
    }
  }
  if (saturated) {
    double net[4];
    for (int i = 0; i < 4; ++i) net[i] = torque[i] - pt.bias[i];
    SolveSpd4(pt.mass, net, vdot);
  }
  MatVec(J, vdot, u_applied);
  for (int i = 0; i < 4; ++i) u_applied[i] += pt.jrv[i];
  return saturated;
}

void Controller::Reset(const Measurement& first) noexcept {
  reset_ = true;
  for (double& u : last_u_applied_) u = 0.0;
  if (status_ != Status::kOk) return;
  Point pt;
  Prepare(first, &pt);
  for (int i = 0; i < 4; ++i) {
    Channel& c = channels_[static_cast<std::size_t>(i)];
    c.z[0] = pt.position[i];
    c.z[1] = pt.velocity[i];
    c.z[2] = 0.0;
  }
}

void Controller::Step(const Measurement& measured, const Reference& ref, Output* out) noexcept {
  if (status_ != Status::kOk) {
    *out = Output{};
    for (auto& z : out->eso) z = {kNaN, kNaN, kNaN};
    out->b1 = out->b2 = {kNaN, kNaN, kNaN, kNaN};
    return;
  }
  if (!reset_) Reset(measured);
  Point pt;
  Prepare(measured, &pt);
  double u[4];
  const ControllerKind kind = gains_.kind;
  if (kind == ControllerKind::kCtcPd) {
    for (int i = 0; i < 4; ++i) {
      const Channel& c = channels_[static_cast<std::size_t>(i)];
      const std::size_t k = static_cast<std::size_t>(i);
      u[i] = ref.acceleration[k] + c.b1 * (ref.position[k] - pt.position[i]) +
             c.b2 * (ref.velocity[k] - pt.velocity[i]);
      out->eso[k] = {kNaN, kNaN, kNaN};
      out->b1[k] = c.b1;
      out->b2[k] = c.b2;
    }
  } else {
    const bool ladrc = kind == ControllerKind::kLadrc;
    const bool fuzzy = kind == ControllerKind::kFuzzyAdrc;
    for (int i = 0; i < 4; ++i) {
      Channel& c = channels_[static_cast<std::size_t>(i)];
      const std::size_t k = static_cast<std::size_t>(i);
      // ESO current estimator (src/control/extended_state_observer.h).
      {
        const double h = gains_.sample_time;
        const double y = pt.position[i], ydot = pt.velocity[i];
        const double u_previous = last_u_applied_[i];
        const double p1 = c.z[0] + h * c.z[1] + 0.5 * h * h * (c.z[2] + c.b0 * u_previous);
        const double p2 = c.z[1] + h * (c.z[2] + c.b0 * u_previous);
        const double p3 = c.z[2];
        const double r1 = y - p1, r2 = ydot - p2;
        c.z[0] = p1 + c.gain[0][0] * r1 + c.gain[0][1] * r2;
        c.z[1] = p2 + c.gain[1][0] * r1 + c.gain[1][1] * r2;
        c.z[2] = p3 + c.gain[2][0] * r1 + c.gain[2][1] * r2;
      }
      out->eso[k] = {c.z[0], c.z[1], c.z[2]};
      if (ladrc) {
        u[i] = (c.b1 * (ref.position[k] - c.z[0]) + c.b2 * (ref.velocity[k] - c.z[1]) +
                ref.acceleration[k] - c.z[2]) /
               c.b0;
        out->b1[k] = kNaN;
        out->b2[k] = kNaN;
        continue;
      }
      const double e1 = ref.position[k] - c.z[0];
      const double e2 = ref.velocity[k] - c.z[1];
      double b1 = c.b1, b2 = c.b2;
      if (fuzzy) {
        // Fuzzy scheduler (src/control/fuzzy_gain_scheduler.h): bilinear in the cell.
        const double x = std::clamp(c.ke * e1, -1.0, 1.0);
        const double yy = std::clamp(c.kec * e2, -1.0, 1.0);
        const int ci = static_cast<int>(x > c.centre[1]) + static_cast<int>(x > c.centre[2]) +
                       static_cast<int>(x > c.centre[3]) + static_cast<int>(x > c.centre[4]) +
                       static_cast<int>(x > c.centre[5]);
        const int ck = static_cast<int>(yy > c.centre[1]) + static_cast<int>(yy > c.centre[2]) +
                       static_cast<int>(yy > c.centre[3]) + static_cast<int>(yy > c.centre[4]) +
                       static_cast<int>(yy > c.centre[5]);
        const double uu = (x - c.centre[ci]) * c.inv_width[ci];
        const double vv = (yy - c.centre[ck]) * c.inv_width[ck];
        const double w00 = (1.0 - uu) * (1.0 - vv);
        const double w10 = uu * (1.0 - vv);
        const double w01 = (1.0 - uu) * vv;
        const double w11 = uu * vv;
        const double db1 = w00 * c.table_b1[ci][ck] + w10 * c.table_b1[ci + 1][ck] +
                           w01 * c.table_b1[ci][ck + 1] + w11 * c.table_b1[ci + 1][ck + 1];
        const double db2 = w00 * c.table_b2[ci][ck] + w10 * c.table_b2[ci + 1][ck] +
                           w01 * c.table_b2[ci][ck + 1] + w11 * c.table_b2[ci + 1][ck + 1];
        b1 = std::max(0.0, b1 + db1);
        b2 = std::max(0.0, b2 + db2);
      }
      u[i] = b1 * Fal(e1, c.fal1_theta, c.fal1_delta, c.fal1_slope) +
             b2 * Fal(e2, c.fal2_theta, c.fal2_delta, c.fal2_slope) - c.z[2];
      if (gains_.feedforward) u[i] += ref.acceleration[k];  // as the workbench: after − z3
      out->b1[k] = b1;
      out->b2[k] = b2;
    }
  }
  double torque[4], u_applied[4];
  out->saturated = Torque(pt, u, torque, u_applied);
  for (int i = 0; i < 4; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    out->torque[k] = torque[i];
    out->u[k] = u[i];
    if (kind != ControllerKind::kCtcPd) last_u_applied_[i] = u_applied[i];
  }
  out->sigma_min = pt.sigma_min;
}

}  // namespace adrc_runtime
