#pragma once
// Standard normal draws by the ziggurat method (Marsaglia & Tsang 2000, 128 layers) on the
// counter-based bits of counter_random.h, so that draw n of stream `key` is a pure function of
// (key, n) and costs about one hash: the sensor model needs 9 normals per sample, where
// Box–Muller's log, sqrt and cos cost ~35 ns each.
//
//   attempt j = 0, 1, …, 15 of draw n uses b = CounterBits(key, 16 n + j):
//     h = (int32) low 32 bits of b, i = h & 127, u = (high 32 bits of b) · 2⁻³²
//     |h| < k_i                 → x = h w_i                                (~98.8 % of draws)
//     i = 0 (the tail |x| > r)  → x = ±(r + the tail draw from u and the next attempt)
//     f_i + u (f_{i−1} − f_i) < e^(−x²/2) with x = h w_i → x;  else the next attempt
//   after 16 rejected attempts (probability < 1e-30): Box–Muller CounterNormal(key, n).
// The tables are Marsaglia & Tsang's (r = 3.442619855899, v = 9.91256303526217e-3), built once.

#include <array>
#include <cmath>
#include <cstdint>

#include "src/sim/counter_random.h"

namespace adrc {

namespace ziggurat_detail {

struct Tables {
  std::array<std::uint32_t, 128> k{};
  std::array<double, 128> w{};
  std::array<double, 128> f{};
  Tables() {
    const double m1 = 2147483648.0;
    double dn = 3.442619855899, tn = dn;
    const double vn = 9.91256303526217e-3;
    const double q = vn / std::exp(-0.5 * dn * dn);
    k[0] = static_cast<std::uint32_t>((dn / q) * m1);
    k[1] = 0;
    w[0] = q / m1;
    w[127] = dn / m1;
    f[0] = 1.0;
    f[127] = std::exp(-0.5 * dn * dn);
    for (int i = 126; i >= 1; --i) {
      dn = std::sqrt(-2.0 * std::log(vn / dn + std::exp(-0.5 * dn * dn)));
      k[static_cast<std::size_t>(i) + 1] = static_cast<std::uint32_t>((dn / tn) * m1);
      tn = dn;
      f[static_cast<std::size_t>(i)] = std::exp(-0.5 * dn * dn);
      w[static_cast<std::size_t>(i)] = dn / m1;
    }
  }
};

/// Built once at start-up (before main), so the draw needs no guard.
inline const Tables kTables;

inline double Unit(std::uint64_t bits) {  // (0, 1]
  return (static_cast<double>(bits >> 32) + 1.0) * 0x1.0p-32;
}

/// Attempts j ≥ 1 and the rejections of attempt 0 (about 1.2 % of the draws).
[[gnu::noinline]] inline double Rejected(std::uint64_t key, std::uint64_t n, std::uint64_t j0) {
  constexpr double r = 3.442619855899;
  const Tables& t = kTables;
  for (std::uint64_t j = j0; j < 16; ++j) {
    const std::uint64_t b = CounterBits(key, 16 * n + j);
    const auto h = static_cast<std::int32_t>(static_cast<std::uint32_t>(b));
    const std::uint32_t i = static_cast<std::uint32_t>(h) & 127u;
    const double x = static_cast<double>(h) * t.w[i];
    if (j > j0 && static_cast<std::uint32_t>(std::abs(static_cast<std::int64_t>(h))) < t.k[i])
      return x;
    if (i == 0) {  // the tail beyond r, from this attempt's and the next attempt's uniforms
      const double xt = -std::log(Unit(b)) / r;
      const double yt = -std::log(Unit(CounterBits(key, 16 * n + j + 1)));
      if (yt + yt >= xt * xt) return h > 0 ? r + xt : -r - xt;
      continue;
    }
    if (t.f[i] + Unit(b) * (t.f[i - 1] - t.f[i]) < std::exp(-0.5 * x * x)) return x;
  }
  return CounterNormal(key, n);
}

}  // namespace ziggurat_detail

inline double CounterZigguratNormal(std::uint64_t key, std::uint64_t n) {
  const std::uint64_t b = CounterBits(key, 16 * n);
  const auto h = static_cast<std::int32_t>(static_cast<std::uint32_t>(b));
  const std::uint32_t i = static_cast<std::uint32_t>(h) & 127u;
  if (static_cast<std::uint32_t>(std::abs(static_cast<std::int64_t>(h))) <
      ziggurat_detail::kTables.k[i])
    return static_cast<double>(h) * ziggurat_detail::kTables.w[i];
  return ziggurat_detail::Rejected(key, n, 0);
}

}  // namespace adrc
