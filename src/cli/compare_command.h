#pragma once
// `adrc compare SCENARIO [--seeds N] [--seed S] [--controllers LIST] [--gains FILE]... [--model
// FILE]
//                        [--threads T] [--out DIR]`
// Runs every controller on the same seeds S, S+1, …, S+N−1 (paired comparison), prints a table
// of ITAE per channel (mean ± std, the best marked with *) and writes DIR/compare.json, the
// figure data of the first seed per controller (DIR/figure-data/<controller>.csv: t, X, X_d, e,
// Ẋ_d, φ every 20th control step), the paper's figures 2–4 and the tracking-error and heading
// figures (DIR/figures/, src/plot/compare_figures.h).

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace adrc::cli {

struct CompareOptions {
  std::string scenario;
  int seeds = 8;
  std::optional<std::uint64_t> seed;
  std::string controllers = "all";
  std::vector<std::string> gains;    ///< gain-set files, each for one of the controllers
  std::optional<std::string> model;  ///< nominal model file for every controller
  int threads = 0;                   ///< 0 = all cores
  std::string out = "out/compare";
  bool no_figures = false;
};

void AddCompareCommand(CLI::App& app, CompareOptions* options);
int RunCompare(const CompareOptions& options);

}  // namespace adrc::cli
