#pragma once
// The 4×4 products of the controller's hot path on Eigen matrices, in the association Eigen 3.4
// uses for them on double with SSE2 (checked bit for bit in tests/model/small_products_test.cc),
// so that the scalar path keeps its bits and Lanes<K> (simd_lanes.h) gets the same per lane.
// The bodies are the runtime's (adrc_runtime/small_matrix.h, which lists the orders); these
// return Eigen matrices.

#include <Eigen/Core>

#include "adrc_runtime/small_matrix.h"

namespace adrc {

template <typename T>
Eigen::Matrix<T, 4, 1> MatVec4(const Eigen::Matrix<T, 4, 4>& a, const Eigen::Matrix<T, 4, 1>& x) {
  Eigen::Matrix<T, 4, 1> r;
  adrc_runtime::MatVec4(a, x, r);
  return r;
}

template <typename T>
Eigen::Matrix<T, 4, 4> Gram4(const Eigen::Matrix<T, 4, 4>& a) {
  Eigen::Matrix<T, 4, 4> g;
  adrc_runtime::Gram4(a, g);
  return g;
}

template <typename T>
Eigen::Matrix<T, 4, 4> MatMul4(const Eigen::Matrix<T, 4, 4>& a, const Eigen::Matrix<T, 4, 4>& b) {
  Eigen::Matrix<T, 4, 4> r;
  adrc_runtime::MatMul4(a, b, r);
  return r;
}

template <typename T>
T Trace4(const Eigen::Matrix<T, 4, 4>& a) {
  return adrc_runtime::Trace4(a);
}

template <typename T>
T SumTimesTransposed4(const Eigen::Matrix<T, 4, 4>& a, const Eigen::Matrix<T, 4, 4>& b) {
  return adrc_runtime::SumTimesTransposed4(a, b);
}

/// det A in Eigen 3.4's order (A.determinant() for a fixed 4×4).
template <typename T>
T Determinant4(const Eigen::Matrix<T, 4, 4>& a) {
  return adrc_runtime::Determinant4(a);
}

}  // namespace adrc
