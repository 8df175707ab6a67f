#pragma once
// Reading and writing perturbation specs (src/batch/plant_perturbation.h) and the Monte Carlo
// settings of `adrc robustness` (docs/robustness.md):
//
//   in a scenario file, the optional top-level section
//     "robustness": {
//       "runs": 500, "sampling": "lhs", "seed": 1,
//       "controllers": ["fuzzy-adrc", "adrc", "ladrc", "ctc-pd"],
//       "perturbation": {
//         "parameters": [{"name": "masses", "kind": "uniform", "percent": 20},
//                        {"name": "J0", "kind": "normal", "percent": 5}],
//         "hardware": {"scaled": [{"name": "torque_limit", "percent": 20},
//                                 {"name": "q_noise", "kind": "normal", "percent": 30}],
//                      "latency": [0, 0.001, 0.002]},
//         "disturbance": {"amplitude": {"min": 2, "max": 8}, "hold_interval": [0.005, 0.01]}}}
//   on the command line (--perturb), the same as a comma-separated list:
//     masses=20%,J0=normal:5%,amplitude=2..8,hold=0.005/0.01,torque_limit=20%,latency=0/0.001
//     NAME=[uniform:|normal:]P[%]   (uniform ±P %, or normal with σ = P %; NAME a plant
//                                   parameter or a hardware quantity, HardwareScaleNames())
//     amplitude=MIN..MAX            (disturbance amplitude [N], both axes)
//     hold=H1/H2/…                  (disturbance hold intervals [s])
//     latency=L1/L2/…               (sensor latencies [s], whole control periods)
//   "masses", "inertias" and "viscous" stand for their parameters (ExpandParameterGroup).
// The JSON form may hold "identified": the distribution of an identification
// (identified_distribution_json.h; `--perturb-from`), written into tune and robustness files so
// that they need no other file; the text form has no such item (PerturbationSpecToText leaves
// it out).
//
// Every error is an InputError naming the JSON path or the --perturb item, with a did-you-mean
// for misspelt names.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "src/batch/plant_perturbation.h"
#include "src/batch/robustness_study.h"  // kMaxStudyRuns
#include "src/common/input_error.h"
#include "src/io/json/json_reader.h"

namespace adrc {

/// The scenario file's "robustness" section; absent keys stay empty.
struct RobustnessSettings {
  std::optional<int> runs;
  std::optional<SamplingMethod> sampling;
  std::optional<std::uint64_t> seed;
  std::optional<std::vector<std::string>> controllers;
  std::optional<PerturbationSpec> perturbation;
};

/// Reads a "perturbation" object (see above). Throws InputError.
PerturbationSpec PerturbationSpecFromJson(const JsonNode& node);
/// The spec in the same JSON form (groups expanded; "hardware" only when it perturbs any).
nlohmann::json PerturbationSpecToJson(const PerturbationSpec& spec);
/// Parses the --perturb text form. `what` names the option in messages. Throws InputError.
PerturbationSpec ParsePerturbationText(const std::string& text,
                                       const std::string& what = "--perturb");
/// The text form of a spec (ParsePerturbationText(PerturbationSpecToText(s)) == s).
std::string PerturbationSpecToText(const PerturbationSpec& spec);

/// For messages and reports: "none", the text form, "plants from FILE (identified)" or that
/// followed by " + " and the text form of the hardware and disturbance items.
std::string PerturbationSummary(const PerturbationSpec& spec);

/// Reads the "robustness" section of a scenario file, if any (the rest of the file is not
/// checked here; LoadScenarioFile does that). Throws InputError.
RobustnessSettings LoadRobustnessSettings(const std::string& scenario_path);
RobustnessSettings RobustnessSettingsFromJson(const nlohmann::json& scenario_json,
                                              const std::string& source);

}  // namespace adrc
