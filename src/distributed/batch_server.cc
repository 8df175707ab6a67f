#include "src/distributed/batch_server.h"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <thread>

#include "src/batch/batch_runner.h"
#include "src/distributed/mpi_protocol.h"
#include "src/distributed/wire_format.h"
#include "src/io/inputs/scenario_json.h"

namespace adrc::distributed {

namespace {

volatile bool g_signalled = false;  // SIGINT/SIGTERM: sticky
volatile bool g_stop = false;       // polled by the runs: a signal or rank 0's kTagStop

extern "C" void AdrcWorkerOnSignal(int) {
  g_signalled = true;
  g_stop = true;
}

void InstallWorkerSignalHandler() {
  struct sigaction sa {};
  sa.sa_handler = AdrcWorkerOnSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGUSR1, &sa, nullptr);
}

// What a worker holds between batches.
struct WorkerContext {
  MPI_Comm comm;
  Scenario scenario;
  std::vector<ControllerConfig> configs;
  std::unique_ptr<BatchRunner> runner;
};

template <typename T>
std::vector<char> WithHeader(const T& header) {
  std::vector<char> out(sizeof header);
  std::memcpy(out.data(), &header, sizeof header);
  return out;
}

// Runs one chunk on this rank's cores while the calling thread watches for kTagStop.
std::vector<char> RunChunk(WorkerContext& w, const std::vector<PerturbationSample>& samples,
                           bool* stop_received) {
  std::vector<std::vector<RunResult>> results;
  std::atomic<bool> done{false};
  std::thread compute([&] {
    BatchOptions bo;
    bo.threads = w.runner->threads();
    bo.stop = &g_stop;
    results = w.runner->Run(w.scenario, w.configs, samples, bo);
    done = true;
  });
  while (!done.load()) {
    int flag = 0;
    if (!*stop_received) MPI_Iprobe(0, kTagStop, w.comm, &flag, MPI_STATUS_IGNORE);
    if (flag) {
      MPI_Recv(nullptr, 0, MPI_BYTE, 0, kTagStop, w.comm, MPI_STATUS_IGNORE);
      *stop_received = true;
      g_stop = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  compute.join();
  RequestHeader h{w.runner->threads(), static_cast<std::int64_t>(w.configs.size() * samples.size()),
                  g_signalled};
  std::vector<char> out = WithHeader(h);
  for (const std::vector<RunResult>& per : results) AppendResults(per, &out);
  return out;
}

// MPI_Probe from rank 0 without spinning, sleeping `interval` between looks: Open MPI's
// blocking calls poll at full speed, and a worker spinning on the core rank 0's serving thread
// needs would delay the very answer it waits for (2 ranks on 2 cores: a few ms per chunk).
void ProbeSleeping(MPI_Comm comm, int tag, MPI_Status* status, std::chrono::microseconds interval) {
  for (int flag = 0; !flag;) {
    MPI_Iprobe(0, tag, comm, &flag, status);
    if (!flag) std::this_thread::sleep_for(interval);
  }
}

// Serves the chunks of one batch until rank 0 says it is over.
void ServeBatch(WorkerContext& w) {
  g_stop = g_signalled;
  bool stop_received = false;
  std::vector<char> request = WithHeader(RequestHeader{w.runner->threads(), 0, g_signalled});
  while (true) {
    MPI_Send(request.data(), static_cast<int>(request.size()), MPI_BYTE, 0, kTagRequest, w.comm);
    MPI_Status status;
    ProbeSleeping(w.comm, kTagWork, &status, std::chrono::microseconds(50));
    int bytes = 0;
    MPI_Get_count(&status, MPI_BYTE, &bytes);
    std::vector<char> in(static_cast<std::size_t>(bytes));
    MPI_Recv(in.data(), bytes, MPI_BYTE, 0, kTagWork, w.comm, MPI_STATUS_IGNORE);
    WorkHeader h;
    std::memcpy(&h, in.data(), sizeof h);
    if (h.runs == 0) {
      if (h.stop_sent && !stop_received)
        MPI_Recv(nullptr, 0, MPI_BYTE, 0, kTagStop, w.comm, MPI_STATUS_IGNORE);
      return;
    }
    const std::vector<PerturbationSample> samples =
        DecodeSamples(std::span<const char>(in).subspan(sizeof h));
    request = RunChunk(w, samples, &stop_received);
  }
}

// Receives a batch's scenario (if new) and configurations; false on quit.
bool ReceiveBatch(WorkerContext& w) {
  // Polled rather than a blocking receive: Open MPI's blocking calls spin, and between
  // batches rank 0 may work alone for a while (analysis, outputs) on the same cores.
  ProbeSleeping(w.comm, kTagBatch, MPI_STATUS_IGNORE, std::chrono::microseconds(500));
  BatchHeader h;
  MPI_Recv(&h, sizeof h, MPI_BYTE, 0, kTagBatch, w.comm, MPI_STATUS_IGNORE);
  if (h.kind == BatchKind::kQuit) return false;
  if (h.scenario_bytes > 0) {
    std::string text(static_cast<std::size_t>(h.scenario_bytes), '\0');
    MPI_Bcast(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, w.comm);
    w.scenario = ScenarioFromJson(nlohmann::json::parse(text), "");
  }
  std::vector<char> bytes(static_cast<std::size_t>(h.configs) * sizeof(ControllerConfig));
  MPI_Bcast(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, 0, w.comm);
  w.configs = DecodeConfigs(bytes);
  const int threads = ResolveThreadCount(static_cast<int>(h.threads));
  if (!w.runner || w.runner->threads() != threads)
    w.runner = std::make_unique<BatchRunner>(threads);
  return true;
}

}  // namespace

int ServeBatches(MPI_Comm comm) {
  InstallWorkerSignalHandler();
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  try {
    WorkerContext w{comm, {}, {}, nullptr};
    while (ReceiveBatch(w)) ServeBatch(w);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: rank %d: %s\n", rank, e.what());
    MPI_Abort(comm, 4);
    return 4;
  }
  return 0;
}

}  // namespace adrc::distributed
