#include "src/cli/excite_command.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <sstream>

#include "optim/identification/excitation_job.h"
#include "src/cli/cli_common.h"
#include "src/common/atomic_file.h"
#include "src/common/input_error.h"
#include "src/io/inputs/identification_log.h"
#include "src/io/inputs/scenario_json.h"
#include "src/io/reports/excitation_json.h"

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

ExcitationLimits LimitsOf(const ExciteOptions& o) {
  ExcitationLimits limits;
  if (o.max_speed) limits.max_speed = *o.max_speed;
  if (o.max_yaw_rate) limits.max_yaw_rate = *o.max_yaw_rate;
  if (o.max_joint_rate) limits.max_joint_rate = *o.max_joint_rate;
  if (o.max_torque) {
    const std::vector<double> t = ParseNumbers("--max-torque", *o.max_torque);
    if (t.size() != 1 && t.size() != 4) throw InputError("--max-torque: give 1 or 4 numbers");
    for (std::size_t i = 0; i < 4; ++i) limits.max_torque[i] = t.size() == 1 ? t[0] : t[i];
  }
  if (o.theta2_range) {
    const std::vector<double> r = ParseNumbers("--theta2-range", *o.theta2_range);
    if (r.size() != 2 || !(r[0] < r[1]))
      throw InputError("--theta2-range: give LO,HI with LO < HI");
    limits.theta2_min = r[0];
    limits.theta2_max = r[1];
  }
  return limits;
}

ExcitationJob JobOf(const ExciteOptions& o, const Scenario& scenario) {
  ExcitationJob job;
  job.limits = LimitsOf(o);
  job.gain = o.gain;
  job.design.duration = o.duration;
  job.design.period = o.period;
  job.design.harmonics = o.harmonics;
  job.design.budget = o.budget;
  job.design.starts = o.starts;
  job.design.seed = o.seed.value_or(scenario.seed);
  job.design.enabled = ParseExcitationChannels(o.channels);
  return job;
}

void PrintSummary(const Scenario& scenario, const ExciteOptions& o, const ExcitationJobResult& r) {
  const ExcitationDesign& design = r.design;
  const ExcitationRunStats& stats = r.stats;
  std::printf("excitation for %s: %zu rows, %.4g s at %.4g s\n", scenario.name.c_str(),
              r.log.size(), o.duration, scenario.controller.sample_time);
  std::printf(
      "  design: condition number %.4g (best random start) -> %.4g after %d evaluations "
      "(%s, %.2f s); limit excess %.3g\n",
      design.initial_condition_number, design.condition_number, design.evaluations,
      design.nlopt_result.c_str(), r.design_seconds, design.max_violation);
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
}

}  // namespace

int RunExcite(const ExciteOptions& o) {
  RequireNonEmptyPath(o.out, "--out");
  if (o.design) RequireNonEmptyPath(*o.design, "--design");
  const Scenario scenario = LoadScenarioFile(o.scenario);
  const ExcitationJob job = JobOf(o, scenario);
  if (const std::string err = job.Validate(); !err.empty()) throw InputError(err);
  // The output files' directories, last before the work (the log would otherwise be lost to a
  // design file that cannot be written, or the other way round).
  PrepareOutputFile(o.out, "--out");
  if (o.design) PrepareOutputFile(*o.design, "--design");

  const ExcitationJobResult r = RunExcitationJob(scenario, job);
  WriteFileAtomically(o.out, FormatIdentificationLog(r.log, !o.no_force));
  PrintSummary(scenario, o, r);
  std::printf("wrote %s\n", o.out.c_str());
  for (const std::string& w : ExcitationWarnings(r))
    std::fprintf(stderr, "warning: %s\n", w.c_str());
  if (o.design) {
    ExcitationDesignReportInput in;
    in.scenario_file = o.scenario;
    in.log_file = o.out;
    in.limits = job.limits;
    in.seed = job.design.seed;
    WriteExcitationDesign(*o.design, r.design, in);
    std::printf("wrote %s\n", o.design->c_str());
  }
  return 0;
}

}  // namespace adrc::cli
