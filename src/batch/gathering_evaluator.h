#pragma once
// Several sequential searches evaluating at once through one RunEvaluator: each search (a
// client, on a thread of its own) calls Run as usual and blocks; the serving thread waits until
// every client still in has a request waiting, then evaluates the requests on the same runs as
// ONE batch (their configurations side by side: configs of client 0, then client 1, …) and hands
// each client its rows. So a batch holds several candidates × the training runs: on one machine
// the lanes and threads stay full, under MPI every rank gets its share of all of them.
//
// The results are those of the inner evaluator called for each request alone (each run is a
// pure function of its inputs, RunEvaluator's contract), so what every client computes does not
// depend on how the requests were grouped, nor on threads or ranks.
//
// Contract:
//   * requests are grouped by their runs (the same count and, run by run, the same index and
//     seed: the runs of one job sampled from the same perturbation spec) and by their options'
//     threads, lanes and stop flag; the group's batch runs on the base scenario of its first
//     request, so the clients' bases must be the same scenario up to `controller`, which a batch
//     ignores (every run takes its configuration's controller);
//   * a request with a progress or trace callback runs alone;
//   * Serve() is called once, on the thread that may call the inner evaluator (with MPI, the
//     main thread), and returns when every client has left; a client leaves once, when it will
//     make no more requests (Membership does it on every path, exceptions included).
#include <condition_variable>
#include <cstddef>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

#include "src/batch/run_evaluator.h"

namespace adrc {

class GatheringEvaluator {
 public:
  /// `clients` ≥ 0 searches, numbered 0 … clients − 1; `inner` outlives this object.
  GatheringEvaluator(const RunEvaluator& inner, int clients);
  ~GatheringEvaluator();
  GatheringEvaluator(const GatheringEvaluator&) = delete;
  GatheringEvaluator& operator=(const GatheringEvaluator&) = delete;

  /// The evaluator client k calls (from its own thread only).
  const RunEvaluator& Client(int k) const;
  /// Client k makes no more requests.
  void Leave(int k);
  /// Runs the gathered batches until every client has left.
  void Serve();

  /// Leaves at the end of the scope (a client thread's first line).
  class Membership {
   public:
    Membership(GatheringEvaluator& g, int k) : g_(g), k_(k) {}
    ~Membership() { g_.Leave(k_); }
    Membership(const Membership&) = delete;
    Membership& operator=(const Membership&) = delete;

   private:
    GatheringEvaluator& g_;
    int k_;
  };

  /// What the inner evaluator was asked so far: calls and configurations in all (figures).
  long batches() const { return batches_; }
  long candidates() const { return candidates_; }

 private:
  struct Request;
  class ClientEvaluator;

  std::vector<std::vector<RunResult>> Submit(int k, Request* request);
  void RunPending(const std::vector<Request*>& pending);
  void RunGroup(const std::vector<Request*>& group);

  const RunEvaluator& inner_;
  std::vector<std::unique_ptr<ClientEvaluator>> clients_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Request*> waiting_;  ///< by client; null when none
  std::vector<char> in_;           ///< by client: not left yet
  int active_;
  long batches_ = 0, candidates_ = 0;
};

}  // namespace adrc
