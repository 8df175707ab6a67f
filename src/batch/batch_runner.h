#pragma once
// Parallel evaluation of many closed-loop runs of one controller configuration on oneTBB.
//
// Each run i is RunClosedLoop(ApplyPerturbation(base, runs[i]) with controller = config,
// seed = runs[i].seed): a pure function of its inputs, so the results do not depend on the
// number of threads or on scheduling. Results land in a slot preallocated per run (result[i]
// for runs[i]); each worker thread owns its controller and scenario copy (no sharing, no
// allocation per control step). A run that diverges returns RunStatus::kDiverged in its slot;
// nothing throws inside the parallel loop.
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
#include "src/control/controller_gains.h"
#include "src/sim/closed_loop_simulator.h"
#include "src/sim/scenario.h"

namespace adrc {

/// Progress after each finished run: runs done so far out of total (runs of this call).
struct BatchProgress {
  long done = 0;
  long total = 0;
};

struct BatchOptions {
  /// Worker threads, ≥ 0. RunBatch: 0 = all cores (tbb::info::default_concurrency()).
  /// BatchRunner::Run: > 0 runs the call in an arena of that many threads, 0 in the runner's.
  int threads = 0;
  /// Polled once per control step of every run; may be null.
  const volatile bool* stop = nullptr;
  /// Called after every finished run, serialized (never concurrently), from a worker thread.
  /// Keep it cheap (rate-limit any printing). May be empty.
  std::function<void(const BatchProgress&)> progress;
  /// For the runs whose traces are wanted: returns the sink for run `position` (the position in
  /// `runs`, not PerturbationSample::index) of configuration `config` (0 for the single-config
  /// Run) or null for no trace. Called from the worker thread that runs it, once per run;
  /// distinct runs must get distinct sinks. May be empty.
  std::function<TraceSink*(std::size_t config, std::size_t position)> trace;
};

/// True for kCompleted and kDiverged (the run reached a verdict), false for kInterrupted.
inline bool IsFinished(const RunResult& r) { return r.status != RunStatus::kInterrupted; }

/// Keeps a tbb::task_arena of a fixed size alive across calls (for the tuner's many small
/// batches). Thread-safe for concurrent Run() calls only if options.progress/trace are.
class BatchRunner {
 public:
  /// threads ≥ 0 (0 = all cores).
  explicit BatchRunner(int threads = 0);
  ~BatchRunner();
  BatchRunner(const BatchRunner&) = delete;
  BatchRunner& operator=(const BatchRunner&) = delete;

  int threads() const { return threads_; }

  /// Evaluates `runs` for `config` (which must pass ValidateControllerConfig and suit the base
  /// scenario's plant step) and returns one RunResult per run, in run order. On
  /// options.threads worker threads if > 0 (a task arena of that size for this call), else on
  /// the runner's threads(); the results are the same either way.
  std::vector<RunResult> Run(const Scenario& base, const ControllerConfig& config,
                             std::span<const PerturbationSample> runs,
                             const BatchOptions& options = {}) const;

  /// Several configurations on the same runs (common random numbers): result[c][i] is run
  /// runs[i] with configs[c]. Scheduled run-major (run i of every configuration before run
  /// i + 1, as far as the scheduler allows), so an interrupted batch leaves paired results.
  /// Progress counts configs.size() · runs.size() runs.
  std::vector<std::vector<RunResult>> Run(const Scenario& base,
                                          std::span<const ControllerConfig> configs,
                                          std::span<const PerturbationSample> runs,
                                          const BatchOptions& options = {}) const;

  /// The same into (*results)[c][i], which must hold configs.size() × runs.size() results that
  /// are kInterrupted with the run's seed (a large study's results are allocated once; a run not
  /// reached is left as it is).
  void RunInto(const Scenario& base, std::span<const ControllerConfig> configs,
               std::span<const PerturbationSample> runs, const BatchOptions& options,
               std::vector<std::vector<RunResult>>* results) const;

 private:
  struct Impl;
  int threads_;
  std::unique_ptr<Impl> impl_;
};

/// One-shot form: BatchRunner(options.threads).Run(base, config, runs, options).
std::vector<RunResult> RunBatch(const Scenario& base, const ControllerConfig& config,
                                std::span<const PerturbationSample> runs,
                                const BatchOptions& options = {});

/// Number of threads `threads` resolves to (0 → all cores).
int ResolveThreadCount(int threads);

}  // namespace adrc
