#pragma once
// Gain-set files ("adrc.gains/1", docs/output-format.md): a controller's complete tuned
// configuration plus where it came from, the hand-over format between `adrc tune`, `simulate`,
// `compare`, `robustness` and `export`.
//
//   {"schema": "adrc.gains/1",
//    "controller": { … exactly the scenario's "controller" object: name, sample_time,
//                    linearization, adrc, ladrc, ctc_pd … },
//    "provenance": { free-form: scenario and its hash, tuner settings, seeds, objective before
//                    and after, program version and commit … }}
//
// Reading is strict like scenarios (unknown keys, wrong types and ranges are errors naming the
// JSON path); "controller.name" is required. Applying a gain set for one controller to a run of
// another is refused with a message naming both.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "src/common/input_error.h"
#include "src/sim/scenario.h"

namespace adrc {

inline constexpr const char* kGainSetSchema = "adrc.gains/1";

struct GainSet {
  ControllerConfig controller;
  nlohmann::json provenance = nlohmann::json::object();
  std::string source;  ///< the file it was read from
};

GainSet GainSetFromJson(const nlohmann::json& json, const std::string& source);
GainSet LoadGainSetFile(const std::string& path);
nlohmann::json GainSetToJson(const GainSet& gains);

/// Replaces scenario->controller by the gain set's. If `requested` is given (a --controller
/// flag) and differs from the gain set's controller, throws InputError naming both. `scenario`
/// must be valid (as its loader returns it); the new controller is checked against it with
/// ValidateScenarioController (e.g. the sample time must suit the plant step), so that the
/// scenario stays valid without being validated again.
void ApplyGainSet(const GainSet& gains, std::optional<ControllerKind> requested,
                  Scenario* scenario);

}  // namespace adrc
