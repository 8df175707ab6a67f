#pragma once
// "Did you mean …" for misspelt names (JSON keys, parameter names, command-line values).

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace adrc {

/// Optimal-string-alignment distance (Levenshtein plus adjacent transpositions).
std::size_t EditDistance(std::string_view a, std::string_view b);
/// The closest of `candidates` (case-insensitive) within edit distance 2, and within half the
/// candidate's length (ties: the first), or "" if none.
std::string ClosestMatch(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace adrc
