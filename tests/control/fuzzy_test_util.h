#pragma once
// Shared by the fuzzy scheduler and export tests: a non-trivial scheduler (uneven terms and
// outputs, scales far from the defaults) and the lookup of the independent tools (fuzzylite,
// Octave) that evaluate the exported systems.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "src/control/controller_gains.h"

namespace adrc {

inline FuzzyChannelParams NonTrivialParams() {
  FuzzyChannelParams p;
  p.ke = 35.0;
  p.kec = 2.5;
  p.kb1 = 7.5;
  p.kb2 = 3.25;
  p.input_shape = 1.7;
  p.output_shape = 0.6;
  return p;
}

/// Absolute path of the executable `name` in a directory of $PATH, or empty.
inline std::string FindOnPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "/usr/bin:/usr/local/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (dir.empty()) continue;
    const std::filesystem::path candidate = std::filesystem::path(dir) / name;
    std::error_code ec;
    if (std::filesystem::is_regular_file(candidate, ec)) return candidate.string();
  }
  return {};
}

inline std::string ReadWholeFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace adrc
