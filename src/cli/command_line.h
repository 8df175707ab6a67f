#pragma once
// The adrc command line: parses argv, runs the subcommand and returns the process exit code.
// Shared by the adrc executable (main.cc) and the MPI executable (src/distributed), so both
// take the same commands and options.
//
// Exit codes: 0 success; 1 usage error (bad flags); 2 bad input (file, field, value), reported
// before any work; 3 the job ran but some simulation diverged or failed (recorded in the results);
// 4 internal error; 128 + signal when stopped by SIGINT (130), SIGTERM (143) or SIGHUP (129): tune
// and robustness write their partial results first (src/cli/interrupt.h).

namespace adrc::cli {

int RunCommandLine(int argc, char** argv);

}  // namespace adrc::cli
