#pragma once
// FNV-1a 64 (Fowler–Noll–Vo): a fast, stable, non-cryptographic hash of a byte string. Used to
// name configurations (scenario and gain-set hashes in result files) and to key random streams
// by name. Its values are part of the file formats: do not change it.

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace adrc {

inline std::uint64_t Fnv1a64(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

/// Fnv1a64 as 16 lower-case hex digits.
inline std::string Fnv1a64Hex(std::string_view text) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(Fnv1a64(text)));
  return hex;
}

}  // namespace adrc
