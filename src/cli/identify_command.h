#pragma once
// `adrc identify --log FILE.csv [--scenario SCENARIO] [--params LIST]
//                [--method equation-error|output-error] [--loss huber:K|cauchy:K|none]
//                [--out DIR] [--window S] [--order N] [--stride N] [--input-hold zoh|linear]
//                [--skip-bad-rows] [--max-gap F] [--max-relative-std X] [--segment S]
//                [--coulomb-velocity V] [--threads T] [--strict] [--no-figures]`
// Identifies model parameters from a log (docs/identification.md). The scenario's nominal
// model (its plant when "nominal_model" is empty; the paper's values without --scenario) is
// the starting point and the value of every parameter that is not identified (g and the
// geometry r, b, d, l1, l2 unless listed in --params). Writes DIR/identified.json
// (adrc.identification/1), DIR/model.json (adrc.model/1: the "model" alone, its object on one
// line) and DIR/figures/torques.{png,svg} (measured vs model-predicted filtered torques, data in
// DIR/figures/torques.csv). Bad input exits with 2 before any output.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace adrc::cli {

struct IdentifyOptions {
  std::string log;
  std::optional<std::string> scenario;
  std::string params = "default";
  std::string method = "equation-error";
  std::string loss = "none";
  std::string out = "out/identify";
  double window = 0.1;
  int order = 2;
  int stride = 0;
  std::string input_hold = "zoh";
  bool skip_bad_rows = false;
  double max_gap = 5.0;
  double max_relative_std = 0.5;
  double segment = 0.25;
  double coulomb_velocity = 0.01;
  int threads = 0;
  bool strict = false;
  bool no_figures = false;
};

void AddIdentifyCommand(CLI::App& app, IdentifyOptions* options);
int RunIdentify(const IdentifyOptions& options);

}  // namespace adrc::cli
