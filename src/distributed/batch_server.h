#pragma once
// What ranks ≥ 1 of an MPI job do: serve the batches rank 0's MpiRunEvaluator hands out
// (mpi_protocol.h) until it broadcasts quit. Each chunk runs on a BatchRunner of the batch's
// thread count on this rank's cores (oneTBB); a signal (SIGINT, SIGTERM, SIGUSR1) or a kTagStop
// message ends the runs under way at their next control step, which go back as kInterrupted.

#include <mpi.h>

namespace adrc::distributed {

/// Installs the worker's SIGINT/SIGTERM/SIGUSR1 handler, serves until quit; returns the exit code
/// (0; 4 after an internal error, reported on stderr with the rank).
int ServeBatches(MPI_Comm comm);

}  // namespace adrc::distributed
