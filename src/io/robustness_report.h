#pragma once
// Output of `adrc robustness` (docs/robustness.md): DIR/report.json, DIR/runs.json,
// DIR/report.md and DIR/figures/, all written atomically; and the replay of one recorded run
// (`adrc simulate --replay DIR/runs.json#k`).
//
// report.json and runs.json are deterministic: they hold no wall-clock value, thread count or
// host name, so the same command gives the same bytes whatever --threads is.
//
// runs.json ("adrc.robustness-runs/1") is self-contained for replay: it holds the resolved
// base scenario (ScenarioToJson, nominal plant), each controller's resolved configuration, the
// perturbation spec and, per run, its index, disturbance seed, the perturbed parameter values
// (exact doubles) and one compact result record per controller (RunRecordJson).

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "src/batch/plant_perturbation.h"
#include "src/batch/robustness_analysis.h"
#include "src/common/input_error.h"
#include "src/sim/closed_loop_simulator.h"
#include "src/sim/scenario.h"

namespace adrc {

inline constexpr const char* kRobustnessReportSchema = "adrc.robustness/1";
inline constexpr const char* kRobustnessRunsSchema = "adrc.robustness-runs/1";

struct RobustnessController {
  std::string name;
  ControllerConfig config;
  std::string gains_file;  ///< empty: the scenario's configuration
};

/// Everything a report is made of.
struct RobustnessBatch {
  std::string scenario_file;
  std::string model_file;  ///< --model file of the nominal model; empty: the scenario's
  Scenario scenario;       ///< the base scenario (nominal plant)
  PerturbationSpec spec;
  SamplingMethod sampling = SamplingMethod::kLhs;
  std::uint64_t base_seed = 1;
  bool partial = false;  ///< interrupted: only finished runs are reported
  std::vector<RobustnessController> controllers;
  std::size_t reference = 0;
  int bootstrap_resamples = 2000;
  std::vector<PerturbationSample> samples;
  std::vector<std::vector<RunResult>> results;  ///< [controller][run]
  std::vector<ControllerRobustness> analysis;   ///< per controller
  std::vector<PercentileEnvelope> envelopes;    ///< per controller (may be empty)
  /// Per controller, the error-norm trace of its worst run (empty traces: none).
  std::vector<ErrorNormTrace> worst_traces;
  std::string out_dir;  ///< as given on the command line (used in replay commands)
};

/// The compact per-run record of runs.json: {"status", "steps", ["divergence_reason"], "itae",
/// "iae", "ise", "rms", "max_abs" (each [x_a, y_a, x_c, y_c]), "control_effort",
/// "peak_torque", "jacobian_sigma_min", "duration"}.
nlohmann::json RunRecordJson(const RunResult& result);

/// `adrc simulate --replay <out_dir>/runs.json#<index> --controller <name>`.
std::string ReplayCommand(const std::string& out_dir, std::size_t index,
                          const std::string& controller);

/// The header of runs.json: every key but "runs" (program, the job: scenario, controllers and
/// their configurations, seeds, sampling, perturbation), in file order.
nlohmann::ordered_json RobustnessRunsHeaderJson(const RobustnessBatch& batch);

/// For `adrc robustness --resume`: the finished runs recorded in `runs_file` (the runs.json of an
/// earlier, possibly interrupted, batch of the same job) as results[controller][run], with
/// status kInterrupted for the runs it does not hold. The metrics are read back exactly (the
/// file's doubles round-trip), so a resumed report is byte-identical to an uninterrupted one.
/// Throws InputError when the file cannot be read, is not a runs file, or belongs to another
/// job (naming the first field that differs: scenario, controllers, seeds, sampling, …).
std::vector<std::vector<RunResult>> LoadFinishedRuns(const std::string& runs_file,
                                                     const RobustnessBatch& batch);

/// report.json (keys in a fixed, readable order).
nlohmann::ordered_json RobustnessReportJson(const RobustnessBatch& batch);
/// runs.json text: pretty header, one compact line per run.
std::string RobustnessRunsJsonText(const RobustnessBatch& batch);

/// Figure files, relative to the report directory (empty when not drawn).
struct RobustnessFigures {
  std::string itae_png, itae_svg;  ///< empirical CDFs
  std::string histogram_png, histogram_svg;
  std::string envelope_png, envelope_svg;
  std::string worst_png, worst_svg;
  std::string error;  ///< why figures are missing (gnuplot absent or failed), empty if drawn
};

std::string RobustnessReportMarkdown(const RobustnessBatch& batch,
                                     const RobustnessFigures& figures);
/// Plain-text summary table for stdout.
std::string RobustnessSummaryText(const RobustnessBatch& batch);

/// Draws the figures into <dir>/figures/ (gnuplot). Never throws: a failure is returned in
/// RobustnessFigures::error.
RobustnessFigures WriteRobustnessFigures(const RobustnessBatch& batch, const std::string& dir);

/// Writes report.json, runs.json, figures (unless `figures` is false) and report.md into
/// batch.out_dir. Throws std::system_error on a file-system failure.
RobustnessFigures WriteRobustnessReport(const RobustnessBatch& batch, bool figures);

/// One recorded run, ready to be simulated again.
struct ReplayRun {
  std::string runs_file;
  std::size_t index = 0;
  std::string controller;
  Scenario scenario;  ///< base scenario with the run's perturbation and the controller's config
  std::uint64_t seed = 0;
  nlohmann::json record;  ///< the recorded RunRecordJson
};

/// Parses "PATH#k" and loads run k of PATH (a runs.json) for `controller` (required when the
/// batch had more than one controller; absent: its only controller). Throws InputError naming
/// what is wrong (no '#', bad index, unknown controller, a record without that controller, …).
ReplayRun LoadReplayRun(const std::string& argument, const std::optional<std::string>& controller);

}  // namespace adrc
