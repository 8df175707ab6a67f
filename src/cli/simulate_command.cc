#include "src/cli/simulate_command.h"

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "src/cli/cli_common.h"
#include "src/common/atomic_file.h"
#include "src/common/input_error.h"
#include "src/common/number_format.h"
#include "src/common/output_marker.h"
#include "src/control/controller.h"
#include "src/io/reports/robustness_runs_json.h"
#include "src/io/reports/run_result_json.h"
#include "src/io/reports/simulation_result_json.h"
#include "src/io/reports/trace_csv.h"
#include "src/model/task_space.h"
#include "src/plot/run_figures.h"
#include "src/sim/controller_for_plant.h"

namespace adrc::cli {

void AddSimulateCommand(CLI::App& app, SimulateOptions* o) {
  CLI::App* cmd = app.add_subcommand(
      "simulate", "Run one closed loop and write result.json, trace.csv and figures");
  cmd->add_option("scenario", o->scenario,
                  "Scenario JSON file (e.g. scenarios/paper.json); not with --replay");
  cmd->add_option("--controller", o->controller,
                  "Controller to run instead of the scenario's: fuzzy-adrc, adrc, ladrc, ctc-pd");
  cmd->add_option("--gains", o->gains,
                  "Gain-set file (adrc.gains/1, e.g. from adrc tune) replacing the scenario's "
                  "controller configuration");
  AddModelOption(cmd, &o->model);
  cmd->add_option("--seed", o->seed, "Disturbance/noise seed (default: the scenario's seed)")
      ->check(SeedValidator());
  cmd->add_option("--replay", o->replay,
                  "Re-run run K of an adrc robustness batch exactly: DIR/runs.json#K (with "
                  "--controller NAME when the batch had several controllers)");
  cmd->add_option("--out", o->out, "Output directory")->capture_default_str();
  cmd->add_flag("--no-trace", o->no_trace,
                "Do not write trace.csv (nor the figures); an earlier run's in --out are removed");
  cmd->add_flag("--no-figures", o->no_figures,
                "Do not draw figures; an earlier run's in --out are removed");
}

namespace {

// --replay takes everything from the runs file: refuse what would contradict it.
void CheckReplayOptions(const SimulateOptions& o) {
  if (!o.scenario.empty()) {
    throw InputError("--replay takes the scenario from " + *o.replay +
                     "; leave out the SCENARIO argument (" + o.scenario + ")");
  }
  if (o.gains) throw InputError("--replay takes the gains from the runs file; drop --gains");
  if (o.seed) throw InputError("--replay takes the seed from the runs file; drop --seed");
  if (o.model) {
    throw InputError("--replay takes the nominal model from the runs file; drop --model");
  }
}

// The run to simulate: the scenario resolved (controller, gains, model) and its seed.
struct SimulationInput {
  Scenario scenario;
  std::uint64_t seed = 0;
  std::optional<ReplayRun> replay;
};

SimulationInput LoadSimulation(const SimulateOptions& o) {
  SimulationInput in;
  if (o.replay) {
    in.replay = LoadReplayRun(*o.replay, o.controller);
    in.scenario = in.replay->scenario;
  } else {
    in.scenario = LoadScenarioForRun(o.scenario, o.controller, o.gains);
  }
  if (o.model) ApplyModelFile(*o.model, &in.scenario);
  in.seed = in.replay ? in.replay->seed : o.seed.value_or(in.scenario.seed);
  return in;
}

// Runs the closed loop, writing every step to `trace_path` (atomically) unless it is empty.
// `wall` gets the run's wall time [s] (the trace's writing included).
RunResult RunWithTrace(const SimulationInput& in, const std::filesystem::path& trace_path,
                       double* wall) {
  auto controller =
      MakeControllerForPlant(in.scenario.controller, in.scenario.nominal, in.scenario.hardware);
  const auto t0 = std::chrono::steady_clock::now();
  RunResult result;
  if (trace_path.empty()) {
    result = RunClosedLoop(in.scenario, *controller, in.seed);
  } else {
    AtomicFileWriter trace_file(trace_path);
    CsvTraceWriter writer(trace_file.stream());
    result = RunClosedLoop(in.scenario, *controller, in.seed, &writer);
    trace_file.Commit();
  }
  *wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

// Which failure criterion tripped, when, and its bound.
void PrintFailure(const SimulationConfig& sim, const RunResult& result) {
  const FailureCriteria& f = sim.failure;
  std::string bound;
  switch (result.failure) {
    case FailureReason::kTrackingError:
      bound = "|e| > " + FormatNumber(f.tracking_error) + " m";
      break;
    case FailureReason::kSaturation:
      bound = "saturated > " + FormatNumber(f.saturation_time) + " s";
      break;
    case FailureReason::kHeading:
      bound = "|phi - phi(0)| > " + FormatNumber(f.heading_change) + " rad";
      break;
    case FailureReason::kNone:
      break;
  }
  std::printf("  failed: %s (%s) at t = %.4g s\n",
              std::string(FailureReasonName(result.failure)).c_str(), bound.c_str(),
              result.metrics.duration);
}

// Per actuator what the drives had to deliver; the heading's excursion and peak rate.
void PrintDeployment(const RunMetrics& m) {
  const DeploymentMetrics& d = m.deployment;
  std::printf("  %-6s %8s %12s %12s %12s %12s %12s\n", "torque", "sat [%]", "peak dem.",
              "peak appl.", "t >= t_s", "RMS", "TV [N·m]");
  for (std::size_t i = 0; i < d.actuator.size(); ++i) {
    const ActuatorMetrics& a = d.actuator[i];
    std::printf("  %-6s %8.3g %12.4g %12.4g %12.4g %12.4g %12.4g\n", kActuatorNames[i],
                100.0 * a.saturation_fraction, a.peak_demanded, a.peak_applied,
                a.peak_applied_after_start, a.rms_applied, a.total_variation);
  }
  std::printf(
      "  torques [N·m] (t_s = %g s); longest saturation %.4g s; heading excursion %.4g rad, "
      "peak heading rate %.4g rad/s\n",
      m.window_start, d.longest_saturation, d.heading_excursion, d.peak_heading_rate);
}

// The status line, the metrics table and the deployment block.
void PrintRunSummary(const std::string& controller_name, const SimulationInput& in,
                     const RunResult& result, double wall) {
  const RunMetrics& m = result.metrics;
  std::printf("%s on %s, seed %llu: %s after %ld steps (%.3f s wall)\n", controller_name.c_str(),
              in.scenario.name.c_str(), static_cast<unsigned long long>(in.seed),
              std::string(RunStatusName(result.status)).c_str(), result.steps, wall);
  if (result.status == RunStatus::kDiverged) {
    std::printf("  diverged: %s\n", std::string(DivergenceReasonName(result.divergence)).c_str());
  }
  if (result.status == RunStatus::kFailed) PrintFailure(in.scenario.simulation, result);
  std::printf("  %-6s %12s %12s %12s %12s\n", "", "ITAE", "IAE", "RMS [m]", "max|e| [m]");
  for (int i = 0; i < 4; ++i) {
    const ChannelMetrics& c = m.channel[static_cast<std::size_t>(i)];
    std::printf("  %-6s %12.5g %12.5g %12.5g %12.5g\n", kChannelNames[i], c.itae, c.iae, c.rms,
                c.max_abs);
  }
  std::printf("  %-6s %12.5g %12.5g %12.5g %12.5g\n", "sum", m.sum.itae, m.sum.iae, m.sum.rms,
              m.sum.max_abs);
  std::printf("  %-6s %12.5g %12.5g %12.5g %12.5g   (t >= t_s = %g s)\n", "window", m.window.itae,
              m.window.iae, m.window.rms, m.window.max_abs, m.window_start);
  std::printf("  control effort %.5g N²m²s, peak torque %.4g N·m, min σ(J) %.3g\n",
              m.control_effort, m.peak_torque, m.jacobian_sigma_min);
  PrintDeployment(m);
}

void PrintReplayCheck(const ReplayCheck& check) {
  std::printf("replay of run %zu (%s) from %s: %s\n", check.index, check.controller.c_str(),
              check.runs_file.c_str(),
              check.matches_record ? "reproduces its record exactly"
                                   : "DIFFERS from its record (different build or platform?)");
}

// A folder written by an earlier `simulate` (it holds a result.json) may hold a trace and
// figures this run did not write (--no-trace, --no-figures): they would be taken for this
// run's, so they go. Another command's folder keeps its figures.
void RemoveEarlierRunsOutputs(const SimulateOptions& o, const std::filesystem::path& out,
                              bool earlier_simulate) {
  if (!earlier_simulate) return;
  std::error_code ec;
  const bool trace = o.no_trace && std::filesystem::remove(out / "trace.csv", ec);
  const int figures = o.no_trace || o.no_figures ? RemoveRunFigures((out / "figures").string()) : 0;
  if (trace || figures > 0) {
    std::printf("removed the earlier run's %s%s%s in %s\n", trace ? "trace.csv" : "",
                trace && figures > 0 ? " and " : "", figures > 0 ? "figures" : "", out.c_str());
  }
}

void DrawFigures(const std::filesystem::path& trace_path, const std::filesystem::path& out,
                 const std::string& controller_name, const Scenario& scenario) {
  RunFigureData data{trace_path.string(), controller_name, scenario.name};
  data.torque_limits = scenario.hardware.actuators.torque_limit;
  const std::vector<FigureFiles> f = DrawRunFigures(data, (out / "figures").string());
  std::printf("figures: %s (and .svg)\n", PngPaths(f).c_str());
}

}  // namespace

int RunSimulate(const SimulateOptions& o) {
  if (o.replay) {
    CheckReplayOptions(o);
  } else if (o.scenario.empty()) {
    // A usage error, as for a missing positional argument (exit code 1).
    std::fprintf(stderr,
                 "error: a scenario file is required (or --replay DIR/runs.json#K); see adrc "
                 "simulate --help\n");
    return 1;
  }
  RequireNonEmptyPath(o.out, "--out");
  const SimulationInput in = LoadSimulation(o);
  PrepareOutputDirectory(o.out);
  const std::filesystem::path out(o.out);
  const bool earlier_simulate = std::filesystem::exists(out / "result.json");
  MarkOutputIncomplete(out, "adrc simulate");
  const std::filesystem::path trace_path = out / "trace.csv";
  const std::string controller_name(ControllerName(in.scenario.controller.kind));

  double wall = 0.0;
  const RunResult result =
      RunWithTrace(in, o.no_trace ? std::filesystem::path() : trace_path, &wall);
  std::optional<ReplayCheck> check;
  if (in.replay) check = CheckReplay(*in.replay, result);
  WriteFileAtomically(
      out / "result.json",
      SimulationResultJsonText(in.scenario, result, {controller_name, o.scenario, o.gains, o.model},
                               check));

  PrintRunSummary(controller_name, in, result, wall);
  if (check) PrintReplayCheck(*check);
  std::printf("wrote %s\n", (out / "result.json").c_str());
  if (!o.no_trace) {
    std::printf("wrote %s\n", trace_path.c_str());
    if (!o.no_figures) DrawFigures(trace_path, out, controller_name, in.scenario);
  }
  RemoveEarlierRunsOutputs(o, out, earlier_simulate);
  MarkOutputComplete(out);
  if (check && !check->matches_record) return 4;
  return result.status == RunStatus::kCompleted ? 0 : 3;
}

}  // namespace adrc::cli
