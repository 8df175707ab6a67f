#pragma once
// "Evaluate these runs": the one operation the studies and the tuner need from whatever runs
// the simulations. BatchRunner (batch_runner.h) implements it on the cores of this process; the
// MPI layer (src/distributed) implements it over the ranks of a job. Callers depend on this
// interface only, so the batch, optim and cli layers never see MPI.
//
// Contract of Run (every implementation): result[c][i] is RunClosedLoop of runs[i] with
// configs[c] on `base` (batch_runner.h), in run order, whatever the number of threads or ranks;
// a run not reached when *options.stop becomes true is left kInterrupted with steps = 0;
// options.progress counts finished runs (serialized); options.trace sinks receive their runs.

#include <functional>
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
  /// The most runs in lockstep per thread (src/sim/lane_simulator.h): 1 (each run alone), 2, 4
  /// or 8; 0 = this CPU's natural number (8 with AVX-512, 4 with AVX2, else 2). A small batch
  /// may take fewer (src/batch/lanes_per_task.h). The results are the same bits for every value.
  int lanes = 0;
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

class RunEvaluator {
 public:
  virtual ~RunEvaluator() = default;

  /// Several configurations on the same runs (common random numbers): result[c][i].
  std::vector<std::vector<RunResult>> Run(const Scenario& base,
                                          std::span<const ControllerConfig> configs,
                                          std::span<const PerturbationSample> runs,
                                          const BatchOptions& options = {}) const {
    return Evaluate(base, configs, runs, options);
  }

  /// One configuration: result[i]. The same as the first row of the form above.
  std::vector<RunResult> Run(const Scenario& base, const ControllerConfig& config,
                             std::span<const PerturbationSample> runs,
                             const BatchOptions& options = {}) const {
    std::vector<std::vector<RunResult>> all =
        Evaluate(base, std::span<const ControllerConfig>(&config, 1), runs, options);
    return std::move(all.front());
  }

  /// The multi-configuration Run into (*results)[c][i], which must hold configs.size() ×
  /// runs.size() results that are kInterrupted with the run's seed (a large study's results are
  /// allocated once; a run not reached is left as it is).
  void RunInto(const Scenario& base, std::span<const ControllerConfig> configs,
               std::span<const PerturbationSample> runs, const BatchOptions& options,
               std::vector<std::vector<RunResult>>* results) const {
    EvaluateInto(base, configs, runs, options, results);
  }

 protected:
  virtual std::vector<std::vector<RunResult>> Evaluate(const Scenario& base,
                                                       std::span<const ControllerConfig> configs,
                                                       std::span<const PerturbationSample> runs,
                                                       const BatchOptions& options) const = 0;

  /// Default: Evaluate, then the rows replace *results (whose unreached runs hold what
  /// Evaluate leaves in them). Implementations that can fill in place override it.
  virtual void EvaluateInto(const Scenario& base, std::span<const ControllerConfig> configs,
                            std::span<const PerturbationSample> runs, const BatchOptions& options,
                            std::vector<std::vector<RunResult>>* results) const {
    *results = Evaluate(base, configs, runs, options);
  }
};

}  // namespace adrc
