// adrc: command-line entry point. Each subcommand lives in src/cli/<name>_command.{h,cc}.
//
// Exit codes: 0 success; 1 usage error (bad flags); 2 bad input (file, field, value), reported
// before any work; 3 the job ran but some simulation diverged or failed (recorded in the results);
// 4 internal error; 128 + signal when stopped by SIGINT (130), SIGTERM (143) or SIGHUP (129): tune
// and robustness write their partial results first (src/cli/interrupt.h).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "adrc/version.h"
#include "src/cli/compare_command.h"
#include "src/cli/excite_command.h"
#include "src/cli/export_command.h"
#include "src/cli/identify_command.h"
#include "src/cli/interrupt.h"
#include "src/cli/robustness_command.h"
#include "src/cli/simulate_command.h"
#include "src/cli/tune_command.h"
#include "src/common/input_error.h"

int main(int argc, char** argv) {
  CLI::App app{
      "adrc: tuning and optimization workbench for (fuzzy) active disturbance rejection control "
      "of a wheeled mobile manipulator.\nSee README.md and docs/ for the model, the controllers "
      "and the file formats."};
  app.set_version_flag("--version", std::string(adrc::kVersion) + " (" + adrc::kGitCommit + ")");
  app.require_subcommand(1);
  adrc::cli::SimulateOptions simulate;
  adrc::cli::CompareOptions compare;
  adrc::cli::AddSimulateCommand(app, &simulate);
  adrc::cli::AddCompareCommand(app, &compare);
  adrc::cli::RobustnessOptions robustness;
  adrc::cli::AddRobustnessCommand(app, &robustness);
  adrc::cli::TuneOptions tune;
  adrc::cli::AddTuneCommand(app, &tune);
  adrc::cli::ExportOptions export_options;
  adrc::cli::AddExportCommand(app, &export_options);
  adrc::cli::IdentifyOptions identify;
  adrc::cli::AddIdentifyCommand(app, &identify);
  adrc::cli::ExciteOptions excite;
  adrc::cli::AddExciteCommand(app, &excite);
  if (argc < 2) {  // no subcommand: the usage, on stderr
    std::fputs(app.help().c_str(), stderr);
    return 1;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help / --version give 0; any usage error gives 1 (CLI11's own codes are 100+).
    return app.exit(e) == 0 ? 0 : 1;
  }
  adrc::cli::InstallTerminationCleanup();
  try {
    if (app.got_subcommand("simulate")) return adrc::cli::RunSimulate(simulate);
    if (app.got_subcommand("compare")) return adrc::cli::RunCompare(compare);
    if (app.got_subcommand("robustness")) return adrc::cli::RunRobustness(robustness);
    if (app.got_subcommand("tune")) return adrc::cli::RunTune(tune);
    if (app.got_subcommand("export")) return adrc::cli::RunExport(export_options);
    if (app.got_subcommand("identify")) return adrc::cli::RunIdentify(identify);
    if (app.got_subcommand("excite")) return adrc::cli::RunExcite(excite);
  } catch (const adrc::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 4;
  }
  return 1;
}
