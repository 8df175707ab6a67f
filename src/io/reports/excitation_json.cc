#include "src/io/reports/excitation_json.h"

#include "src/common/atomic_file.h"
#include "src/io/json/json_writing.h"

namespace adrc {

using nlohmann::json;

namespace {

json LimitsJson(const ExcitationLimits& limits) {
  return {{"max_speed", limits.max_speed},
          {"max_yaw_rate", limits.max_yaw_rate},
          {"max_joint_rate", limits.max_joint_rate},
          {"theta2_range", {limits.theta2_min, limits.theta2_max}},
          {"max_torque", limits.max_torque}};
}

}  // namespace

json ExcitationDesignToJson(const ExcitationDesign& design, const ExcitationDesignReportInput& in) {
  json channels = json::object();
  for (int c = 0; c < 4; ++c) {
    const FourierChannel& ch = design.trajectory.channel[static_cast<std::size_t>(c)];
    channels[kExcitationChannelNames[c]] = {{"center", ch.center}, {"a", ch.a}, {"b", ch.b}};
  }
  return {{"schema", kExcitationSchema},
          {"program", ProgramInfoJson()},
          {"scenario_file", in.scenario_file},
          {"log", in.log_file},
          {"period", design.trajectory.period},
          {"harmonics", design.trajectory.harmonics},
          {"ramp", design.trajectory.ramp},
          {"duration", design.trajectory.duration},
          {"channels", channels},
          {"limits", LimitsJson(in.limits)},
          {"condition_number", design.condition_number},
          {"initial_condition_number", design.initial_condition_number},
          {"max_violation", design.max_violation},
          {"evaluations", design.evaluations},
          {"design_parameters", design.design_parameters},
          {"inseparable_parameters", design.inseparable_parameters},
          {"seed", in.seed}};
}

void WriteExcitationDesign(const std::string& path, const ExcitationDesign& design,
                           const ExcitationDesignReportInput& input) {
  WriteFileAtomically(path, DumpJson(ExcitationDesignToJson(design, input)));
}

}  // namespace adrc
