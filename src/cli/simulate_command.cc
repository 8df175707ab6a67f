#include "src/cli/simulate_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "src/cli/cli_common.h"
#include "src/common/atomic_file.h"
#include "src/common/input_error.h"
#include "src/io/robustness_runs_json.h"
#include "src/io/run_result_json.h"
#include "src/io/scenario_json.h"
#include "src/io/trace_csv.h"
#include "src/model/mobile_manipulator.h"
#include "src/plot/gnuplot_figures.h"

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
  cmd->add_flag("--no-trace", o->no_trace, "Do not write trace.csv (nor the figures)");
  cmd->add_flag("--no-figures", o->no_figures, "Do not draw figures");
}

int RunSimulate(const SimulateOptions& o) {
  std::optional<ReplayRun> replay;
  if (o.replay) {
    if (!o.scenario.empty()) {
      throw InputError("--replay takes the scenario from " + *o.replay +
                       "; leave out the SCENARIO argument (" + o.scenario + ")");
    }
    if (o.gains) throw InputError("--replay takes the gains from the runs file; drop --gains");
    if (o.seed) throw InputError("--replay takes the seed from the runs file; drop --seed");
    if (o.model) {
      throw InputError("--replay takes the nominal model from the runs file; drop --model");
    }
    replay = LoadReplayRun(*o.replay, o.controller);
  } else if (o.scenario.empty()) {
    // A usage error, as for a missing positional argument (exit code 1).
    std::fprintf(stderr,
                 "error: a scenario file is required (or --replay DIR/runs.json#K); see adrc "
                 "simulate --help\n");
    return 1;
  }
  Scenario scenario =
      replay ? replay->scenario : LoadScenarioForRun(o.scenario, o.controller, o.gains);
  if (o.model) ApplyModelFile(*o.model, &scenario);
  const std::uint64_t seed = replay ? replay->seed : o.seed.value_or(scenario.seed);
  const std::filesystem::path out(o.out);
  const std::string controller_name(ControllerName(scenario.controller.kind));

  auto controller = MakeController(scenario.controller, scenario.nominal);
  const auto t0 = std::chrono::steady_clock::now();
  RunResult result;
  const std::filesystem::path trace_path = out / "trace.csv";
  if (o.no_trace) {
    result = RunClosedLoop(scenario, *controller, seed);
  } else {
    AtomicFileWriter trace_file(trace_path);
    CsvTraceWriter writer(trace_file.stream());
    result = RunClosedLoop(scenario, *controller, seed, &writer);
    trace_file.Commit();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  nlohmann::json j = {{"schema", "adrc.result/1"},
                      {"program", ProgramInfoJson()},
                      {"controller", controller_name},
                      {"scenario_file", o.scenario},
                      {"gains_file", o.gains ? nlohmann::json(*o.gains) : nlohmann::json(nullptr)},
                      {"model_file", o.model ? nlohmann::json(*o.model) : nlohmann::json(nullptr)},
                      {"scenario_hash", ScenarioHash(scenario)}};
  j["run"] = RunResultToJson(result);
  bool replay_matches = true;
  if (replay) {
    replay_matches = RunRecordJson(result) == replay->record;
    j["scenario_file"] = replay->runs_file + "#" + std::to_string(replay->index);
    j["replay"] = {{"runs_file", replay->runs_file},
                   {"index", replay->index},
                   {"controller", replay->controller},
                   {"matches_record", replay_matches}};
  }
  j["scenario"] = ScenarioToJson(scenario);
  WriteFileAtomically(out / "result.json", DumpJson(j));

  const RunMetrics& m = result.metrics;
  std::printf("%s on %s, seed %llu: %s after %ld steps (%.3f s wall)\n", controller_name.c_str(),
              scenario.name.c_str(), static_cast<unsigned long long>(seed),
              std::string(RunStatusName(result.status)).c_str(), result.steps, wall);
  if (result.status == RunStatus::kDiverged) {
    std::printf("  diverged: %s\n", std::string(DivergenceReasonName(result.divergence)).c_str());
  }
  std::printf("  %-6s %12s %12s %12s %12s\n", "", "ITAE", "IAE", "RMS [m]", "max|e| [m]");
  for (int i = 0; i < 4; ++i) {
    const ChannelMetrics& c = m.channel[static_cast<std::size_t>(i)];
    std::printf("  %-6s %12.5g %12.5g %12.5g %12.5g\n", kChannelNames[i], c.itae, c.iae, c.rms,
                c.max_abs);
  }
  std::printf("  %-6s %12.5g %12.5g %12.5g %12.5g\n", "sum", m.sum.itae, m.sum.iae, m.sum.rms,
              m.sum.max_abs);
  std::printf("  control effort %.5g N²m²s, peak torque %.4g N·m, min σ(J) %.3g\n",
              m.control_effort, m.peak_torque, m.jacobian_sigma_min);
  if (replay) {
    std::printf("replay of run %zu (%s) from %s: %s\n", replay->index, replay->controller.c_str(),
                replay->runs_file.c_str(),
                replay_matches ? "reproduces its record exactly"
                               : "DIFFERS from its record (different build or platform?)");
  }
  std::printf("wrote %s\n", (out / "result.json").c_str());
  if (!o.no_trace) {
    std::printf("wrote %s\n", trace_path.c_str());
    if (!o.no_figures) {
      const std::filesystem::path fig = out / "figures";
      std::filesystem::create_directories(fig);
      const FigureFiles paths =
          PlotPlanarPaths(trace_path.string(), (fig / "paths").string(),
                          controller_name + " on " + scenario.name + ": desired and actual paths");
      const FigureFiles ex = PlotErrorComparison(
          {{controller_name, trace_path.string()}}, "e_xa", "x error of the end effector [mm]",
          (fig / "error-x").string(), "End-effector x error (" + scenario.name + ")");
      const FigureFiles ey = PlotErrorComparison(
          {{controller_name, trace_path.string()}}, "e_ya", "y error of the end effector [mm]",
          (fig / "error-y").string(), "End-effector y error (" + scenario.name + ")");
      std::printf("figures: %s, %s, %s (and .svg)\n", paths.png.c_str(), ex.png.c_str(),
                  ey.png.c_str());
    }
  }
  if (!replay_matches) return 4;
  return result.status == RunStatus::kCompleted ? 0 : 3;
}

}  // namespace adrc::cli
