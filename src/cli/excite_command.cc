#include "src/cli/excite_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "optim/identification/excitation.h"
#include "src/cli/cli_common.h"
#include "src/common/atomic_file.h"
#include "src/common/closest_match.h"
#include "src/common/input_error.h"
#include "src/io/identification_log.h"
#include "src/io/json_reader.h"
#include "src/io/run_result_json.h"
#include "src/io/scenario_json.h"

namespace adrc::cli {

void AddExciteCommand(CLI::App& app, ExciteOptions* o) {
  CLI::App* cmd = app.add_subcommand(
      "excite",
      "Design an exciting trajectory for identification (NLopt, minimum condition number "
      "within limits), simulate it on the scenario's plant and write the log");
  cmd->add_option("scenario", o->scenario,
                  "Scenario JSON (plant, nominal model, disturbance, noise)")
      ->required();
  cmd->add_option("--out", o->out, "Log CSV to write")->required();
  cmd->add_option("--duration", o->duration, "Log length [s]")->capture_default_str();
  cmd->add_option("--period", o->period, "Period of the Fourier series [s]")->capture_default_str();
  cmd->add_option("--harmonics", o->harmonics, "Harmonics per motion")->capture_default_str();
  cmd->add_option("--budget", o->budget, "Objective evaluations of the design")
      ->capture_default_str();
  cmd->add_option("--starts", o->starts, "Random starts of the design")->capture_default_str();
  cmd->add_option("--seed", o->seed,
                  "Seed of the design and of the disturbance (default: the scenario's)")
      ->check(SeedValidator());
  cmd->add_option("--channels", o->channels,
                  "Motions to excite: V (platform speed), omega (yaw rate), theta1, theta2")
      ->capture_default_str();
  cmd->add_option("--max-speed", o->max_speed, "|V| limit [m/s] (default 0.4)");
  cmd->add_option("--max-yaw-rate", o->max_yaw_rate, "|omega| limit [rad/s] (default 1.2)");
  cmd->add_option("--max-joint-rate", o->max_joint_rate,
                  "|theta1_dot|, |theta2_dot| limit [rad/s] (default 1.5)");
  cmd->add_option("--max-torque", o->max_torque,
                  "Nominal torque limits of the design, one value or tau_l,tau_r,tau_1,tau_2 "
                  "[N m] (default 6,6,6,14; the tracking controller clips at 1.5x)");
  cmd->add_option("--theta2-range", o->theta2_range, "Pitch range LO,HI [rad] (default -0.35,1.2)");
  cmd->add_option("--gain", o->gain, "Natural frequency of the tracking controller [rad/s]")
      ->capture_default_str();
  cmd->add_flag("--no-force", o->no_force,
                "Leave the F_x, F_y columns out (unmeasured disturbance)");
  cmd->add_option("--design", o->design, "Also write the design (coefficients, quality) as JSON");
}

namespace {

std::vector<double> ParseNumbers(const std::string& flag, const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(v)) {
      throw InputError(flag + " = \"" + text + "\": \"" + item + "\" is not a number");
    }
    out.push_back(v);
  }
  return out;
}

void Positive(const char* flag, double v) {
  if (!std::isfinite(v) || !(v > 0.0)) {
    throw InputError(std::string(flag) + " = " + FormatNumber(v) + ": must be a number > 0");
  }
}

}  // namespace

int RunExcite(const ExciteOptions& o) {
  const Scenario scenario = LoadScenarioFile(o.scenario);
  ExcitationLimits limits;
  if (o.max_speed) limits.max_speed = *o.max_speed;
  if (o.max_yaw_rate) limits.max_yaw_rate = *o.max_yaw_rate;
  if (o.max_joint_rate) limits.max_joint_rate = *o.max_joint_rate;
  Positive("--max-speed", limits.max_speed);
  Positive("--max-yaw-rate", limits.max_yaw_rate);
  Positive("--max-joint-rate", limits.max_joint_rate);
  Positive("--gain", o.gain);
  if (o.max_torque) {
    const std::vector<double> t = ParseNumbers("--max-torque", *o.max_torque);
    if (t.size() != 1 && t.size() != 4) throw InputError("--max-torque: give 1 or 4 numbers");
    for (int i = 0; i < 4; ++i)
      limits.max_torque[static_cast<std::size_t>(i)] =
          t.size() == 1 ? t[0] : t[static_cast<std::size_t>(i)];
    for (double v : limits.max_torque) Positive("--max-torque", v);
  }
  if (o.theta2_range) {
    const std::vector<double> r = ParseNumbers("--theta2-range", *o.theta2_range);
    if (r.size() != 2 || !(r[0] < r[1]))
      throw InputError("--theta2-range: give LO,HI with LO < HI");
    limits.theta2_min = r[0];
    limits.theta2_max = r[1];
  }
  ExcitationDesignOptions d;
  d.duration = o.duration;
  d.period = o.period;
  d.harmonics = o.harmonics;
  d.budget = o.budget;
  d.starts = o.starts;
  d.seed = o.seed.value_or(scenario.seed);
  d.enabled = {false, false, false, false};
  {
    std::stringstream ss(o.channels);
    std::string c;
    while (std::getline(ss, c, ',')) {
      bool found = false;
      for (int i = 0; i < 4; ++i) {
        if (c == kExcitationChannelNames[i]) {
          d.enabled[static_cast<std::size_t>(i)] = true;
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
  }
  Positive("--duration", o.duration);
  // The output files' directories, before any work (the log would otherwise be lost to a
  // design file that cannot be written, or the other way round).
  for (const std::optional<std::string>& file : {std::optional<std::string>(o.out), o.design}) {
    if (!file) continue;
    const std::filesystem::path dir = std::filesystem::path(*file).parent_path();
    std::error_code ec;
    if (!dir.empty()) std::filesystem::create_directories(dir, ec);
    if (!dir.empty() && (ec || !std::filesystem::is_directory(dir))) {
      throw InputError(*file + ": cannot create its directory " + dir.string() +
                       (ec ? ": " + ec.message() : std::string()));
    }
  }

  const auto t0 = std::chrono::steady_clock::now();
  const ExcitationDesign design = DesignExcitation(scenario.nominal, limits, d);
  const double design_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ExcitationRunStats stats;
  const std::vector<LogSample> rows =
      SimulateExcitation(scenario, design.trajectory, limits, d.seed, &stats, o.gain);
  WriteFileAtomically(o.out, FormatIdentificationLog(rows, !o.no_force));

  std::printf("excitation for %s: %zu rows, %.4g s at %.4g s\n", scenario.name.c_str(), rows.size(),
              o.duration, scenario.controller.sample_time);
  std::printf(
      "  design: condition number %.4g (best random start) -> %.4g after %d evaluations "
      "(%s, %.2f s); limit excess %.3g\n",
      design.initial_condition_number, design.condition_number, design.evaluations,
      design.nlopt_result.c_str(), design_seconds, design.max_violation);
  std::printf("  design parameters:");
  for (const std::string& n : design.design_parameters) std::printf(" %s", n.c_str());
  if (!design.inseparable_parameters.empty()) {
    std::printf("; inseparable by any trajectory:");
    for (const std::string& n : design.inseparable_parameters) std::printf(" %s", n.c_str());
  }
  std::printf(
      "\n  peak torque %.3g %.3g %.3g %.3g N m, saturated steps %d, rms velocity tracking "
      "error %.3g %.3g %.3g %.3g rad/s\n",
      stats.peak_torque[0], stats.peak_torque[1], stats.peak_torque[2], stats.peak_torque[3],
      stats.saturated_steps, stats.rms_tracking_error[0], stats.rms_tracking_error[1],
      stats.rms_tracking_error[2], stats.rms_tracking_error[3]);
  std::printf("wrote %s\n", o.out.c_str());
  // A log is still written, but say when it is unlikely to serve (thresholds: a condition
  // number far above the ≈ 1.1–3 of a good design, limits exceeded by more than 5 %, or a
  // robot that could not follow the design).
  if (!(design.condition_number < 100.0)) {
    std::fprintf(stderr,
                 "warning: the design is poorly conditioned (condition number %.3g; a good one is "
                 "below about 10): lengthen --period, add --harmonics or --budget, or relax the "
                 "limits\n",
                 design.condition_number);
  }
  if (design.max_violation > 0.05) {
    std::fprintf(stderr,
                 "warning: the design exceeds the limits by %.0f %% (speed, joint range or "
                 "torque): the robot cannot follow it as designed\n",
                 100.0 * design.max_violation);
  }
  if (stats.saturated_steps > 0) {
    std::fprintf(stderr,
                 "warning: the torque saturated on %d control steps of the simulated log: "
                 "the tracking there is not the design's\n",
                 stats.saturated_steps);
  }
  if (o.design) {
    nlohmann::json channels = nlohmann::json::object();
    for (int c = 0; c < 4; ++c) {
      const FourierChannel& ch = design.trajectory.channel[static_cast<std::size_t>(c)];
      channels[kExcitationChannelNames[c]] = {{"center", ch.center}, {"a", ch.a}, {"b", ch.b}};
    }
    const nlohmann::json j = {{"schema", "adrc.excitation/1"},
                              {"program", ProgramInfoJson()},
                              {"scenario_file", o.scenario},
                              {"log", o.out},
                              {"period", design.trajectory.period},
                              {"harmonics", design.trajectory.harmonics},
                              {"ramp", design.trajectory.ramp},
                              {"duration", design.trajectory.duration},
                              {"channels", channels},
                              {"limits",
                               {{"max_speed", limits.max_speed},
                                {"max_yaw_rate", limits.max_yaw_rate},
                                {"max_joint_rate", limits.max_joint_rate},
                                {"theta2_range", {limits.theta2_min, limits.theta2_max}},
                                {"max_torque", limits.max_torque}}},
                              {"condition_number", design.condition_number},
                              {"initial_condition_number", design.initial_condition_number},
                              {"max_violation", design.max_violation},
                              {"evaluations", design.evaluations},
                              {"design_parameters", design.design_parameters},
                              {"inseparable_parameters", design.inseparable_parameters},
                              {"seed", d.seed}};
    WriteFileAtomically(*o.design, DumpJson(j));
    std::printf("wrote %s\n", o.design->c_str());
  }
  return 0;
}

}  // namespace adrc::cli
