#include "src/io/reports/simulation_result_json.h"

#include "src/io/inputs/scenario_json.h"
#include "src/io/json/json_writing.h"
#include "src/io/reports/run_result_json.h"

namespace adrc {

namespace {

nlohmann::json OptionalString(const std::optional<std::string>& s) {
  return s ? nlohmann::json(*s) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json SimulationResultToJson(const Scenario& scenario, const RunResult& result,
                                      const SimulationProvenance& provenance,
                                      const std::optional<ReplayCheck>& replay) {
  nlohmann::json j = {{"schema", "adrc.result/1"},
                      {"program", ProgramInfoJson()},
                      {"controller", provenance.controller},
                      {"scenario_file", provenance.scenario_file},
                      {"gains_file", OptionalString(provenance.gains_file)},
                      {"model_file", OptionalString(provenance.model_file)},
                      {"scenario_hash", ScenarioHash(scenario)}};
  j["run"] = RunResultToJson(result);
  if (replay) {
    j["scenario_file"] = replay->runs_file + "#" + std::to_string(replay->index);
    j["replay"] = {{"runs_file", replay->runs_file},
                   {"index", replay->index},
                   {"controller", replay->controller},
                   {"matches_record", replay->matches_record}};
  }
  j["scenario"] = ScenarioToJson(scenario);
  return j;
}

std::string SimulationResultJsonText(const Scenario& scenario, const RunResult& result,
                                     const SimulationProvenance& provenance,
                                     const std::optional<ReplayCheck>& replay) {
  return DumpJson(SimulationResultToJson(scenario, result, provenance, replay));
}

}  // namespace adrc
