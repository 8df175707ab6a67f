#include "src/distributed/mpi_run_evaluator.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <thread>

#include "src/distributed/mpi_protocol.h"
#include "src/distributed/wire_format.h"
#include "src/io/inputs/scenario_json.h"

namespace adrc::distributed {

namespace {

// The run positions not yet handed out, taken by rank 0's compute thread and (through the
// serving thread) by the workers: guided self-scheduling (a rank's share of what remains, at
// most 16 runs per thread). A chunk keeps every lane of the asking rank busy (at least
// kJobsPerThread run × configuration jobs per thread) until the queue runs dry, so the tail is
// not run a lane at a time; and a tune's small batch goes out in one chunk per rank, whose
// lanes refill from the chunk instead of draining at every chunk's end.
class ChunkQueue {
 public:
  static constexpr std::size_t kJobsPerThread = 4;

  ChunkQueue(std::vector<std::size_t> positions, int ranks, std::size_t configs,
             const volatile bool* stop)
      : positions_(std::move(positions)), ranks_(ranks), configs_(configs), stop_(stop) {}

  std::vector<std::size_t> Take(long threads) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stop_ != nullptr && *stop_) return {};
    const std::size_t remaining = positions_.size() - next_;
    const std::size_t t = static_cast<std::size_t>(std::max(1L, threads));
    // No more than one rank's share of the whole batch, so that a small batch still reaches
    // every rank.
    const std::size_t least = std::min(std::max(t, (kJobsPerThread * t + configs_ - 1) / configs_),
                                       (positions_.size() + ranks_ - 1) / ranks_);
    const std::size_t share = (remaining + ranks_ - 1) / ranks_;
    const std::size_t n = std::min(remaining, std::max(least, std::min(16 * t, share)));
    std::vector<std::size_t> chunk(positions_.begin() + static_cast<long>(next_),
                                   positions_.begin() + static_cast<long>(next_ + n));
    next_ += n;
    return chunk;
  }

 private:
  std::mutex mutex_;
  std::vector<std::size_t> positions_;
  std::size_t next_ = 0;
  std::size_t ranks_;
  std::size_t configs_;
  const volatile bool* stop_;
};

// Results every slot starts with: not run (kInterrupted, 0 steps) with its seed.
std::vector<std::vector<RunResult>> NotRun(std::size_t configs,
                                           std::span<const PerturbationSample> runs) {
  std::vector<std::vector<RunResult>> results(configs, std::vector<RunResult>(runs.size()));
  for (auto& per : results) {
    for (std::size_t i = 0; i < runs.size(); ++i) {
      per[i].status = RunStatus::kInterrupted;
      per[i].seed = runs[i].seed;
    }
  }
  return results;
}

// What rank 0's two threads share during one batch.
struct Batch {
  Batch(const Scenario& b, std::span<const ControllerConfig> c,
        std::span<const PerturbationSample> r, const BatchOptions& o)
      : base(b),
        configs(c),
        runs(r),
        options(o),
        results(NotRun(c.size(), r)),
        total(static_cast<long>(c.size() * r.size())) {}

  const Scenario& base;
  std::span<const ControllerConfig> configs;
  std::span<const PerturbationSample> runs;
  const BatchOptions& options;
  std::vector<std::vector<RunResult>> results;
  std::mutex progress_mutex;
  long done = 0;
  long total;

  void CountFinished(long n) {
    if (!options.progress) return;
    std::lock_guard<std::mutex> lock(progress_mutex);
    for (long k = 0; k < n; ++k) options.progress(BatchProgress{++done, total});
  }

  // results[c][positions[j]] = fresh[c][j]
  void Store(const std::vector<std::size_t>& positions,
             const std::vector<std::vector<RunResult>>& fresh) {
    for (std::size_t c = 0; c < fresh.size(); ++c)
      for (std::size_t j = 0; j < positions.size(); ++j) results[c][positions[j]] = fresh[c][j];
  }
};

// Runs `positions` of the batch on rank 0's runner (with their trace sinks if traced).
void RunHere(Batch& batch, const std::vector<std::size_t>& positions,
             const std::vector<std::vector<TraceSink*>>* sinks, const BatchRunner& runner) {
  std::vector<PerturbationSample> subset;
  subset.reserve(positions.size());
  for (std::size_t p : positions) subset.push_back(batch.runs[p]);
  BatchOptions bo;
  bo.threads = runner.threads();
  bo.stop = batch.options.stop;
  bo.progress = [&batch](const BatchProgress&) { batch.CountFinished(1); };
  if (sinks != nullptr) bo.trace = [sinks](std::size_t c, std::size_t j) { return (*sinks)[j][c]; };
  batch.Store(positions, runner.Run(batch.base, batch.configs, subset, bo));
}

// The positions whose runs have a trace sink for some configuration, with the sinks.
std::vector<std::size_t> TracedRuns(const Batch& batch,
                                    std::vector<std::vector<TraceSink*>>* sinks) {
  std::vector<std::size_t> traced;
  if (!batch.options.trace) return traced;
  for (std::size_t i = 0; i < batch.runs.size(); ++i) {
    std::vector<TraceSink*> per(batch.configs.size());
    bool any = false;
    for (std::size_t c = 0; c < per.size(); ++c)
      any |= (per[c] = batch.options.trace(c, i)) != nullptr;
    if (!any) continue;
    traced.push_back(i);
    sinks->push_back(std::move(per));
  }
  return traced;
}

// The positions without a trace sink (handed out in chunks).
std::vector<std::size_t> UntracedRuns(std::size_t n, const std::vector<std::size_t>& traced) {
  std::vector<std::size_t> out;
  out.reserve(n - traced.size());
  std::size_t t = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (t < traced.size() && traced[t] == i) {
      ++t;
      continue;
    }
    out.push_back(i);
  }
  return out;
}

// Rank 0's main thread during a batch: answers the workers' requests until every worker has
// been told the batch is over; sends kTagStop once when the stop flag rises.
class WorkerService {
 public:
  WorkerService(MPI_Comm comm, int ranks, Batch* batch, ChunkQueue* queue,
                std::vector<RankStats>* stats)
      : comm_(comm),
        batch_(*batch),
        queue_(*queue),
        stats_(*stats),
        given_(ranks),
        ended_(ranks, 0),
        stop_sent_(ranks, 0),
        warned_(ranks, 0),
        open_(ranks - 1) {}

  // Polls every 1 ms: a request waits at most that long (a chunk computes for tens of ms),
  // while a 100 µs poll took 5-8 % of a core from rank 0's compute thread (robustness study on
  // 2 ranks × 1 thread: 86 % efficiency against 92 % with 1 ms; docs/scaling.md).
  void Serve(const std::atomic<bool>& local_done) {
    while (open_ > 0 || !local_done.load()) {
      SendStopOnce();
      int flag = 0;
      MPI_Status status;
      if (open_ > 0) MPI_Iprobe(MPI_ANY_SOURCE, kTagRequest, comm_, &flag, &status);
      if (!flag) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        continue;
      }
      Answer(status);
    }
  }

 private:
  void SendStopOnce() {
    const volatile bool* stop = batch_.options.stop;
    if (stop_done_ || stop == nullptr || !*stop) return;
    stop_done_ = true;
    for (std::size_t w = 1; w < ended_.size(); ++w) {
      if (ended_[w]) continue;
      MPI_Send(nullptr, 0, MPI_BYTE, static_cast<int>(w), kTagStop, comm_);
      stop_sent_[w] = 1;
    }
  }

  void Answer(const MPI_Status& status) {
    const int w = status.MPI_SOURCE;
    int bytes = 0;
    MPI_Get_count(&status, MPI_BYTE, &bytes);
    std::vector<char> in(static_cast<std::size_t>(bytes));
    MPI_Recv(in.data(), bytes, MPI_BYTE, w, kTagRequest, comm_, MPI_STATUS_IGNORE);
    RequestHeader h;
    std::memcpy(&h, in.data(), sizeof h);
    TakeResults(w, std::span<const char>(in).subspan(sizeof h));
    if (h.interrupted && !warned_[w]) {
      warned_[w] = 1;
      std::fprintf(stderr,
                   "warning: rank %d was stopped by a signal; its unfinished runs are "
                   "reported as not run\n",
                   w);
    }
    std::vector<std::size_t>& chunk = given_[static_cast<std::size_t>(w)];
    chunk = queue_.Take(h.threads);
    WorkHeader reply{static_cast<std::int64_t>(chunk.size()), stop_sent_[w]};
    std::vector<char> out(sizeof reply);
    std::memcpy(out.data(), &reply, sizeof reply);
    std::vector<PerturbationSample> samples;
    for (std::size_t p : chunk) samples.push_back(batch_.runs[p]);
    AppendSamples(samples, &out);
    MPI_Send(out.data(), static_cast<int>(out.size()), MPI_BYTE, w, kTagWork, comm_);
    RankStats& st = stats_[static_cast<std::size_t>(w)];
    st.bytes_received += bytes;
    st.bytes_sent += static_cast<long>(out.size());
    st.chunks += !chunk.empty();
    st.runs += static_cast<long>(chunk.size() * batch_.configs.size());
    if (chunk.empty()) {
      ended_[w] = 1;
      --open_;
    }
  }

  // The worker's results of its previous chunk: configs × chunk, configuration-major.
  void TakeResults(int w, std::span<const char> bytes) {
    const std::vector<std::size_t>& chunk = given_[static_cast<std::size_t>(w)];
    const std::vector<RunResult> flat = DecodeResults(bytes);
    if (flat.size() != chunk.size() * batch_.configs.size()) {
      std::fprintf(stderr, "error: rank %d sent %zu results for a chunk of %zu runs\n", w,
                   flat.size(), chunk.size());
      MPI_Abort(comm_, 4);
    }
    std::vector<std::vector<RunResult>> fresh(batch_.configs.size());
    long finished = 0;
    for (std::size_t c = 0; c < fresh.size(); ++c) {
      fresh[c].assign(flat.begin() + static_cast<long>(c * chunk.size()),
                      flat.begin() + static_cast<long>((c + 1) * chunk.size()));
      finished += std::count_if(fresh[c].begin(), fresh[c].end(), IsFinished);
    }
    batch_.Store(chunk, fresh);
    batch_.CountFinished(finished);
  }

  MPI_Comm comm_;
  Batch& batch_;
  ChunkQueue& queue_;
  std::vector<RankStats>& stats_;
  std::vector<std::vector<std::size_t>> given_;
  std::vector<std::int64_t> ended_, stop_sent_, warned_;
  int open_;
  bool stop_done_ = false;
};

}  // namespace

MpiRunEvaluator::MpiRunEvaluator(MPI_Comm comm) : comm_(comm) {
  MPI_Comm_size(comm, &ranks_);
  stats_.resize(static_cast<std::size_t>(ranks_));
}

MpiRunEvaluator::~MpiRunEvaluator() = default;

void MpiRunEvaluator::Shutdown() {
  if (shut_down_) return;
  shut_down_ = true;
  if (const char* e = std::getenv("ADRC_MPI_STATS"); e != nullptr && std::string(e) == "1") {
    for (std::size_t r = 0; r < stats_.size(); ++r) {
      const RankStats& st = stats_[r];
      std::fprintf(stderr,
                   "adrc-mpi: rank %zu: %ld runs in %ld chunks, %ld bytes sent to it, %ld "
                   "received from it\n",
                   r, st.runs, st.chunks, st.bytes_sent, st.bytes_received);
    }
  }
  BatchHeader quit;
  quit.kind = BatchKind::kQuit;
  SendHeader(quit);
}

void MpiRunEvaluator::SendHeader(const BatchHeader& h) const {
  for (int w = 1; w < ranks_; ++w) MPI_Send(&h, sizeof h, MPI_BYTE, w, kTagBatch, comm_);
}

void MpiRunEvaluator::BroadcastBatch(const Scenario& base,
                                     std::span<const ControllerConfig> configs, std::size_t runs,
                                     int threads) const {
  std::string text = ScenarioToJson(base).dump();
  const bool changed = text != last_scenario_;
  BatchHeader h;
  h.kind = BatchKind::kBatch;
  h.configs = static_cast<std::int64_t>(configs.size());
  h.runs = static_cast<std::int64_t>(runs);
  h.threads = threads;
  h.scenario_bytes = changed ? static_cast<std::int64_t>(text.size()) : 0;
  SendHeader(h);
  if (changed) {
    MPI_Bcast(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, comm_);
    last_scenario_ = std::move(text);
  }
  std::vector<char> bytes;
  AppendConfigs(configs, &bytes);
  MPI_Bcast(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, 0, comm_);
}

std::vector<std::vector<RunResult>> MpiRunEvaluator::Evaluate(
    const Scenario& base, std::span<const ControllerConfig> configs,
    std::span<const PerturbationSample> runs, const BatchOptions& options) const {
  Batch batch(base, configs, runs, options);
  if (batch.total == 0) return std::move(batch.results);
  const int threads = ResolveThreadCount(options.threads);
  if (!local_ || local_->threads() != threads) local_ = std::make_unique<BatchRunner>(threads);
  if (ranks_ == 1) {  // no one to serve: the batch runner's own queue, without chunks
    local_->RunInto(base, configs, runs, options, &batch.results);
    ++stats_[0].chunks;
    stats_[0].runs += static_cast<long>(configs.size() * runs.size());
    return std::move(batch.results);
  }
  BroadcastBatch(base, configs, runs.size(), options.threads);

  std::vector<std::vector<TraceSink*>> sinks;
  const std::vector<std::size_t> traced = TracedRuns(batch, &sinks);
  ChunkQueue queue(UntracedRuns(runs.size(), traced), ranks_, configs.size(), options.stop);
  std::atomic<bool> local_done{false};
  std::thread compute([&] {
    if (!traced.empty()) RunHere(batch, traced, &sinks, *local_);
    for (auto chunk = queue.Take(threads); !chunk.empty(); chunk = queue.Take(threads)) {
      RunHere(batch, chunk, nullptr, *local_);
      ++stats_[0].chunks;
      stats_[0].runs += static_cast<long>(chunk.size() * configs.size());
    }
    stats_[0].runs += static_cast<long>(traced.size() * configs.size());
    local_done = true;
  });
  WorkerService service(comm_, ranks_, &batch, &queue, &stats_);
  service.Serve(local_done);
  compute.join();
  return std::move(batch.results);
}

}  // namespace adrc::distributed
