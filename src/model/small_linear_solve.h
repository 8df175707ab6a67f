#pragma once
// Small fixed-size solves on the hot path on Eigen matrices: the runtime's straight-line
// kernels (adrc_runtime/linear_solve.h; Eigen's generic fixed-size LLT/LU for 4×4 cost 3–4×
// more here). Templated on the scalar.

#include <Eigen/Core>

#include "adrc_runtime/linear_solve.h"

namespace adrc {

/// Solves A x = b for a symmetric positive definite 4×4 A by Cholesky (A = L Lᵀ); reads only
/// the lower triangle. The substitutions multiply by the 1 / L_jj the factorization computes
/// (within an ulp of dividing by L_jj). Returns NaN if A is not positive definite.
template <typename T>
Eigen::Matrix<T, 4, 1> SolveSpd4(const Eigen::Matrix<T, 4, 4>& A, const Eigen::Matrix<T, 4, 1>& b) {
  Eigen::Matrix<T, 4, 1> x;
  adrc_runtime::SolveSpd4<T>(A, b, x);
  return x;
}

}  // namespace adrc
