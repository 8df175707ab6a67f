#pragma once
// runs.json of `adrc robustness` ("adrc.robustness-runs/1", docs/robustness.md): written, read
// back by --resume, and one run of it loaded for `adrc simulate --replay DIR/runs.json#k`.
//
// The file is deterministic (no wall-clock value, thread count or host name) and self-contained
// for replay: it holds the resolved base scenario (ScenarioToJson, nominal plant), each
// controller's resolved configuration, the perturbation spec and, per run, its index,
// disturbance seed, the perturbed parameter values (exact doubles) and one compact result
// record per controller (RunRecordJson).

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "src/batch/robustness_study.h"
#include "src/common/input_error.h"
#include "src/sim/closed_loop_simulator.h"
#include "src/sim/scenario.h"

namespace adrc {

inline constexpr const char* kRobustnessRunsSchema = "adrc.robustness-runs/1";

/// The compact per-run record of runs.json: {"status", "steps", ["divergence_reason"],
/// ["failure_reason"], "itae", "iae", "ise", "rms", "max_abs" (each [x_a, y_a, x_c, y_c]),
/// "control_effort", "peak_torque", "jacobian_sigma_min", "duration",
/// "peak_applied_after_start", "saturation_fraction", "total_variation" (each [τ_l, τ_r, τ1,
/// τ2]), "heading_excursion"}: the fields of VisitRunRecord (src/batch/run_record.h), which
/// SameRecord compares too.
nlohmann::json RunRecordJson(const RunResult& result);

/// `adrc simulate --replay <out_dir>/runs.json#<index> --controller <name>`.
std::string ReplayCommand(const std::string& out_dir, std::size_t index,
                          const std::string& controller);

/// The first keys of runs.json and report.json: {"schema": schema, "program", "partial",
/// "scenario_file", "model_file" (null: the scenario's nominal model)}.
nlohmann::ordered_json RobustnessFileHeadJson(const char* schema, const RobustnessStudy& study);

/// The header of runs.json: every key but "runs" (program, the job: scenario, controllers and
/// their configurations, seeds, sampling, perturbation), in file order.
nlohmann::ordered_json RobustnessRunsHeaderJson(const RobustnessStudy& study);

/// The header's keys that identify the job, as --resume compares them: every key but program,
/// partial and the file paths; the controllers without their gains files, the perturbation
/// without an identification's file name.
nlohmann::json RobustnessJobJson(const RobustnessStudy& study);

/// runs.json: pretty header, one compact line per run (streamed: no copy of the whole text).
void WriteRobustnessRunsJson(std::ostream& out, const RobustnessStudy& study);
/// The same, as a string.
std::string RobustnessRunsJsonText(const RobustnessStudy& study);

/// For `adrc robustness --resume`: the finished runs recorded in `runs_file` (the runs.json of an
/// earlier, possibly interrupted, batch of the same job) as results[controller][run], with
/// status kInterrupted for the runs it does not hold. The metrics are read back exactly (the
/// file's doubles round-trip), so a resumed report is byte-identical to an uninterrupted one.
/// Throws InputError when the file cannot be read, is not a runs file, or belongs to another
/// job (naming the first field that differs: scenario, controllers, seeds, sampling, …).
std::vector<std::vector<RunResult>> LoadFinishedRuns(const std::string& runs_file,
                                                     const RobustnessStudy& study);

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

/// What a replay found: which recorded run it re-ran and whether the new result's record
/// (RunRecordJson) equals the recorded one exactly.
struct ReplayCheck {
  std::string runs_file;
  std::size_t index = 0;
  std::string controller;
  bool matches_record = false;
};

/// Compares `result` (the run re-simulated from `replay`) with its record.
ReplayCheck CheckReplay(const ReplayRun& replay, const RunResult& result);

}  // namespace adrc
