#pragma once
// a^θ = exp(θ · log a) for the controller's fal (|ξ|^θ outside δ), without libm, so that the
// workbench's lanes (src/model/fast_power_lanes.h) compute it in vectors with the bits of this
// function, and the runtime and the workbench agree to the bit on every x86-64 machine:
//   log   a = 2^k m, m in [√2/2, √2) from the bits of a; f = m − 1, s = f / (2 + f),
//         log a = k ln2 + log m with fdlibm's e_log.c kernel (its Lg1…Lg7 minimax polynomial
//         in s², ln2 split in a high part with trailing zeros and a low part);
//   exp   y = θ log a = n ln2 + r, n = round(y / ln2) (to nearest by adding and subtracting
//         1.5 · 2^52), |r| ≤ ln2 / 2, e^r with fdlibm's e_exp.c kernel (P1…P5), and 2^n added
//         to the exponent bits.
// Each part is within about 1 ulp; the product θ log a carries log a's rounding into the result
// as |θ log a| ulp, the same as std::exp(θ * std::log(a)), which this replaces. Pure double
// arithmetic (compile without FMA contraction). Where a is not in [2^-1000, 2^1001) (zero,
// subnormal, negative, infinite, NaN) or |θ log a| > 700, it returns std::exp(θ * std::log(a)).

#include <cmath>
#include <cstdint>
#include <cstring>

namespace adrc_runtime {

namespace fast_power_detail {

constexpr double kLn2Hi = 6.93147180369123816490e-01;  // ln2 with 21 trailing zero bits
constexpr double kLn2Lo = 1.90821492927058770002e-10;  // ln2 − kLn2Hi
constexpr double kInvLn2 = 1.44269504088896338700e+00;
constexpr double kSqrt2 = 1.41421356237309514547e+00;
constexpr double kTwo52 = 4503599627370496.0;
constexpr double kShift = 6755399441055744.0;  // 1.5 · 2^52
constexpr double kMaxExponent = 700.0;         // |θ log a| of the fast path
// fdlibm e_log.c: log(1 + f) = f − f²/2 + s (f²/2 + R(s²)), R(z) = z (Lg1 + z Lg2 + …).
constexpr double kLg1 = 6.666666666666735130e-01, kLg2 = 3.999999999940941908e-01,
                 kLg3 = 2.857142874366239149e-01, kLg4 = 2.222219843214978396e-01,
                 kLg5 = 1.818357216161805012e-01, kLg6 = 1.531383769920937332e-01,
                 kLg7 = 1.479819860511658591e-01;
// fdlibm e_exp.c: e^r = 1 + r + r c / (2 − c), c = r − r² (P1 + r² P2 + …).
constexpr double kP1 = 1.66666666666666019037e-01, kP2 = -2.77777777770155933842e-03,
                 kP3 = 6.61375632143793436117e-05, kP4 = -1.65339022054652515390e-06,
                 kP5 = 4.13813679705723846039e-08;

inline std::uint64_t BitsOf(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

inline double FromBits(std::uint64_t b) {
  double x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

}  // namespace fast_power_detail

/// a^θ (the header comment); in practice a > 0 finite and 0 < θ < 1.
inline double FastPower(double a, double theta) {
  using namespace fast_power_detail;
  const std::uint64_t bits = BitsOf(a);
  // The biased exponent as a double (exact), and the significand in [1, 2).
  const double e = FromBits((bits >> 52) | 0x4330000000000000ULL) - kTwo52;
  const double m1 = FromBits((bits & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL);
  const bool high = m1 > kSqrt2;
  const double m = high ? 0.5 * m1 : m1;
  const double k = high ? e - 1022.0 : e - 1023.0;
  const double f = m - 1.0;
  const double s = f / (2.0 + f);
  const double z = s * s;
  const double w = z * z;
  const double t1 = w * (kLg2 + w * (kLg4 + w * kLg6));
  const double t2 = z * (kLg1 + w * (kLg3 + w * (kLg5 + w * kLg7)));
  const double hfsq = 0.5 * f * f;
  const double log_a = k * kLn2Hi - ((hfsq - (s * (hfsq + (t2 + t1)) + k * kLn2Lo)) - f);
  const double y = theta * log_a;
  // One comparison for both ranges: a's exponent within ±1000 and |y| ≤ 700 (NaN: slow).
  const double reach = std::abs(y) <= kMaxExponent ? 0.7 * std::abs(e - 1023.0) : 1e9;
  if (!(reach <= kMaxExponent)) return std::exp(theta * std::log(a));
  const double n = (y * kInvLn2 + kShift) - kShift;
  const double hi = y - n * kLn2Hi;
  const double lo = n * kLn2Lo;
  const double r = hi - lo;
  const double t = r * r;
  const double c = r - t * (kP1 + t * (kP2 + t * (kP3 + t * (kP4 + t * kP5))));
  const double er = 1.0 - ((lo - (r * c) / (2.0 - c)) - hi);
  const auto scale = static_cast<std::uint64_t>(static_cast<std::int64_t>(n)) << 52;
  return FromBits(BitsOf(er) + scale);
}

}  // namespace adrc_runtime
