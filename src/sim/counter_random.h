#pragma once
// Counter-based random numbers: the value at position n of stream `key` is a pure function of
// (key, n), so any draw can be recomputed on any machine and thread without replaying the
// sequence before it.
//
//   bits(key, n) = mix64(key + (n + 1) · 0x9E3779B97F4A7C15)      (= SplitMix64's n-th output)
//   mix64(z):  z = (z ^ (z >> 30)) · 0xBF58476D1CE4E5B9;  z = (z ^ (z >> 27)) · 0x94D049BB133111EB;
//              z ^ (z >> 31)
//   uniform(key, n) = (bits >> 11) · 2⁻⁵³ ∈ [0, 1)
//
// Streams used by the simulator for run seed s (RunClosedLoop, closed_loop_simulator.cc):
//   disturbance: key = mix64(s ^ 0x6469737475726221) ("disturb!"), n = 2 k + axis, where k is
//                the hold-interval index ⌊t / hold⌋ and axis 0 = F_x, 1 = F_y;
//   noise:       key = mix64(s ^ 0x6e6f697365212121) ("noise!!!"), n = 2 (9 k + j) + {0, 1}
//                for component j of [q, v] at control step k (Box–Muller on two uniforms).

#include <cmath>
#include <cstdint>

namespace adrc {

constexpr std::uint64_t Mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

constexpr std::uint64_t CounterBits(std::uint64_t key, std::uint64_t n) {
  return Mix64(key + (n + 1) * 0x9E3779B97F4A7C15ULL);
}

constexpr double CounterUniform(std::uint64_t key, std::uint64_t n) {
  return static_cast<double>(CounterBits(key, n) >> 11) * 0x1.0p-53;
}

inline constexpr std::uint64_t kDisturbanceStream = 0x6469737475726221ULL;
inline constexpr std::uint64_t kNoiseStream = 0x6e6f697365212121ULL;

/// Standard normal from draws 2m and 2m+1 of a stream (Box–Muller, cosine branch).
inline double CounterNormal(std::uint64_t key, std::uint64_t m) {
  const double u1 = 1.0 - CounterUniform(key, 2 * m);  // (0, 1]
  const double u2 = CounterUniform(key, 2 * m + 1);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

}  // namespace adrc
