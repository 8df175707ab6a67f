// adrc-mpi: the adrc command line (same commands and options) on the ranks of an MPI job.
// Rank 0 runs the command: it reads and checks the inputs, reports errors, prints and writes
// every output, as adrc does; its batches of runs go to an MpiRunEvaluator that spreads them
// over all ranks. Ranks ≥ 1 only serve batches (batch_server.h). Run as
//   mpirun -n 4 adrc-mpi robustness ...     (or srun adrc-mpi ...; docs/scaling.md)
// One rank (or no mpirun) behaves like adrc.
#include <mpi.h>

#include <csignal>

#include "src/cli/command_line.h"
#include "src/cli/run_engine.h"
#include "src/distributed/batch_server.h"
#include "src/distributed/mpi_run_evaluator.h"

namespace {

// mpirun turns Ctrl-C into SIGTERM to every rank (then SIGKILL one second later, Open MPI's
// odls_base_sigkill_timeout) and exits 1; rank 0 takes SIGTERM as adrc does (src/cli/interrupt.h:
// stop, write the partial results, exit 143). mpirun forwards SIGUSR1 untouched, which is what
// scripts/adrc-mpirun sends on Ctrl-C (docs/scaling.md § Stopping): on rank 0 it does what Ctrl-C
// does without MPI (stop, write the partial results, exit 130).
extern "C" void AdrcRankZeroOnUsr1(int) { std::raise(SIGINT); }

int RunRankZero(int argc, char** argv) {
  struct sigaction sa {};
  sa.sa_handler = AdrcRankZeroOnUsr1;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGUSR1, &sa, nullptr);
  adrc::distributed::MpiRunEvaluator evaluator(MPI_COMM_WORLD);
  adrc::cli::SetProcessRunEvaluator(&evaluator);
  const int code = adrc::cli::RunCommandLine(argc, argv);
  adrc::cli::SetProcessRunEvaluator(nullptr);
  evaluator.Shutdown();
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const int code =
      rank == 0 ? RunRankZero(argc, argv) : adrc::distributed::ServeBatches(MPI_COMM_WORLD);
  MPI_Finalize();
  return code;
}
