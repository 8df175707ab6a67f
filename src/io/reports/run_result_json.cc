#include "src/io/reports/run_result_json.h"

#include "src/model/mobile_manipulator.h"

namespace adrc {

nlohmann::json ChannelMetricsToJson(const ChannelMetrics& m) {
  return {{"itae", m.itae}, {"iae", m.iae}, {"ise", m.ise}, {"rms", m.rms}, {"max_abs", m.max_abs}};
}

nlohmann::json DeploymentMetricsToJson(const DeploymentMetrics& d) {
  nlohmann::json actuators = nlohmann::json::object();
  for (std::size_t i = 0; i < d.actuator.size(); ++i) {
    const ActuatorMetrics& a = d.actuator[i];
    actuators[kActuatorNames[i]] = {{"saturation_fraction", a.saturation_fraction},
                                    {"peak_demanded", a.peak_demanded},
                                    {"peak_applied", a.peak_applied},
                                    {"peak_applied_after_start", a.peak_applied_after_start},
                                    {"rms_applied", a.rms_applied},
                                    {"total_variation", a.total_variation}};
  }
  return {{"actuators", actuators},
          {"longest_saturation", d.longest_saturation},
          {"heading_excursion", d.heading_excursion},
          {"peak_heading_rate", d.peak_heading_rate}};
}

nlohmann::json RunMetricsToJson(const RunMetrics& m) {
  nlohmann::json channels = nlohmann::json::object();
  for (int i = 0; i < 4; ++i) {
    channels[kChannelNames[i]] = ChannelMetricsToJson(m.channel[static_cast<std::size_t>(i)]);
  }
  nlohmann::json window = ChannelMetricsToJson(m.window);
  window["start"] = m.window_start;
  return {{"channels", channels},
          {"sum", ChannelMetricsToJson(m.sum)},
          {"window", window},
          {"deployment", DeploymentMetricsToJson(m.deployment)},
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
  if (r.status == RunStatus::kFailed) j["failure_reason"] = FailureReasonName(r.failure);
  return j;
}

}  // namespace adrc
