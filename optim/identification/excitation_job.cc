#include "optim/identification/excitation_job.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "optim/identification/identification_options.h"
#include "src/common/closest_match.h"
#include "src/common/input_error.h"

namespace adrc {

namespace {

// printf into a std::string (the warnings keep the wording and number formats they had).
template <typename... Args>
std::string Printf(const char* format, Args... args) {
  char buf[512];
  std::snprintf(buf, sizeof(buf), format, args...);
  return buf;
}

}  // namespace

std::string ExcitationJob::Validate() const {
  const std::pair<const char*, double> positive[] = {{"--max-speed", limits.max_speed},
                                                     {"--max-yaw-rate", limits.max_yaw_rate},
                                                     {"--max-joint-rate", limits.max_joint_rate},
                                                     {"--gain", gain},
                                                     {"--max-torque", limits.max_torque[0]},
                                                     {"--max-torque", limits.max_torque[1]},
                                                     {"--max-torque", limits.max_torque[2]},
                                                     {"--max-torque", limits.max_torque[3]},
                                                     {"--duration", design.duration}};
  for (const auto& [flag, value] : positive) {
    if (std::string err = NotPositiveNumber(flag, value); !err.empty()) return err;
  }
  return design.Validate();
}

ExcitationJobResult RunExcitationJob(const Scenario& scenario, const ExcitationJob& job) {
  if (const std::string err = job.Validate(); !err.empty()) throw InputError(err);
  ExcitationJobResult out;
  const auto t0 = std::chrono::steady_clock::now();
  out.design = DesignExcitation(scenario.nominal, job.limits, job.design);
  out.design_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.log = SimulateExcitation(scenario, out.design.trajectory, job.limits, job.design.seed,
                               &out.stats, job.gain);
  return out;
}

std::vector<std::string> ExcitationWarnings(const ExcitationJobResult& r) {
  std::vector<std::string> out;
  if (!(r.design.condition_number < 100.0)) {
    out.push_back(
        Printf("the design is poorly conditioned (condition number %.3g; a good one is below "
               "about 10): lengthen --period, add --harmonics or --budget, or relax the limits",
               r.design.condition_number));
  }
  if (r.design.max_violation > 0.05) {
    out.push_back(
        Printf("the design exceeds the limits by %.0f %% (speed, joint range or torque): the robot "
               "cannot follow it as designed",
               100.0 * r.design.max_violation));
  }
  if (r.stats.saturated_steps > 0) {
    out.push_back(
        Printf("the torque saturated on %d control steps of the simulated log: the tracking "
               "there is not the design's",
               r.stats.saturated_steps));
  }
  return out;
}

std::array<bool, 4> ParseExcitationChannels(const std::string& list) {
  std::array<bool, 4> enabled = {false, false, false, false};
  std::stringstream ss(list);
  std::string c;
  while (std::getline(ss, c, ',')) {
    bool found = false;
    for (int i = 0; i < 4; ++i) {
      if (c == kExcitationChannelNames[i]) {
        enabled[static_cast<std::size_t>(i)] = true;
        found = true;
      }
    }
    if (!found) {
      std::string msg = "--channels: unknown motion \"" + c + "\"";
      const std::string near = ClosestMatch(c, {"V", "omega", "theta1", "theta2"});
      if (!near.empty()) msg += " (did you mean \"" + near + "\"?)";
      throw InputError(msg + "; allowed: V, omega, theta1, theta2");
    }
  }
  return enabled;
}

}  // namespace adrc
