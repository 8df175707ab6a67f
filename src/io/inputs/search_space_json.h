#pragma once
// Search-space files ("adrc.space/1", docs/tuning.md): which gains the tuner moves.
//
//   {"schema": "adrc.space/1",
//    "controller": "fuzzy-adrc",
//    "dimensions": [
//      {"parameter": "adrc.eso.gamma1", "lower": 20, "upper": 2000, "log": true},
//      {"parameter": "adrc.feedback.b1", "lower": 10, "upper": 1000, "log": true,
//       "channels": "each"},                      // one free value per channel
//      {"parameter": "adrc.feedback.theta1", "lower": 0.3, "upper": 0.95,
//       "channels": ["x_a", "y_a"], "start": 0.75}]}
// "channels": "shared" (default: one value for all four), "each", or a list of channel names
// (one free value for each listed channel, the others keep the scenario's value).
// Default spaces, one per controller, ship in optim/spaces/<controller>.json.

#include <nlohmann/json.hpp>
#include <string>

#include "optim/tuner/search_space.h"
#include "src/common/input_error.h"

namespace adrc {

inline constexpr const char* kSearchSpaceSchema = "adrc.space/1";

SearchSpace SearchSpaceFromJson(const nlohmann::json& json, const std::string& source);
SearchSpace LoadSearchSpaceFile(const std::string& path);
/// Dimensions written one per entry (channel as a one-element list).
nlohmann::json SearchSpaceToJson(const SearchSpace& space);
/// The shipped default space file of a controller as results record it, relative to the
/// repository: "optim/spaces/<name>.json" (the same on every machine).
std::string DefaultSearchSpaceName(ControllerKind kind);
/// The same file as an absolute path to read it: <repo>/optim/spaces/<name>.json.
std::string DefaultSearchSpacePath(ControllerKind kind);

}  // namespace adrc
