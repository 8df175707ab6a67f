#pragma once
// The 4×4 products of the controller's hot path written out, in the association Eigen 3.4 uses
// for them on double with SSE2 (checked bit for bit in tests/model/small_products_test.cc),
// so that the scalar path keeps its bits and Lanes<K> (simd_lanes.h) gets the same per lane:
//   MatVec4:        (A x)_i = ((A_i0 x0 + A_i1 x1) + A_i2 x2) + A_i3 x3
//   Gram4:          (AᵀA)_ij = (A_0i A_0j + A_2i A_2j) + (A_1i A_1j + A_3i A_3j)
//   MatMul4:        (A B)_ij = ((A_i0 B_0j + A_i1 B_1j) + A_i2 B_2j) + A_i3 B_3j
//   Trace4:         (A_00 + A_11) + (A_22 + A_33)
//   SumTimesTransposed4: Σ_ij A_ij B_ji, a pairwise tree over the 16 products in column order.

#include <Eigen/Core>

namespace adrc {

template <typename T>
Eigen::Matrix<T, 4, 1> MatVec4(const Eigen::Matrix<T, 4, 4>& a, const Eigen::Matrix<T, 4, 1>& x) {
  Eigen::Matrix<T, 4, 1> r;
  for (int i = 0; i < 4; ++i)
    r[i] = ((a(i, 0) * x[0] + a(i, 1) * x[1]) + a(i, 2) * x[2]) + a(i, 3) * x[3];
  return r;
}

template <typename T>
Eigen::Matrix<T, 4, 4> Gram4(const Eigen::Matrix<T, 4, 4>& a) {
  Eigen::Matrix<T, 4, 4> g;
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) {
      g(i, j) = (a(0, i) * a(0, j) + a(2, i) * a(2, j)) + (a(1, i) * a(1, j) + a(3, i) * a(3, j));
    }
  }
  return g;
}

template <typename T>
Eigen::Matrix<T, 4, 4> MatMul4(const Eigen::Matrix<T, 4, 4>& a, const Eigen::Matrix<T, 4, 4>& b) {
  Eigen::Matrix<T, 4, 4> r;
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) {
      r(i, j) = ((a(i, 0) * b(0, j) + a(i, 1) * b(1, j)) + a(i, 2) * b(2, j)) + a(i, 3) * b(3, j);
    }
  }
  return r;
}

template <typename T>
T Trace4(const Eigen::Matrix<T, 4, 4>& a) {
  return (a(0, 0) + a(1, 1)) + (a(2, 2) + a(3, 3));
}

template <typename T>
T SumTimesTransposed4(const Eigen::Matrix<T, 4, 4>& a, const Eigen::Matrix<T, 4, 4>& b) {
  T e[16];
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) e[4 * c + r] = a(r, c) * b(c, r);
  }
  T s8[8], s4[4];
  for (int i = 0; i < 8; ++i) s8[i] = e[2 * i] + e[2 * i + 1];
  for (int i = 0; i < 4; ++i) s4[i] = s8[2 * i] + s8[2 * i + 1];
  return (s4[0] + s4[1]) + (s4[2] + s4[3]);
}

}  // namespace adrc
