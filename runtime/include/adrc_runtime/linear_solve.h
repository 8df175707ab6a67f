#pragma once
// The small linear solves of the controller, written out so that they compile to straight-line
// code (Eigen's generic fixed-size LLT/LU for 4×4 cost 3–4× more) and give the same bits in the
// workbench (Eigen matrices of double, Lanes<K>) and in the runtime (plain arrays). Matrices
// are read as A(i, j), vectors as b[i]; x is written as x[i]. Templated on the scalar T.
//
//   SolveSpd4:             A x = b, A (4×4) symmetric positive definite, A = L Lᵀ (Cholesky,
//                          lower triangle read); the substitutions multiply by the 1 / L_jj the
//                          factorization computes (within an ulp of dividing by L_jj); NaN if
//                          A is not positive definite.
//   SolveSpd4AsEigenLlt:   the same solve in the operation order of Eigen 3.4's
//                          LLT<Matrix4d>::solve on x86-64 with SSE2 (the damped inverse of the
//                          torque law used it): the unblocked in-place Cholesky (stops at the
//                          first pivot ≤ 0, leaving the rest as is, like Eigen), then L y = b
//                          and Lᵀ x = y with Eigen's unrolled triangular solvers (forward: the
//                          dot products summed t0 + (t1 + t2); backward: (t0 + t1) + t2).
//                          Checked bit for bit against Eigen in
//                          tests/control/feedback_linearization_test.cc (DampedTaskAcceleration).
//   SolveTaskJacobian:     J x = b for the task Jacobian's block structure J(2:3, 2:3) = 0:
//                          J = [Pa A; P 0] (rows x_a, y_a, x_c, y_c; columns wheels, joints),
//                          two 2×2 solves by Cramer's rule.
//
// C++17, standard library only.

#include <cmath>

namespace adrc_runtime {

template <typename T, typename A, typename B, typename X>
void SolveSpd4(const A& a, const B& b, X& x) {
  using std::sqrt;
  T L[4][4] = {};
  T inv_diag[4];  // 1 / L_jj: the substitutions multiply (8 divisions fewer on the chain)
  for (int j = 0; j < 4; ++j) {
    T diag = a(j, j);
    for (int k = 0; k < j; ++k) diag -= L[j][k] * L[j][k];
    L[j][j] = sqrt(diag);
    inv_diag[j] = T(1) / L[j][j];
    for (int i = j + 1; i < 4; ++i) {
      T sum = a(i, j);
      for (int k = 0; k < j; ++k) sum -= L[i][k] * L[j][k];
      L[i][j] = sum * inv_diag[j];
    }
  }
  T y[4];
  for (int i = 0; i < 4; ++i) {
    T sum = b[i];
    for (int k = 0; k < i; ++k) sum -= L[i][k] * y[k];
    y[i] = sum * inv_diag[i];
  }
  for (int i = 3; i >= 0; --i) {
    T sum = y[i];
    for (int k = i + 1; k < 4; ++k) sum -= L[k][i] * x[k];
    x[i] = sum * inv_diag[i];
  }
}

/// `a` (SPD, lower triangle read) is overwritten by the factorization.
template <typename T, typename B, typename X>
void SolveSpd4AsEigenLlt(T a[4][4], const B& b, X& x) {
  using std::sqrt;
  for (int k = 0; k < 4; ++k) {
    T x_kk = a[k][k];
    if (k > 0) {
      T norm2 = a[k][0] * a[k][0];
      for (int j = 1; j < k; ++j) norm2 += a[k][j] * a[k][j];
      x_kk -= norm2;
    }
    if (x_kk <= T(0.0)) break;
    a[k][k] = x_kk = sqrt(x_kk);
    if (k > 0) {
      for (int i = k + 1; i < 4; ++i) {
        T dot = a[i][0] * a[k][0];
        for (int j = 1; j < k; ++j) dot += a[i][j] * a[k][j];
        a[i][k] -= dot;
      }
    }
    for (int i = k + 1; i < 4; ++i) a[i][k] /= x_kk;
  }
  T y[4];
  y[0] = b[0] / a[0][0];
  y[1] = (b[1] - a[1][0] * y[0]) / a[1][1];
  y[2] = (b[2] - (a[2][0] * y[0] + a[2][1] * y[1])) / a[2][2];
  y[3] = (b[3] - (a[3][0] * y[0] + (a[3][1] * y[1] + a[3][2] * y[2]))) / a[3][3];
  x[3] = y[3] / a[3][3];
  x[2] = (y[2] - a[3][2] * x[3]) / a[2][2];
  x[1] = (y[1] - (a[2][1] * x[2] + a[3][1] * x[3])) / a[1][1];
  x[0] = (y[0] - ((a[1][0] * x[1] + a[2][0] * x[2]) + a[3][0] * x[3])) / a[0][0];
}

template <typename T, typename J, typename B, typename X>
void SolveTaskJacobian(const J& j, const B& b, X& x) {
  const T det_p = j(2, 0) * j(3, 1) - j(2, 1) * j(3, 0);
  const T w0 = (b[2] * j(3, 1) - j(2, 1) * b[3]) / det_p;
  const T w1 = (j(2, 0) * b[3] - b[2] * j(3, 0)) / det_p;
  const T r0 = b[0] - j(0, 0) * w0 - j(0, 1) * w1;
  const T r1 = b[1] - j(1, 0) * w0 - j(1, 1) * w1;
  const T det_a = j(0, 2) * j(1, 3) - j(0, 3) * j(1, 2);
  x[0] = w0;
  x[1] = w1;
  x[2] = (r0 * j(1, 3) - j(0, 3) * r1) / det_a;
  x[3] = (j(0, 2) * r1 - r0 * j(1, 2)) / det_a;
}

}  // namespace adrc_runtime
