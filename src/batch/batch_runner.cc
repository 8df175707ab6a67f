#include "src/batch/batch_runner.h"

#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <optional>

#include "src/batch/lanes_per_task.h"
#include "src/sim/controller_for_plant.h"

namespace adrc {

namespace {

// A controller of its own for a run whose drives have other torque limits than the base's (a
// hardware perturbation): the controller knows the limits of the drives it runs on
// (MakeControllerForPlant), as in a replay. Null otherwise: the lane's controller serves.
std::unique_ptr<Controller> ControllerForRun(const ControllerConfig& config, const Scenario& base,
                                             const Scenario& run) {
  if (run.hardware.actuators.torque_limit == base.hardware.actuators.torque_limit) return nullptr;
  return MakeControllerForPlant(config, base.nominal, run.hardware);
}

// What the call shares between its worker tasks: the jobs (run-major: job = i · configs + c),
// the next one to start, the results and the progress count.
struct SharedJobs {
  SharedJobs(const Scenario& b, std::span<const ControllerConfig> c,
             std::span<const PerturbationSample> r, const BatchOptions& o,
             std::vector<std::vector<RunResult>>& out)
      : base(b), configs(c), runs(r), options(o), results(out), total(c.size() * r.size()) {}

  const Scenario& base;
  std::span<const ControllerConfig> configs;
  std::span<const PerturbationSample> runs;
  const BatchOptions& options;
  std::vector<std::vector<RunResult>>& results;
  std::size_t total;
  std::atomic<std::size_t> next{0};
  std::mutex progress_mutex;
  long done = 0;

  void Done(std::size_t job, RunResult&& result) {
    results[job % configs.size()][job / configs.size()] = std::move(result);
    if (!options.progress) return;
    std::lock_guard<std::mutex> lock(progress_mutex);
    ++done;
    options.progress(BatchProgress{done, static_cast<long>(total)});
  }
};

// One worker task's runs: jobs taken from the shared queue in order, each lane with its own
// scenario copy (plant, hardware and disturbance overwritten per run) and one controller per
// configuration (Reset() at the start of a run). Traced runs are run alone, at once.
class WorkerJobs final : public LaneJobSource {
 public:
  WorkerJobs(SharedJobs& shared, int lanes)
      : shared_(shared), lanes_(static_cast<std::size_t>(lanes)) {
    for (Lane& lane : lanes_) {
      lane.scenario = shared.base;
      for (const ControllerConfig& config : shared.configs) {
        lane.controllers.push_back(
            MakeControllerForPlant(config, shared.base.nominal, shared.base.hardware));
      }
    }
  }

  bool Next(int lane_index, LaneJob* job) override {
    Lane& lane = lanes_[static_cast<std::size_t>(lane_index)];
    const BatchOptions& options = shared_.options;
    for (;;) {
      if (options.stop != nullptr && *options.stop) return false;  // the rest stay kInterrupted
      const std::size_t j = shared_.next.fetch_add(1);
      if (j >= shared_.total) return false;
      const std::size_t i = j / shared_.configs.size();
      const std::size_t c = j % shared_.configs.size();
      lane.scenario.plant = shared_.base.plant;
      lane.scenario.hardware = shared_.base.hardware;
      lane.scenario.disturbance = shared_.base.disturbance;
      ApplyPerturbation(shared_.runs[i], &lane.scenario);
      lane.scenario.controller = shared_.configs[c];
      lane.own = ControllerForRun(shared_.configs[c], shared_.base, lane.scenario);
      Controller& controller = lane.own ? *lane.own : *lane.controllers[c];
      const std::uint64_t seed = shared_.runs[i].seed;
      if (TraceSink* sink = options.trace ? options.trace(c, i) : nullptr) {
        shared_.Done(j, RunClosedLoop(lane.scenario, controller, seed, sink, options.stop));
        continue;
      }
      job->scenario = &lane.scenario;
      job->controller = &controller;
      job->seed = seed;
      job->id = j;
      job->trajectory = &shared_.base.trajectory;  // perturbations leave X_d as it is
      return true;
    }
  }

  void Finish(const LaneJob& job, RunResult&& result) override {
    shared_.Done(job.id, std::move(result));
  }

 private:
  struct Lane {
    Scenario scenario;
    std::vector<std::unique_ptr<Controller>> controllers;
    std::unique_ptr<Controller> own;
  };
  SharedJobs& shared_;
  std::vector<Lane> lanes_;
};

// The lanes of each task: at most the requested number (0: this CPU's natural one), as many as
// finish the batch soonest (src/batch/lanes_per_task.h).
LaneOptions LaneOptionsPerTask(int requested, std::size_t jobs, int tasks) {
  LaneOptions lanes = LaneOptions::ForThisCpu();
  lanes.lanes = LanesPerTask(lanes.isa, requested > 0 ? requested : lanes.lanes, jobs, tasks);
  return lanes;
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

BatchRunner::BatchRunner(int threads, int lanes)
    : threads_(ResolveThreadCount(threads)),
      lanes_(lanes),
      impl_(std::make_unique<Impl>(threads_)) {}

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
  if (configs.empty() || runs.empty()) return;
  SharedJobs shared(base, configs, runs, options, *out);
  std::optional<tbb::task_arena> call_arena;  // only when options.threads asks for another size
  if (options.threads > 0 && options.threads != threads_) call_arena.emplace(options.threads);
  tbb::task_arena& arena = call_arena ? *call_arena : impl_->arena;
  // One task per thread, each running its lanes on jobs taken in order from the shared queue
  // until it is empty (or stopped): the load stays balanced to the last run, and the lanes
  // stay full until then.
  const int tasks = arena.max_concurrency();
  const LaneOptions lanes =
      LaneOptionsPerTask(options.lanes > 0 ? options.lanes : lanes_, shared.total, tasks);
  arena.execute([&] {
    tbb::parallel_for(
        0, tasks,
        [&](int) {
          WorkerJobs jobs(shared, lanes.lanes);
          RunClosedLoopsInLanes(jobs, lanes, options.stop);
        },
        tbb::static_partitioner());
  });
}

std::vector<RunResult> RunBatch(const Scenario& base, const ControllerConfig& config,
                                std::span<const PerturbationSample> runs,
                                const BatchOptions& options) {
  return BatchRunner(options.threads).Run(base, config, runs, options);
}

}  // namespace adrc
