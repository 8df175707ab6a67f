#pragma once
// The "<source>: " that starts a message about an input (a file path, "--gains", …), e.g.
//   scenarios/bad.json: $.plant.m0 = -3: must be > 0
// and nothing when the input has no name (a JSON value built in memory).

#include <string>

namespace adrc {

inline std::string MessagePrefix(const std::string& source) {
  return source.empty() ? std::string() : source + ": ";
}

}  // namespace adrc
