#pragma once
// Column alignment of UTF-8 text in fixed-width tables: the width of a string is its number of
// code points (every character our tables use, such as ·, ², Δ, τ, is one column wide), not
// its number of bytes as printf's %-Ns counts.

#include <cstddef>
#include <string>
#include <string_view>

namespace adrc {

/// Code points in `text` (bytes that are not UTF-8 continuation bytes 10xxxxxx).
inline std::size_t TextWidth(std::string_view text) {
  std::size_t width = 0;
  for (const char c : text) width += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  return width;
}

/// `text` followed by spaces up to `width` columns (unchanged when already as wide).
inline std::string PadRight(std::string_view text, std::size_t width) {
  std::string out(text);
  const std::size_t w = TextWidth(text);
  if (w < width) out.append(width - w, ' ');
  return out;
}

}  // namespace adrc
