#pragma once
// Small fixed-size solves on the hot path, written out so they compile to straight-line code
// (Eigen's generic fixed-size LLT/LU for 4×4 cost 3–4× more here). Templated on the scalar.

#include <Eigen/Core>
#include <cmath>

namespace adrc {

/// Solves A x = b for a symmetric positive definite 4×4 A by Cholesky (A = L Lᵀ); reads only
/// the lower triangle. The substitutions multiply by the 1 / L_jj the factorization computes
/// (within an ulp of dividing by L_jj). Returns NaN if A is not positive definite.
template <typename T>
Eigen::Matrix<T, 4, 1> SolveSpd4(const Eigen::Matrix<T, 4, 4>& A, const Eigen::Matrix<T, 4, 1>& b) {
  using std::sqrt;
  T L[4][4] = {};
  T inv_diag[4];  // 1 / L_jj: the substitutions multiply (8 divisions fewer on the chain)
  for (int j = 0; j < 4; ++j) {
    T diag = A(j, j);
    for (int k = 0; k < j; ++k) diag -= L[j][k] * L[j][k];
    L[j][j] = sqrt(diag);
    inv_diag[j] = T(1) / L[j][j];
    for (int i = j + 1; i < 4; ++i) {
      T sum = A(i, j);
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
  Eigen::Matrix<T, 4, 1> x;
  for (int i = 3; i >= 0; --i) {
    T sum = y[i];
    for (int k = i + 1; k < 4; ++k) sum -= L[k][i] * x[k];
    x[i] = sum * inv_diag[i];
  }
  return x;
}

}  // namespace adrc
