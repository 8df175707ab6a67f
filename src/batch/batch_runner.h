#pragma once
// Parallel evaluation of many closed-loop runs of one controller configuration on oneTBB.
//
// Each run i is RunClosedLoop(ApplyPerturbation(base, runs[i]) with controller = config,
// seed = runs[i].seed): a pure function of its inputs, so the results do not depend on the
// number of threads or on scheduling. Results land in a slot preallocated per run (result[i]
// for runs[i]). One task per thread takes the runs in order from a shared queue and runs
// them options.lanes at a time in lockstep (src/sim/lane_simulator.h: the same bits as one run
// alone), each lane with its own controllers and scenario copy (no sharing, no allocation per
// control step). A run that diverges returns RunStatus::kDiverged in its slot; nothing throws
// inside the parallel loop.
//
// Stopping: when *stop becomes true, running simulations end at their next control step with
// RunStatus::kInterrupted and runs not yet started are left with status kInterrupted and
// steps = 0 (IsFinished() tells finished runs apart). `stop` may be written from a signal
// handler (volatile, polled once per control step).

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "src/batch/plant_perturbation.h"
#include "src/batch/run_evaluator.h"
#include "src/control/controller_gains.h"
#include "src/sim/closed_loop_simulator.h"
#include "src/sim/lane_simulator.h"
#include "src/sim/scenario.h"

namespace adrc {

/// True for kCompleted and kDiverged (the run reached a verdict), false for kInterrupted.
inline bool IsFinished(const RunResult& r) { return r.status != RunStatus::kInterrupted; }

/// Keeps a tbb::task_arena of a fixed size alive across calls (for the tuner's many small
/// batches). Thread-safe for concurrent Run() calls only if options.progress/trace are.
/// The RunEvaluator of one process.
class BatchRunner : public RunEvaluator {
 public:
  /// threads ≥ 0 (0 = all cores); lanes as BatchOptions::lanes (0 = this CPU's), the default
  /// of the calls whose options.lanes is 0.
  explicit BatchRunner(int threads = 0, int lanes = 0);
  ~BatchRunner() override;
  BatchRunner(const BatchRunner&) = delete;
  BatchRunner& operator=(const BatchRunner&) = delete;

  int threads() const { return threads_; }

  /// Evaluates `runs` for `config` (which must pass ValidateControllerConfig and suit the base
  /// scenario's plant step) and returns one RunResult per run, in run order. On
  /// options.threads worker threads if > 0 (a task arena of that size for this call), else on
  /// the runner's threads(); the results are the same either way.
  /// Several configurations (RunEvaluator::Run): scheduled run-major (run i of every
  /// configuration before run i + 1, as far as the scheduler allows), so an interrupted batch
  /// leaves paired results. Progress counts configs.size() · runs.size() runs.
  using RunEvaluator::Run;

 protected:
  std::vector<std::vector<RunResult>> Evaluate(const Scenario& base,
                                               std::span<const ControllerConfig> configs,
                                               std::span<const PerturbationSample> runs,
                                               const BatchOptions& options) const override;

  /// In place (RunEvaluator::RunInto); runs not yet started when *options.stop becomes true are
  /// cancelled.
  void EvaluateInto(const Scenario& base, std::span<const ControllerConfig> configs,
                    std::span<const PerturbationSample> runs, const BatchOptions& options,
                    std::vector<std::vector<RunResult>>* results) const override;

 private:
  struct Impl;
  int threads_;
  int lanes_;
  std::unique_ptr<Impl> impl_;
};

/// One-shot form: BatchRunner(options.threads).Run(base, config, runs, options).
std::vector<RunResult> RunBatch(const Scenario& base, const ControllerConfig& config,
                                std::span<const PerturbationSample> runs,
                                const BatchOptions& options = {});

/// Number of threads `threads` resolves to (0 → all cores).
int ResolveThreadCount(int threads);

}  // namespace adrc
