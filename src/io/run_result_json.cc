#include "src/io/run_result_json.h"

#include "adrc/version.h"
#include "src/model/mobile_manipulator.h"

namespace adrc {

nlohmann::json ChannelMetricsToJson(const ChannelMetrics& m) {
  return {{"itae", m.itae}, {"iae", m.iae}, {"ise", m.ise}, {"rms", m.rms}, {"max_abs", m.max_abs}};
}

nlohmann::json RunMetricsToJson(const RunMetrics& m) {
  nlohmann::json channels = nlohmann::json::object();
  for (int i = 0; i < 4; ++i) {
    channels[kChannelNames[i]] = ChannelMetricsToJson(m.channel[static_cast<std::size_t>(i)]);
  }
  return {{"channels", channels},
          {"sum", ChannelMetricsToJson(m.sum)},
          {"control_effort", m.control_effort},
          {"peak_torque", m.peak_torque},
          {"jacobian_sigma_min", m.jacobian_sigma_min},
          {"duration", m.duration}};
}

nlohmann::json RunResultToJson(const RunResult& r) {
  nlohmann::json j = {{"status", RunStatusName(r.status)},
                      {"seed", r.seed},
                      {"steps", r.steps},
                      {"metrics", RunMetricsToJson(r.metrics)}};
  if (r.status == RunStatus::kDiverged) j["divergence_reason"] = DivergenceReasonName(r.divergence);
  return j;
}

nlohmann::json ProgramInfoJson() { return {{"version", kVersion}, {"git_commit", kGitCommit}}; }

std::string DumpJson(const nlohmann::json& json) { return json.dump(2) + "\n"; }

}  // namespace adrc
