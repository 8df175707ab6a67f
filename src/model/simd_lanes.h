#pragma once
// Lanes<K>: K doubles operated on together, one independent closed-loop run per lane, so that
// the model's templates (mobile_manipulator.h) run K runs per instruction.
//
// Built on GCC's vector extensions (double __attribute__((vector_size(8 K)))), not on
// std::experimental::simd, xsimd or Highway, because:
//   - every operation is the IEEE one of each lane (+ − × ÷ √, compare, select): lane i gets
//     the bits the scalar code gets, with no FMA contraction (ISO C++ mode: -ffp-contract=off)
//     and no approximate transcendental functions;
//   - the code generation follows the *function's* target, so one body compiled inside
//     [[gnu::target("avx2")]] or ("avx512f") entry points with [[gnu::flatten]] becomes ymm/zmm
//     code, while the same body in a default-target function is SSE2: run-time dispatch without
//     per-ISA translation units and their one-definition hazards (instruction_set.h);
//   - Eigen takes it as a scalar (NumTraits below), so the model runs on it unchanged.
// Branches become masks: Mask<K> holds all-ones / all-zeros per lane; Select(m, a, b) = m ? a : b.
// Functions without a lane-wise instruction (libm's sin, pow, ...) are applied lane by lane
// with Map(), which gives the scalar bits by construction.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "adrc_runtime/lane_ops.h"

namespace adrc {

template <int K>
struct Lanes;

/// The vector types of K lanes (spelled per K: GCC drops vector_size on a dependent alias).
template <int K>
struct LaneVectors;
template <>
struct LaneVectors<2> {
  typedef double Value __attribute__((vector_size(16)));
  typedef std::int64_t Bits __attribute__((vector_size(16)));
  typedef std::uint64_t UnsignedBits __attribute__((vector_size(16)));
};
template <>
struct LaneVectors<4> {
  typedef double Value __attribute__((vector_size(32)));
  typedef std::int64_t Bits __attribute__((vector_size(32)));
  typedef std::uint64_t UnsignedBits __attribute__((vector_size(32)));
};
template <>
struct LaneVectors<8> {
  typedef double Value __attribute__((vector_size(64)));
  typedef std::int64_t Bits __attribute__((vector_size(64)));
  typedef std::uint64_t UnsignedBits __attribute__((vector_size(64)));
};

// Both structs state their alignment (8 K bytes) explicitly: GCC gives a vector type the
// alignment of the *current function's* target (alignof(Lanes<8>) is 16 in default-target code,
// 64 inside an avx512f function), so an object laid out or allocated by default-target code
// could be loaded by a kernel with an aligned AVX-512 move and fault. With alignas the layout
// and every allocation (aligned operator new, stack realignment) agree with the kernels.

/// Per-lane truth values of a comparison (all bits set where true).
template <int K>
struct alignas(8 * K) Mask {
  using Bits = typename LaneVectors<K>::Bits;
  Bits bits;

  bool Any() const {
    for (int i = 0; i < K; ++i)
      if (bits[i] != 0) return true;
    return false;
  }
  bool All() const {
    for (int i = 0; i < K; ++i)
      if (bits[i] == 0) return false;
    return true;
  }
  bool operator[](int i) const { return bits[i] != 0; }
  void Set(int i, bool value) { bits[i] = value ? -1 : 0; }
  friend Mask operator&(Mask a, Mask b) { return {a.bits & b.bits}; }
  friend Mask operator|(Mask a, Mask b) { return {a.bits | b.bits}; }
  friend Mask operator!(Mask a) { return {~a.bits}; }
};

template <int K>
struct alignas(8 * K) Lanes {
  using Vec = typename LaneVectors<K>::Value;
  Vec v;

  Lanes() : v{} {}
  Lanes(double x) : v(x - Vec{}) {}  // NOLINT: broadcast, as T(2) in the model's templates
  static Lanes FromVec(Vec x) {
    Lanes r;
    r.v = x;
    return r;
  }
  double operator[](int i) const { return v[i]; }
  void Set(int i, double x) { v[i] = x; }

  friend Lanes operator+(Lanes a, Lanes b) { return FromVec(a.v + b.v); }
  friend Lanes operator-(Lanes a, Lanes b) { return FromVec(a.v - b.v); }
  friend Lanes operator*(Lanes a, Lanes b) { return FromVec(a.v * b.v); }
  friend Lanes operator/(Lanes a, Lanes b) { return FromVec(a.v / b.v); }
  friend Lanes operator-(Lanes a) { return FromVec(-a.v); }
  Lanes& operator+=(Lanes b) { return v += b.v, *this; }
  Lanes& operator-=(Lanes b) { return v -= b.v, *this; }
  Lanes& operator*=(Lanes b) { return v *= b.v, *this; }
  Lanes& operator/=(Lanes b) { return v /= b.v, *this; }

  friend Mask<K> operator<(Lanes a, Lanes b) { return {a.v < b.v}; }
  friend Mask<K> operator<=(Lanes a, Lanes b) { return {a.v <= b.v}; }
  friend Mask<K> operator>(Lanes a, Lanes b) { return {a.v > b.v}; }
  friend Mask<K> operator>=(Lanes a, Lanes b) { return {a.v >= b.v}; }
  friend Mask<K> operator==(Lanes a, Lanes b) { return {a.v == b.v}; }
};

/// m ? a : b per lane.
template <int K>
Lanes<K> Select(Mask<K> m, Lanes<K> a, Lanes<K> b) {
  return Lanes<K>::FromVec(m.bits ? a.v : b.v);
}

/// f applied lane by lane (the scalar function's bits).
template <int K, typename F>
Lanes<K> Map(Lanes<K> a, F f) {
  Lanes<K> r;
  for (int i = 0; i < K; ++i) r.v[i] = f(a.v[i]);
  return r;
}

/// √ per lane: the correctly rounded IEEE square root, as std::sqrt.
template <int K>
Lanes<K> sqrt(Lanes<K> a) {
  Lanes<K> r;
  for (int i = 0; i < K; ++i) r.v[i] = __builtin_sqrt(a.v[i]);
  return r;
}

/// |a| per lane (the sign bit cleared), as std::abs.
template <int K>
Lanes<K> abs(Lanes<K> a) {
  using Bits = typename Mask<K>::Bits;
  Bits b;
  std::memcpy(&b, &a.v, sizeof b);
  b &= ~(Bits{} + static_cast<std::int64_t>(0x8000000000000000ULL));
  Lanes<K> r;
  std::memcpy(&r.v, &b, sizeof b);
  return r;
}

/// The magnitude of a with the sign of s per lane, as std::copysign.
template <int K>
Lanes<K> copysign(Lanes<K> a, Lanes<K> s) {
  using Bits = typename Mask<K>::Bits;
  constexpr std::int64_t kSign = static_cast<std::int64_t>(0x8000000000000000ULL);
  Bits ba, bs;
  std::memcpy(&ba, &a.v, sizeof ba);
  std::memcpy(&bs, &s.v, sizeof bs);
  ba = (ba & ~(Bits{} + kSign)) | (bs & (Bits{} + kSign));
  Lanes<K> r;
  std::memcpy(&r.v, &ba, sizeof ba);
  return r;
}

/// std::max(a, b) per lane: (a < b) ? b : a, NaNs as std::max treats them.
template <int K>
Lanes<K> max(Lanes<K> a, Lanes<K> b) {
  return Select(a < b, b, a);
}
/// std::min(a, b) per lane: (b < a) ? b : a.
template <int K>
Lanes<K> min(Lanes<K> a, Lanes<K> b) {
  return Select(b < a, b, a);
}

/// Lanes where the value is finite (not NaN, not ±inf): |x| ≤ DBL_MAX.
template <int K>
Mask<K> IsFinite(Lanes<K> a) {
  return abs(a) <= Lanes<K>(1.7976931348623157e308);
}

// The scalar counterparts, so that one template runs on double (one lane) and on Lanes<K>:
// MaskOf<T> is bool or Mask<K>; LaneCount, LaneValue and SetLaneValue address lane i. The
// double/bool versions are the runtime's (adrc_runtime/lane_ops.h, for the shared kernels of
// runtime/include/adrc_runtime/); the Lanes<K> versions here are found by argument-dependent
// lookup from those kernels.
using adrc_runtime::AllLanes;
using adrc_runtime::AnyLane;
using adrc_runtime::kLaneCount;
using adrc_runtime::LaneOf;
using adrc_runtime::LaneValue;
using adrc_runtime::MaskOf;
using adrc_runtime::Select;
using adrc_runtime::SetLaneValue;
template <int K>
bool AnyLane(Mask<K> m) {
  return m.Any();
}
template <int K>
bool AllLanes(Mask<K> m) {
  return m.All();
}
template <int K>
bool LaneOf(Mask<K> m, int i) {
  return m[i];
}
template <int K>
double LaneValue(const Lanes<K>& x, int i) {
  return x[i];
}
template <int K>
void SetLaneValue(Lanes<K>* x, int i, double value) {
  x->Set(i, value);
}

}  // namespace adrc

namespace adrc_runtime {
template <int K>
inline constexpr int kLaneCount<adrc::Lanes<K>> = K;
}  // namespace adrc_runtime

namespace adrc {

/// The IEEE-754 bits of each lane as int64, and back: reinterpretations, not conversions.
template <int K>
typename LaneVectors<K>::Bits BitsOf(Lanes<K> x) {
  return (typename LaneVectors<K>::Bits)x.v;  // NOLINT: a vector reinterpretation
}
template <int K>
Lanes<K> LanesOfBits(typename LaneVectors<K>::Bits b) {
  return Lanes<K>::FromVec((typename Lanes<K>::Vec)b);  // NOLINT: a vector reinterpretation
}
/// b >> n per lane without the sign's extension.
template <int K>
typename LaneVectors<K>::Bits ShiftRightLogical(typename LaneVectors<K>::Bits b, int n) {
  using U = typename LaneVectors<K>::UnsignedBits;
  return (typename LaneVectors<K>::Bits)((U)b >> n);  // NOLINT: a vector reinterpretation
}

/// Lane i = lane i of at(i), a look-up with its own entry per lane: the lanes put together in
/// registers (a vector literal of loads), not stored one by one and reloaded, which stalls the
/// load on the stores and leaves the look-up's address on the critical path twice.
template <int K, typename At>
Lanes<K> GatherLanes(const At& at) {
  using Vec = typename Lanes<K>::Vec;
  const auto lane = [&](int i) { return at(i).v[i]; };
  if constexpr (K == 2) {
    return Lanes<K>::FromVec(Vec{lane(0), lane(1)});
  } else if constexpr (K == 4) {
    return Lanes<K>::FromVec(Vec{lane(0), lane(1), lane(2), lane(3)});
  } else {
    static_assert(K == 8);
    return Lanes<K>::FromVec(
        Vec{lane(0), lane(1), lane(2), lane(3), lane(4), lane(5), lane(6), lane(7)});
  }
}

}  // namespace adrc

namespace Eigen {

template <int K>
struct NumTraits<adrc::Lanes<K>> : NumTraits<double> {
  using Real = adrc::Lanes<K>;
  using NonInteger = adrc::Lanes<K>;
  using Nested = adrc::Lanes<K>;
  using Literal = adrc::Lanes<K>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = K,
    AddCost = K,
    MulCost = K,
  };
};

}  // namespace Eigen
