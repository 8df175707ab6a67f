#pragma once
// compare.json of `adrc compare` ("adrc.compare/1", docs/output-format.md): the job (scenario
// file and hash, model file, seeds), per controller its gain-set file, diverged and failed runs,
// ITAE mean and std per channel, the deployment metrics' mean and worst over the seeds
// (DeploymentMetricsToJson) and every run's result (RunResultToJson), the controller with the
// lowest mean ITAE per channel, and the resolved scenario.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "src/batch/controller_comparison.h"
#include "src/sim/scenario.h"

namespace adrc {

/// What the comparison was run on, beside its results.
struct ComparisonJob {
  std::string scenario_file;
  std::optional<std::string> model_file;  ///< --model file, if given
  Scenario base;                          ///< the resolved scenario
  std::vector<std::string> controllers;   ///< names, in the order of the results
  std::vector<std::string> gains_files;   ///< per controller; empty: the scenario's gains
};

nlohmann::json ComparisonJson(const ComparisonJob& job, const ControllerComparison& comparison);

}  // namespace adrc
