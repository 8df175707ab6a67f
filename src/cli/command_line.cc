#include "src/cli/command_line.h"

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

namespace adrc::cli {

int RunCommandLine(int argc, char** argv) {
  CLI::App app{
      "adrc: tuning and optimization workbench for (fuzzy) active disturbance rejection control "
      "of a wheeled mobile manipulator.\nSee README.md and docs/ for the model, the controllers "
      "and the file formats."};
  app.set_version_flag("--version", std::string(kVersion) + " (" + kGitCommit + ")");
  app.require_subcommand(1);
  SimulateOptions simulate;
  CompareOptions compare;
  AddSimulateCommand(app, &simulate);
  AddCompareCommand(app, &compare);
  RobustnessOptions robustness;
  AddRobustnessCommand(app, &robustness);
  TuneOptions tune;
  AddTuneCommand(app, &tune);
  ExportOptions export_options;
  AddExportCommand(app, &export_options);
  IdentifyOptions identify;
  AddIdentifyCommand(app, &identify);
  ExciteOptions excite;
  AddExciteCommand(app, &excite);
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
  InstallTerminationCleanup();
  try {
    if (app.got_subcommand("simulate")) return RunSimulate(simulate);
    if (app.got_subcommand("compare")) return RunCompare(compare);
    if (app.got_subcommand("robustness")) return RunRobustness(robustness);
    if (app.got_subcommand("tune")) return RunTune(tune);
    if (app.got_subcommand("export")) return RunExport(export_options);
    if (app.got_subcommand("identify")) return RunIdentify(identify);
    if (app.got_subcommand("excite")) return RunExcite(excite);
  } catch (const InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 4;
  }
  return 1;
}

}  // namespace adrc::cli
