#pragma once
// Shared by the lane kernels' tests: the instruction sets this CPU runs, the lane counts as
// gtest types, random model parameters, and bit-for-bit comparisons (memcmp of the doubles: -0.0 ≠
// +0.0, NaN payloads and signs count) with a message that names the element and both values.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "src/model/instruction_set.h"
#include "src/model/model_parameters.h"
#include "src/model/simd_lanes.h"

namespace adrc::lane_test {

/// kBaseline, kAvx2, kAvx512: those Supports() accepts, in that order.
inline std::vector<InstructionSet> SupportedInstructionSets() {
  std::vector<InstructionSet> sets;
  for (InstructionSet isa :
       {InstructionSet::kBaseline, InstructionSet::kAvx2, InstructionSet::kAvx512}) {
    if (Supports(isa)) sets.push_back(isa);
  }
  return sets;
}

/// The lane counts every kernel is tested with, for TYPED_TEST_SUITE.
using LaneCounts = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 4>,
                                    std::integral_constant<int, 8>>;

inline std::string Describe(double x) {
  char buf[80];
  std::snprintf(buf, sizeof buf, "%a (%.17g, bits %016llx)", x, x,
                static_cast<unsigned long long>(std::bit_cast<std::uint64_t>(x)));
  return buf;
}

/// Success when `got` and `want` have the same 64 bits.
inline ::testing::AssertionResult SameBits(double got, double want) {
  if (std::memcmp(&got, &want, sizeof got) == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "got " << Describe(got) << ", want " << Describe(want);
}

/// Success when every coefficient of `got` has the bits of the one of `want`.
template <typename Derived1, typename Derived2>
::testing::AssertionResult SameBits(const Eigen::MatrixBase<Derived1>& got,
                                    const Eigen::MatrixBase<Derived2>& want) {
  for (Eigen::Index j = 0; j < want.cols(); ++j) {
    for (Eigen::Index i = 0; i < want.rows(); ++i) {
      const ::testing::AssertionResult r = SameBits(double(got(i, j)), double(want(i, j)));
      if (!r) return ::testing::AssertionFailure() << "(" << i << ", " << j << "): " << r.message();
    }
  }
  return ::testing::AssertionSuccess();
}

/// Lanes<K> with lane i = x[i].
template <int K>
Lanes<K> LanesOf(const double* x) {
  Lanes<K> r;
  for (int i = 0; i < K; ++i) r.Set(i, x[i]);
  return r;
}

/// Lane `lane` of every coefficient of a matrix of lanes, as a matrix of doubles.
template <int K, int R, int C>
Eigen::Matrix<double, R, C> LaneOf(const Eigen::Matrix<Lanes<K>, R, C>& m, int lane) {
  Eigen::Matrix<double, R, C> r;
  for (int j = 0; j < C; ++j)
    for (int i = 0; i < R; ++i) r(i, j) = m(i, j)[lane];
  return r;
}

/// A matrix of lanes whose lane i is m[i].
template <int K, int R, int C>
Eigen::Matrix<Lanes<K>, R, C> LanesOf(const std::vector<Eigen::Matrix<double, R, C>>& m) {
  Eigen::Matrix<Lanes<K>, R, C> r;
  for (int j = 0; j < C; ++j)
    for (int i = 0; i < R; ++i)
      for (int lane = 0; lane < K; ++lane)
        r(i, j).Set(lane, m[static_cast<std::size_t>(lane)](i, j));
  return r;
}

/// The default parameters with every one but g scaled by a factor in [1 − spread, 1 + spread]
/// and viscous friction in [0, max_viscous].
inline ModelParams RandomModelParameters(std::mt19937_64& rng, double spread, double max_viscous) {
  std::uniform_real_distribution<double> factor(1.0 - spread, 1.0 + spread),
      viscous(0.0, max_viscous);
  ModelParams p;
  for (int f = 0; f < kNumModelParameters; ++f) {
    if (kModelParameterNames[static_cast<std::size_t>(f)] != "g") {
      ParameterByIndex(p, f) *= factor(rng);
    }
  }
  for (double& c : p.viscous) c = viscous(rng);
  return p;
}

}  // namespace adrc::lane_test
