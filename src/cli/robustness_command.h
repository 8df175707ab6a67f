#pragma once
// `adrc robustness SCENARIO [--controllers LIST] [--runs N] [--perturb SPEC]
//                           [--sampling lhs|random] [--threads T] [--seed S] [--gains FILE]...
//                           [--model FILE] [--perturb-from FILE]
//                           [--reference NAME] [--worst K] [--envelope-runs M] [--no-figures]
//                           [--out DIR]`
// Monte Carlo robustness study (docs/robustness.md): every controller runs the same N runs,
// run k with disturbance seed S + k and plant perturbation k (sampled from SPEC), in parallel
// on T threads. Writes DIR/report.json, DIR/runs.json, DIR/report.md and DIR/figures/, prints a
// summary table; progress on stderr. Ctrl-C stops and writes a partial report (exit 130);
// the same command with --resume continues it: the finished runs are read back from
// DIR/runs.json (refused if it was written by another job), the rest are simulated, and the
// report is the same, byte for byte, as an uninterrupted batch's.
// Exit codes: 0, 2 bad input (before any work), 3 some run diverged or failed, 130 interrupted.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace adrc::cli {

struct RobustnessOptions {
  std::string scenario;
  std::optional<std::string> controllers;  ///< default: the scenario's robustness section, or all
  std::optional<int> runs;                 ///< default: the scenario's, or 100
  std::optional<std::string> perturb;      ///< default: the scenario's, or none
  std::optional<std::string> sampling;     ///< default: the scenario's, or lhs
  std::optional<int> threads;              ///< default: all cores
  std::optional<std::uint64_t> seed;       ///< default: the section's, or the scenario's seed
  std::vector<std::string> gains;
  std::optional<std::string> model;      ///< nominal model file for every controller
  std::optional<std::string> reference;  ///< default: the first controller
  int worst = 5;
  int envelope_runs = 100;
  int bootstrap = 2000;
  bool no_figures = false;
  bool quiet = false;   ///< no progress line
  bool resume = false;  ///< continue the batch whose runs.json is in `out`
  std::string out = "out/robustness";
  /// identified.json: the plants' parameters from its distribution (--perturb-from).
  std::optional<std::string> perturb_from;
};

void AddRobustnessCommand(CLI::App& app, RobustnessOptions* options);
int RunRobustness(const RobustnessOptions& options);

}  // namespace adrc::cli
