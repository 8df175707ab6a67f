#include "src/io/reports/compare_json.h"

#include "src/io/inputs/scenario_json.h"
#include "src/io/json/json_writing.h"
#include "src/io/reports/run_result_json.h"
#include "src/model/task_space.h"

namespace adrc {

namespace {

using nlohmann::json;

const char* ChannelKey(std::size_t ch) { return ch < 4 ? kChannelNames[ch] : "sum"; }

json ControllerJson(const ComparisonJob& job, const ControllerComparison& cmp, std::size_t c) {
  json runs = json::array();
  for (const RunResult& r : cmp.results[c]) runs.push_back(RunResultToJson(r));
  json summary = json::object();
  for (std::size_t ch = 0; ch < kComparisonChannels; ++ch) {
    summary[ChannelKey(ch)] = {{"mean", cmp.itae[c][ch].mean}, {"std", cmp.itae[c][ch].std}};
  }
  const std::string& gains = job.gains_files[c];
  return {{"controller", job.controllers[c]},
          {"gains_file", gains.empty() ? json("scenario") : json(gains)},
          {"diverged_runs", cmp.diverged[c]},
          {"failed_runs", cmp.failed[c]},
          {"deployment",
           {{"mean", DeploymentMetricsToJson(cmp.deployment[c].mean)},
            {"worst", DeploymentMetricsToJson(cmp.deployment[c].worst)}}},
          {"itae", summary},
          {"runs", runs}};
}

}  // namespace

json ComparisonJson(const ComparisonJob& job, const ControllerComparison& cmp) {
  json controllers = json::array();
  for (std::size_t c = 0; c < cmp.results.size(); ++c) {
    controllers.push_back(ControllerJson(job, cmp, c));
  }
  json winners = json::object();
  for (std::size_t ch = 0; ch < kComparisonChannels; ++ch) {
    winners[ChannelKey(ch)] = job.controllers[cmp.best[ch]];
  }
  json j = {{"schema", "adrc.compare/1"},
            {"program", ProgramInfoJson()},
            {"scenario_file", job.scenario_file},
            {"model_file", job.model_file ? json(*job.model_file) : json(nullptr)},
            {"scenario_hash", ScenarioHash(job.base)},
            {"seeds", cmp.seeds},
            {"metric", "ITAE [m·s²] per channel, mean and sample std over the seeds"},
            {"lowest_mean_itae", winners},
            {"controllers", controllers}};
  j["scenario"] = ScenarioToJson(job.base);
  return j;
}

}  // namespace adrc
