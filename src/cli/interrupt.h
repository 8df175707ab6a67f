#pragma once
// Stopping on SIGINT (Ctrl-C), SIGTERM (kill, systemd, a batch system's time limit) and SIGHUP
// (the terminal closed), all alike.
//
// Jobs that stop cleanly (tune, robustness) call InstallInterruptHandler: the first signal sets
// a flag that the simulator polls once per control step; the job then stops, writes what it has
// and exits with InterruptExitCode() = 128 + the signal's number (130 SIGINT, 143 SIGTERM,
// 129 SIGHUP, the shell's convention). A second signal ends the process at once.
//
// Every other command (InstallTerminationCleanup, from main) ends at the first signal. Either
// way, a process ended by a signal first removes its open temporary files
// (RemoveOpenTemporaryFiles, src/common/atomic_file.h) and exits with 128 + the signal; the
// output folder keeps its INCOMPLETE marker (src/common/output_marker.h). SIGHUP inherited as
// ignored (nohup) stays ignored.

namespace adrc::cli {

/// Makes SIGINT, SIGTERM and SIGHUP end the process after removing the open temporary files.
void InstallTerminationCleanup();

/// Makes the first of those signals set the returned flag instead (idempotent); a second one
/// ends the process as above.
const volatile bool* InstallInterruptHandler();

/// From now on the first signal ends the process at once too (open temporaries removed, exit
/// 128 + the signal), printing `note` (a string literal) instead of the usual line: for a phase
/// that does not poll the flag but whose work is already saved (a finished study's analysis).
void EndAtOnceOnSignal(const char* note);

/// 128 + the number of the signal that set the flag (130 if none did).
int InterruptExitCode();

}  // namespace adrc::cli
