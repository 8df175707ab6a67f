#pragma once
// Fixed-size 4-vectors and 4×4 matrices for the shared kernels, and the 4×4 products of the
// controller's hot path written out in the association Eigen 3.4 uses for them on double with
// SSE2 (2-double packets), so that the workbench (Eigen, double and Lanes<K>) and the runtime
// (plain arrays) compute the same bits (checked in tests/model/small_products_test.cc):
//   MatVec4:             (A x)_i = ((A_i0 x0 + A_i1 x1) + A_i2 x2) + A_i3 x3
//   Gram4:               (AᵀA)_ij = (A_0i A_0j + A_2i A_2j) + (A_1i A_1j + A_3i A_3j)
//   MatMul4:             (A B)_ij = ((A_i0 B_0j + A_i1 B_1j) + A_i2 B_2j) + A_i3 B_3j
//   Trace4:              (A_00 + A_11) + (A_22 + A_33)
//   SumTimesTransposed4: Σ_ij A_ij B_ji, a pairwise tree over the 16 products in column order
//   Determinant4:        Eigen's cofactor expansion by the 2×2 minors of the first two columns
//                        (Determinant.h, determinant_impl<4>)
// Every function takes any matrix type read as A(i, j) and any vector read as x[i] (Eigen
// matrices, Vector4Of / Matrix4Of below), on any scalar T.
//
// C++17, standard library only.

namespace adrc_runtime {

/// A 4-vector, x[i] (i an int).
template <typename T>
struct Vector4Of {
  T v[4];
  T& operator[](int i) { return v[i]; }
  const T& operator[](int i) const { return v[i]; }
};

/// A 4×4 matrix, A(i, j) (row, column).
template <typename T>
struct Matrix4Of {
  T m[4][4];
  T& operator()(int i, int j) { return m[i][j]; }
  const T& operator()(int i, int j) const { return m[i][j]; }
};

/// r = A x.
template <typename A, typename X, typename R>
void MatVec4(const A& a, const X& x, R& r) {
  for (int i = 0; i < 4; ++i)
    r[i] = ((a(i, 0) * x[0] + a(i, 1) * x[1]) + a(i, 2) * x[2]) + a(i, 3) * x[3];
}

/// g = Aᵀ A.
template <typename A, typename G>
void Gram4(const A& a, G& g) {
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) {
      g(i, j) = (a(0, i) * a(0, j) + a(2, i) * a(2, j)) + (a(1, i) * a(1, j) + a(3, i) * a(3, j));
    }
  }
}

/// r = A B.
template <typename A, typename B, typename R>
void MatMul4(const A& a, const B& b, R& r) {
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) {
      r(i, j) = ((a(i, 0) * b(0, j) + a(i, 1) * b(1, j)) + a(i, 2) * b(2, j)) + a(i, 3) * b(3, j);
    }
  }
}

template <typename A>
auto Trace4(const A& a) {
  return (a(0, 0) + a(1, 1)) + (a(2, 2) + a(3, 3));
}

/// Σ_ij A_ij B_ji.
template <typename A, typename B>
[[gnu::always_inline]] inline auto SumTimesTransposed4(const A& a, const B& b) {
  using T = decltype(a(0, 0) * b(0, 0));
  T e[16];
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) e[4 * c + r] = a(r, c) * b(c, r);
  }
  T s8[8], s4[4];
  for (int i = 0; i < 8; ++i) s8[i] = e[2 * i] + e[2 * i + 1];
  for (int i = 0; i < 4; ++i) s4[i] = s8[2 * i] + s8[2 * i + 1];
  return (s4[0] + s4[1]) + (s4[2] + s4[3]);
}

/// det A by 2×2 minors of the first two columns, in Eigen 3.4's order (determinant_impl<4>).
template <typename A>
auto Determinant4(const A& a) {
  const auto det2 = [&](int i0, int i1) { return a(i0, 0) * a(i1, 1) - a(i1, 0) * a(i0, 1); };
  const auto d01 = det2(0, 1), d02 = det2(0, 2), d03 = det2(0, 3);
  const auto d12 = det2(1, 2), d13 = det2(1, 3), d23 = det2(2, 3);
  const auto det3 = [&](int i0, const auto& m0, int i1, const auto& m1, int i2, const auto& m2) {
    return a(i0, 2) * m0 + (-a(i1, 2) * m1 + a(i2, 2) * m2);
  };
  const auto c0 = det3(1, d23, 2, d13, 3, d12);
  const auto c1 = det3(0, d23, 2, d03, 3, d02);
  const auto c2 = det3(0, d13, 1, d03, 3, d01);
  const auto c3 = det3(0, d12, 1, d02, 2, d01);
  return (-a(0, 3) * c0 + a(1, 3) * c1) + (-a(2, 3) * c2 + a(3, 3) * c3);
}

}  // namespace adrc_runtime
