// adrc: command-line entry point (src/cli/command_line.h). Each subcommand lives in
// src/cli/<name>_command.{h,cc}.
#include "src/cli/command_line.h"

int main(int argc, char** argv) { return adrc::cli::RunCommandLine(argc, argv); }
