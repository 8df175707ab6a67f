#pragma once
// result.json of `adrc simulate` ("adrc.result/1", docs/output-format.md): one closed-loop run
// with what it was run from. Deterministic apart from "program" (version and commit): the same
// scenario and seed give the same bytes (no wall-clock value).
//
//   {"schema": "adrc.result/1", "program", "controller", "scenario_file", "gains_file" (null:
//    the scenario's gains), "model_file" (null: the scenario's nominal model), "scenario_hash",
//    "run" (RunResultToJson), "scenario" (ScenarioToJson, resolved),
//    "replay": {"runs_file", "index", "controller", "matches_record"} (only for --replay)}
// For a replay "scenario_file" is "<runs_file>#<index>".

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "src/io/reports/robustness_runs_json.h"
#include "src/sim/closed_loop_simulator.h"
#include "src/sim/scenario.h"

namespace adrc {

/// Where a simulated run came from (the command line's files).
struct SimulationProvenance {
  std::string controller;     ///< the controller's name ("fuzzy-adrc", …)
  std::string scenario_file;  ///< as given; replaced by "<runs_file>#<index>" for a replay
  std::optional<std::string> gains_file;
  std::optional<std::string> model_file;
};

/// The result document of one run of `scenario` (resolved: controller, gains and model as run).
nlohmann::json SimulationResultToJson(const Scenario& scenario, const RunResult& result,
                                      const SimulationProvenance& provenance,
                                      const std::optional<ReplayCheck>& replay);

/// The same, as the text of result.json (DumpJson).
std::string SimulationResultJsonText(const Scenario& scenario, const RunResult& result,
                                     const SimulationProvenance& provenance,
                                     const std::optional<ReplayCheck>& replay);

}  // namespace adrc
