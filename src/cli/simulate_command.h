#pragma once
// `adrc simulate SCENARIO [--controller NAME] [--gains FILE] [--model FILE] [--seed N] [--out DIR]
//                         [--no-trace] [--no-figures]`
// `adrc simulate --replay DIR/runs.json#K [--controller NAME] [--out DIR] …`
// One closed-loop run. Writes DIR/result.json (status, metrics, resolved configuration, seed,
// program version and commit), DIR/trace.csv (every control step) and DIR/figures/ (paths,
// end-effector errors, tracking error, heading, torques: src/plot/run_figures.h), all
// atomically.
// --replay re-runs run K of an `adrc robustness` batch from its runs.json (scenario, controller
// configuration, perturbed plant and seed all come from the file; SCENARIO, --gains and --seed
// are refused) and checks that the result reproduces the record exactly: result.json gets
// "replay": {"runs_file", "index", "controller", "matches_record"}; exit code 4 if it does not.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

namespace adrc::cli {

struct SimulateOptions {
  std::string scenario;
  std::optional<std::string> controller;
  std::optional<std::string> gains;
  std::optional<std::string> model;
  std::optional<std::uint64_t> seed;
  std::optional<std::string> replay;  ///< "DIR/runs.json#K"
  std::string out = "out/simulate";
  bool no_trace = false;
  bool no_figures = false;
};

void AddSimulateCommand(CLI::App& app, SimulateOptions* options);
/// Returns the process exit code.
int RunSimulate(const SimulateOptions& options);

}  // namespace adrc::cli
