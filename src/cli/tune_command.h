#pragma once
// `adrc tune SCENARIO --controller NAME [--space FILE] [--algorithm GLOBAL[,LOCAL]]
//            [--budget EVALS] [--time-limit S] [--train-seeds N] [--validate-seeds M]
//            [--objective SPEC] [--weights A,C] [--perturb SPEC] [--perturb-from FILE]
//            [--peak-torque T] [--constraint METRIC<=LIMIT[@STAT]]… [--pareto METRIC [--points N]
//            [--pareto-start chain|first]]
//            [--seed S] [--threads T]
//            [--gains FILE] [--model FILE] [--out DIR] [--force]`
// `adrc tune --resume DIR [--threads T] [--checkpoint-every K]`
// Searches the controller's gains with NLopt to minimize a robust ITAE objective over training
// runs, then evaluates the start and the best gains on held-out validation runs. Writes
// DIR/gains.json (adrc.gains/1 with provenance), DIR/history.csv, DIR/summary.json,
// DIR/figures/convergence.{png,svg}, and DIR/job.json + DIR/checkpoint.json for --resume.
// See docs/tuning.md.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace adrc::cli {

struct TuneOptions {
  std::string scenario;
  std::optional<std::string> controller;
  std::optional<std::string> space;
  std::string algorithm = "GN_CRS2_LM,LN_BOBYQA";
  int budget = 1000;
  double time_limit = 0.0;
  int train_seeds = 8;
  int validate_seeds = 16;
  std::string objective = "mean";
  std::string weights = "1,1";
  std::string perturb = "masses=20%,inertias=20%";
  std::optional<std::string> perturb_from;  ///< identified.json: plants from its distribution
  std::optional<double> peak_torque;
  std::vector<std::string> constraints;     ///< --constraint METRIC<=LIMIT[@STAT], repeatable
  std::optional<std::string> pareto;        ///< --pareto METRIC: a front instead of one optimum
  std::optional<int> points;                ///< --points N of the front
  std::optional<std::string> pareto_start;  ///< --pareto-start chain|first
  std::uint64_t seed = 1;
  int threads = 0;
  std::optional<std::string> gains;
  std::optional<std::string> model;
  std::string out = "out/tune";
  std::optional<std::string> resume;
  int checkpoint_every = 10;
  bool force = false;  ///< replace an existing job in `out`
  /// The options given on the command line (filled after parsing), to refuse job-defining
  /// options with --resume instead of ignoring them.
  std::vector<std::string> given;
};

void AddTuneCommand(CLI::App& app, TuneOptions* options);
int RunTune(const TuneOptions& options);

}  // namespace adrc::cli
