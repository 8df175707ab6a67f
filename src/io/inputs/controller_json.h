#pragma once
// The "controller" object of a scenario (docs/scenario-format.md), also the core of a gain-set
// file (src/io/inputs/gain_set_json.h): name, sample_time, feedforward, linearization, adrc
// (eso, feedback, fuzzy, rules), ladrc, ctc_pd. Reading is strict like the rest of a scenario
// (unknown keys, wrong types and ranges are InputErrors naming the JSON path); per-channel
// gains are one number (all channels) or 4, in channel order x_a, y_a, x_c, y_c.

#include <nlohmann/json.hpp>

#include "src/common/input_error.h"
#include "src/sim/scenario.h"

namespace adrc {

class JsonObjectReader;

/// The "controller" object of a scenario (also the core of a gain-set file): reads and checks
/// every field, starting from the struct defaults. Throws InputError.
ControllerConfig ReadController(JsonObjectReader& obj);

/// The controller object with every field explicit.
nlohmann::json ControllerToJson(const ControllerConfig& config);

}  // namespace adrc
