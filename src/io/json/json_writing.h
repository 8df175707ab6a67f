#pragma once
// Small pieces every JSON writer of the io layers shares: +inf ("no limit") as null, a
// fixed-size array written as one value when all its elements are the same, the "program"
// record and the one way files are printed.

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>

namespace adrc {

/// {"version", "git_commit"} of this program.
nlohmann::json ProgramInfoJson();

/// Pretty-printed (2 spaces) with a final newline.
std::string DumpJson(const nlohmann::json& json);

/// True when a and b are the same double bit for bit (so 0 ≠ −0, NaN = the same NaN).
inline bool SameBits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

/// x, or null for +inf (a limit that is not there).
inline nlohmann::json NumberOrNull(double x) {
  return std::isinf(x) && x > 0 ? nlohmann::json(nullptr) : nlohmann::json(x);
}

enum class InfAs { kNumber, kNull };

/// One value when every element is the same (bitwise for doubles), else the array; +inf as null
/// when `inf` is InfAs::kNull.
template <typename T, std::size_t N>
nlohmann::json ScalarOrArray(const std::array<T, N>& a, InfAs inf = InfAs::kNumber) {
  auto one = [inf](T x) {
    if constexpr (std::is_floating_point_v<T>) {
      return inf == InfAs::kNull ? NumberOrNull(x) : nlohmann::json(x);
    } else {
      return nlohmann::json(x);
    }
  };
  bool same = true;
  for (const T& x : a) {
    if constexpr (std::is_floating_point_v<T>) {
      same = same && SameBits(x, a[0]);
    } else {
      same = same && x == a[0];
    }
  }
  if (same) return one(a[0]);
  nlohmann::json out = nlohmann::json::array();
  for (const T& x : a) out.push_back(one(x));
  return out;
}

}  // namespace adrc
