#pragma once
// The messages of an MPI job (all on MPI_COMM_WORLD; rank 0 runs the command, ranks ≥ 1 serve
// batches of runs):
//
//   per batch, from rank 0:
//     BatchHeader, kTagBatch          to every worker (which polls for it: an idle worker does
//                                     not spin); kind (batch or quit), configs, runs, threads,
//                                     scenario bytes; then collective (MPI_Bcast):
//     scenario JSON text              only when it differs from the previous batch's
//     ControllerConfig records        configs × sizeof(ControllerConfig)
//   then, point to point, until rank 0 has handed out every run:
//     worker → 0, kTagRequest:  RequestHeader + the WireResults of its previous chunk
//                               (configs × runs of the chunk, configuration-major)
//     0 → worker, kTagWork:     WorkHeader + the WireSamples of its next chunk (count 0: the
//                               batch is over for this worker)
//     0 → worker, kTagStop:     empty; the job is stopping (Ctrl-C, SIGTERM): end the runs under
//                               way at their next control step and report them (at most one per
//                               batch; WorkHeader::stop_sent tells the worker to expect it)
// No receive can wait for a message that is never sent while the peer lives; when a rank dies,
// mpirun ends the whole job (docs/scaling.md § Faults).

#include <cstdint>

namespace adrc::distributed {

inline constexpr int kTagRequest = 1;
inline constexpr int kTagWork = 2;
inline constexpr int kTagStop = 3;
inline constexpr int kTagBatch = 4;

enum class BatchKind : std::int64_t { kBatch = 1, kQuit = 2 };

struct BatchHeader {
  BatchKind kind = BatchKind::kQuit;
  std::int64_t configs = 0;
  std::int64_t runs = 0;
  std::int64_t threads = 0;         ///< per rank; 0: all cores of the rank's node
  std::int64_t scenario_bytes = 0;  ///< 0: the previous batch's scenario
};

struct RequestHeader {
  std::int64_t threads = 0;      ///< the worker's resolved thread count
  std::int64_t results = 0;      ///< WireResults that follow
  std::int64_t interrupted = 0;  ///< 1: a signal stopped the worker's runs
};

struct WorkHeader {
  std::int64_t runs = 0;       ///< WireSamples that follow; 0: no more work in this batch
  std::int64_t stop_sent = 0;  ///< 1: a kTagStop message was sent to this worker this batch
};

}  // namespace adrc::distributed
