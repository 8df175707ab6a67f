#pragma once
// Ctrl-C for long jobs: the first SIGINT sets a flag that the simulator polls once per control
// step (jobs then stop cleanly and write what they have); a second SIGINT ends the process.

namespace adrc::cli {

/// Installs the handler (idempotent) and returns the flag it sets.
const volatile bool* InstallInterruptHandler();

}  // namespace adrc::cli
