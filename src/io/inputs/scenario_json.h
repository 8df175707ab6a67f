#pragma once
// Scenario files (format "adrc.scenario/1", fully described in docs/scenario-format.md).
//
// Loading is strict and happens before any work: a file that is missing, malformed, has an
// unknown key, a value of the wrong type or out of range, or an inconsistent combination
// (control period not a multiple of the plant step, …) throws adrc::InputError with a message
//   <file>: <JSON path> = <offending value>: <what is allowed>
// e.g. "scenarios/bad.json: $.plant.m0 = -3: must be > 0". Every key except "schema" is
// optional; absent keys take the defaults of the structs in src/sim/scenario.h.
//
// ScenarioToJson writes the whole resolved configuration (every field) in the same format, so
// that ScenarioFromJson(ScenarioToJson(s), "") reproduces s exactly (doubles round-trip).
// The "controller" object is read and written by src/io/inputs/controller_json.h, a sampled
// trajectory's CSV by src/io/inputs/trajectory_csv.h.

#include <nlohmann/json.hpp>
#include <string>

#include "src/common/input_error.h"
#include "src/sim/scenario.h"

namespace adrc {

/// The value of the mandatory "schema" key this build reads and writes.
inline constexpr const char* kScenarioSchema = "adrc.scenario/1";

/// Reads, parses and validates a scenario file. Relative paths inside it (a trajectory CSV) are
/// taken relative to the file's directory. An absent or empty "name" becomes the file name
/// without its extension. Throws InputError.
Scenario LoadScenarioFile(const std::string& path);

/// Validates and converts a parsed scenario. `base_dir` resolves relative paths (may be empty:
/// the working directory). Error messages start with the JSON path (no file name). Throws
/// InputError.
Scenario ScenarioFromJson(const nlohmann::json& json, const std::string& base_dir);

/// As above; error messages start with "<source>: " (e.g. the file name) when it is not empty.
Scenario ScenarioFromJson(const nlohmann::json& json, const std::string& base_dir,
                          const std::string& source);

/// The whole resolved scenario, every field explicit. A sampled trajectory is written with its
/// knots inline ({"type": "sampled", "source": …, "knots": [[t, x_a, y_a, x_c, y_c], …]}).
nlohmann::json ScenarioToJson(const Scenario& scenario);

/// FNV-1a 64 of ScenarioToJson(scenario).dump(), as 16 lowercase hex digits (for provenance).
std::string ScenarioHash(const Scenario& scenario);

}  // namespace adrc
