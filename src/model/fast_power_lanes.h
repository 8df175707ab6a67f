#pragma once
// FastPower (runtime/include/adrc_runtime/fast_power.h) on K lanes: the same bit operations,
// kernels and order, the branches as selects, so every lane gets the scalar function's bits. A
// lane outside the fast path's range takes the scalar fallback (std::exp(θ std::log a)), as
// the scalar function does.

#include "src/model/fast_power.h"
#include "src/model/simd_lanes.h"

namespace adrc {

template <int K>
Lanes<K> FastPower(Lanes<K> a, Lanes<K> theta) {
  using namespace adrc_runtime::fast_power_detail;
  using L = Lanes<K>;
  using Bits = typename Mask<K>::Bits;
  const Bits bits = BitsOf(a);
  // Logical shift: the sign bit, if any, lands in the exponent (outside the fast range).
  const L e =
      LanesOfBits<K>(ShiftRightLogical<K>(bits, 52) | (Bits{} + 0x4330000000000000LL)) - L(kTwo52);
  const L m1 =
      LanesOfBits<K>((bits & (Bits{} + 0x000fffffffffffffLL)) | (Bits{} + 0x3ff0000000000000LL));
  const Mask<K> high = m1 > L(kSqrt2);
  const L m = Select(high, L(0.5) * m1, m1);
  const L k = Select(high, e - L(1022.0), e - L(1023.0));
  const L f = m - L(1.0);
  const L s = f / (L(2.0) + f);
  const L z = s * s;
  const L w = z * z;
  const L t1 = w * (L(kLg2) + w * (L(kLg4) + w * L(kLg6)));
  const L t2 = z * (L(kLg1) + w * (L(kLg3) + w * (L(kLg5) + w * L(kLg7))));
  const L hfsq = L(0.5) * f * f;
  const L log_a = k * L(kLn2Hi) - ((hfsq - (s * (hfsq + (t2 + t1)) + k * L(kLn2Lo))) - f);
  const L y = theta * log_a;
  const L reach = Select(abs(y) <= L(kMaxExponent), L(0.7) * abs(e - L(1023.0)), L(1e9));
  const L n = (y * L(kInvLn2) + L(kShift)) - L(kShift);
  const L hi = y - n * L(kLn2Hi);
  const L lo = n * L(kLn2Lo);
  const L r = hi - lo;
  const L t = r * r;
  const L c = r - t * (L(kP1) + t * (L(kP2) + t * (L(kP3) + t * (L(kP4) + t * L(kP5)))));
  const L er = L(1.0) - ((lo - (r * c) / (L(2.0) - c)) - hi);
  const Bits scale = __builtin_convertvector(n.v, Bits) << 52;
  L out = LanesOfBits<K>(BitsOf(er) + scale);
  const Mask<K> slow = !(reach <= L(kMaxExponent));
  if (slow.Any()) {
    for (int i = 0; i < K; ++i) {
      if (slow[i]) out.Set(i, FastPower(a[i], theta[i]));
    }
  }
  return out;
}

}  // namespace adrc
