#include "src/batch/batch_runner.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <mutex>
#include <optional>

namespace adrc {

namespace {

// What one worker thread owns: a scenario copy whose plant, hardware and disturbance are
// overwritten per run, and one controller per configuration (Reset() by RunClosedLoop at the
// start of a run).
struct WorkerState {
  Scenario scenario;
  std::vector<std::unique_ptr<Controller>> controllers;
};

// A controller of its own for a run whose drives have other torque limits than the base's (a
// hardware perturbation): the controller knows the limits of the drives it runs on
// (ControllerForPlant), as in a replay. Null otherwise: the worker's controller serves.
std::unique_ptr<Controller> ControllerForRun(const ControllerConfig& config, const Scenario& base,
                                             const Scenario& run) {
  if (run.hardware.actuators.torque_limit == base.hardware.actuators.torque_limit) return nullptr;
  return MakeController(ControllerForPlant(config, run.hardware), base.nominal);
}

}  // namespace

struct BatchRunner::Impl {
  explicit Impl(int threads) : arena(threads) {}
  mutable tbb::task_arena arena;
};

int ResolveThreadCount(int threads) {
  if (threads > 0) return threads;
  return std::max(1, tbb::info::default_concurrency());
}

BatchRunner::BatchRunner(int threads)
    : threads_(ResolveThreadCount(threads)), impl_(std::make_unique<Impl>(threads_)) {}

BatchRunner::~BatchRunner() = default;

std::vector<std::vector<RunResult>> BatchRunner::Evaluate(const Scenario& base,
                                                          std::span<const ControllerConfig> configs,
                                                          std::span<const PerturbationSample> runs,
                                                          const BatchOptions& options) const {
  // Preallocated slots: a run not reached (stop) stays kInterrupted with 0 steps.
  std::vector<std::vector<RunResult>> results(configs.size());
  for (std::vector<RunResult>& per : results) {
    per.resize(runs.size());
    for (std::size_t i = 0; i < runs.size(); ++i) {
      per[i].status = RunStatus::kInterrupted;
      per[i].seed = runs[i].seed;
    }
  }
  EvaluateInto(base, configs, runs, options, &results);
  return results;
}

void BatchRunner::EvaluateInto(const Scenario& base, std::span<const ControllerConfig> configs,
                               std::span<const PerturbationSample> runs,
                               const BatchOptions& options,
                               std::vector<std::vector<RunResult>>* out) const {
  std::vector<std::vector<RunResult>>& results = *out;
  const std::size_t n_configs = configs.size();
  const std::size_t n_runs = runs.size();
  const std::size_t total = n_configs * n_runs;
  if (total == 0) return;

  tbb::enumerable_thread_specific<WorkerState> workers([&] {
    WorkerState w;
    w.scenario = base;
    w.controllers.reserve(n_configs);
    for (const ControllerConfig& config : configs) {
      w.controllers.push_back(
          MakeController(ControllerForPlant(config, base.hardware), base.nominal));
    }
    return w;
  });
  std::mutex progress_mutex;
  long done = 0;
  const auto run_job = [&](WorkerState& w, std::size_t job) {
    const std::size_t i = job / n_configs;  // run-major order
    const std::size_t c = job % n_configs;
    if (options.stop != nullptr && *options.stop) return;  // left kInterrupted
    w.scenario.plant = base.plant;
    w.scenario.hardware = base.hardware;
    w.scenario.disturbance = base.disturbance;
    ApplyPerturbation(runs[i], &w.scenario);
    w.scenario.controller = configs[c];
    TraceSink* sink = options.trace ? options.trace(c, i) : nullptr;
    const std::unique_ptr<Controller> own = ControllerForRun(configs[c], base, w.scenario);
    Controller& controller = own ? *own : *w.controllers[c];
    results[c][i] = RunClosedLoop(w.scenario, controller, runs[i].seed, sink, options.stop);
    if (options.progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      options.progress(BatchProgress{done, static_cast<long>(total)});
    }
  };

  std::optional<tbb::task_arena> call_arena;  // only when options.threads asks for another size
  if (options.threads > 0 && options.threads != threads_) call_arena.emplace(options.threads);
  tbb::task_arena& arena = call_arena ? *call_arena : impl_->arena;
  // Stopped: the jobs not started are cancelled at once (not each scheduled to return).
  tbb::task_group_context context;
  arena.execute([&] {
    // Grain 1: a run is tens of milliseconds, so scheduling overhead is negligible and the
    // load stays balanced to the last run.
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, total, 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          if (options.stop != nullptr && *options.stop) {
            context.cancel_group_execution();
            return;
          }
          WorkerState& w = workers.local();
          for (std::size_t job = range.begin(); job != range.end(); ++job) run_job(w, job);
        },
        tbb::simple_partitioner(), context);
  });
}

std::vector<RunResult> RunBatch(const Scenario& base, const ControllerConfig& config,
                                std::span<const PerturbationSample> runs,
                                const BatchOptions& options) {
  return BatchRunner(options.threads).Run(base, config, runs, options);
}

}  // namespace adrc
