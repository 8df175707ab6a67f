#pragma once
// The scalar side of the lane-generic operations the shared kernels use (nominal_model.h,
// torque_law.h, adrc_law.h): on double, a mask is a bool and there is one lane. The workbench's
// Lanes<K> / Mask<K> (src/model/simd_lanes.h) have the same functions in their own namespace,
// found by argument-dependent lookup, so that one kernel body runs on double (the runtime and
// one workbench run) and on K lanes (K runs at once, each lane with the double's bits).
//
//   MaskOf<T>           the type of a comparison of T: bool, or Mask<K>
//   Select(m, a, b)     m ? a : b (per lane)
//   AnyLane(m), AllLanes(m), LaneOf(m, i)
//   kLaneCount<T>       1, or K (specialized in simd_lanes.h)
//   LaneValue(x, i), SetLaneValue(&x, i, value)
// max, abs and sqrt are std::max, std::abs and std::sqrt on double (the kernels say `using
// std::max;` and so on), the lane versions again by argument-dependent lookup.
//
// C++17, standard library only.

namespace adrc_runtime {

template <typename T>
using MaskOf = decltype(T() < T());

inline double Select(bool m, double a, double b) { return m ? a : b; }
inline bool AnyLane(bool m) { return m; }
inline bool AllLanes(bool m) { return m; }
inline bool LaneOf(bool m, int) { return m; }
inline double LaneValue(double x, int) { return x; }
inline void SetLaneValue(double* x, int, double value) { *x = value; }

template <typename T>
inline constexpr int kLaneCount = 1;

}  // namespace adrc_runtime
