#pragma once
// `adrc simulate SCENARIO [--controller NAME] [--gains FILE] [--seed N] [--out DIR]
//                         [--no-trace] [--no-figures]`
// One closed-loop run. Writes DIR/result.json (status, metrics, resolved configuration, seed,
// program version and commit), DIR/trace.csv (every control step) and DIR/figures/ (paths and
// end-effector errors), all atomically.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

namespace adrc::cli {

struct SimulateOptions {
  std::string scenario;
  std::optional<std::string> controller;
  std::optional<std::string> gains;
  std::optional<std::uint64_t> seed;
  std::string out = "out/simulate";
  bool no_trace = false;
  bool no_figures = false;
};

void AddSimulateCommand(CLI::App& app, SimulateOptions* options);
/// Returns the process exit code.
int RunSimulate(const SimulateOptions& options);

}  // namespace adrc::cli
