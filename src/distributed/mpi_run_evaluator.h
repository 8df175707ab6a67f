#pragma once
// The RunEvaluator of rank 0 of an MPI job: one batch of runs spread over every rank with
// dynamic load balancing (guided self-scheduling), rank 0 included.
//
// Evaluate() broadcasts the batch (scenario, configurations; mpi_protocol.h), then hands out
// chunks of run positions on request: a rank asking with t threads, in a batch of C
// configurations, gets
//   max(least, min(16 t, ⌈remaining / ranks⌉)),
//   least = min(max(t, ⌈4 t / C⌉), ⌈batch / ranks⌉)
// runs (or the remaining ones), so chunks shrink towards the end but still fill 4 lanes per
// thread where the batch has enough runs for every rank, and a rank whose runs end early (diverged,
// failed) simply asks again. With one rank the batch goes to the BatchRunner whole, as in adrc.
// Rank 0 computes chunks of the same queue on a thread of its own while its main thread serves the
// requests (MPI is only called from that thread: MPI_THREAD_FUNNELED). Runs that have a trace sink
// (options.trace non-null) run on rank 0 only, first. The results land in their run's slot, so they
// are those of BatchRunner for any number of ranks and threads (each run is a pure function of its
// inputs).
//
// Stop: when *options.stop becomes true, every worker with a chunk under way gets kTagStop and
// no more chunks are handed out; the runs not finished stay kInterrupted.

#include <mpi.h>

#include <memory>
#include <string>
#include <vector>

#include "src/batch/batch_runner.h"
#include "src/batch/run_evaluator.h"
#include "src/distributed/mpi_protocol.h"

namespace adrc::distributed {

/// What one rank did over the job (for ADRC_MPI_STATS=1, docs/scaling.md).
struct RankStats {
  long runs = 0;            ///< run × configuration simulations
  long chunks = 0;          ///< chunks handed to it
  long bytes_sent = 0;      ///< by rank 0 to it (chunk replies; broadcasts not counted)
  long bytes_received = 0;  ///< by rank 0 from it (requests with results)
};

class MpiRunEvaluator : public RunEvaluator {
 public:
  /// `comm`: rank 0 is this process, the others run ServeBatches (batch_server.h).
  explicit MpiRunEvaluator(MPI_Comm comm);
  ~MpiRunEvaluator() override;

  /// Ends the workers' ServeBatches (collective). Once, after the last batch. With the
  /// environment variable ADRC_MPI_STATS=1, first prints every rank's RankStats on stderr.
  void Shutdown();

  int ranks() const { return ranks_; }

 protected:
  std::vector<std::vector<RunResult>> Evaluate(const Scenario& base,
                                               std::span<const ControllerConfig> configs,
                                               std::span<const PerturbationSample> runs,
                                               const BatchOptions& options) const override;

 private:
  void SendHeader(const BatchHeader& h) const;
  void BroadcastBatch(const Scenario& base, std::span<const ControllerConfig> configs,
                      std::size_t runs, int threads) const;

  MPI_Comm comm_;
  int ranks_ = 1;
  bool shut_down_ = false;
  mutable std::string last_scenario_;           ///< the JSON text the workers hold
  mutable std::unique_ptr<BatchRunner> local_;  ///< rank 0's share, on its cores
  mutable std::vector<RankStats> stats_;        ///< per rank
};

}  // namespace adrc::distributed
