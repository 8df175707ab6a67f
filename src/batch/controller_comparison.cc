#include "src/batch/controller_comparison.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <thread>

#include "src/batch/batch_runner.h"
#include "src/batch/deployment_summary.h"
#include "src/batch/run_statistics.h"
#include "src/control/controller.h"

namespace adrc {

namespace {

// The results [controller][seed]: the nominal plant with seed ComparisonSeed(first_seed, k), on
// the options' evaluator (or a BatchRunner of `threads` here).
std::vector<std::vector<RunResult>> RunAll(const Scenario& base,
                                           const std::vector<ControllerConfig>& configs,
                                           const ComparisonOptions& o, int threads) {
  std::vector<PerturbationSample> runs(static_cast<std::size_t>(o.seeds));
  for (int k = 0; k < o.seeds; ++k) {
    PerturbationSample& r = runs[static_cast<std::size_t>(k)];
    r.index = k;
    r.seed = ComparisonSeed(o.first_seed, k);
    r.plant = base.plant;
  }
  BatchOptions bo;
  bo.threads = std::max(1, threads);
  bo.trace = [&o](std::size_t c, std::size_t k) -> TraceSink* {
    return k == 0 && c < o.first_seed_traces.size() ? o.first_seed_traces[c] : nullptr;
  };
  std::optional<BatchRunner> local;
  if (o.evaluator == nullptr) local.emplace(bo.threads);
  const RunEvaluator& evaluator = o.evaluator ? *o.evaluator : *local;
  return evaluator.Run(base, configs, runs, bo);
}

std::array<MeanStd, kComparisonChannels> ItaeSummary(const std::vector<RunResult>& runs) {
  std::array<std::vector<double>, kComparisonChannels> values;
  for (const RunResult& r : runs) {
    for (std::size_t ch = 0; ch < 4; ++ch) values[ch].push_back(r.metrics.channel[ch].itae);
    values[4].push_back(r.metrics.sum.itae);
  }
  std::array<MeanStd, kComparisonChannels> summary;
  for (std::size_t ch = 0; ch < values.size(); ++ch) {
    summary[ch] = {Mean(values[ch]), SampleStd(values[ch])};
  }
  return summary;
}

}  // namespace

std::string ComparisonOptions::Validate() const {
  if (seeds < 1 || seeds > 100000) {
    return "seeds = " + std::to_string(seeds) + ": must be in [1, 100000]";
  }
  if (threads < 0) return "threads = " + std::to_string(threads) + ": must be >= 1 (or 0 = all)";
  return "";
}

ControllerComparison CompareControllers(const Scenario& base,
                                        const std::vector<ControllerConfig>& configs,
                                        const ComparisonOptions& o) {
  ControllerComparison out;
  out.threads = o.threads > 0 ? o.threads : static_cast<int>(std::thread::hardware_concurrency());
  const auto t0 = std::chrono::steady_clock::now();
  out.results = RunAll(base, configs, o, out.threads);
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (int k = 0; k < o.seeds; ++k) out.seeds.push_back(ComparisonSeed(o.first_seed, k));
  for (const std::vector<RunResult>& runs : out.results) {
    out.itae.push_back(ItaeSummary(runs));
    out.failed.push_back(
        static_cast<int>(std::count_if(runs.begin(), runs.end(), [](const RunResult& r) {
          return r.status == RunStatus::kFailed;
        })));
    out.diverged.push_back(
        static_cast<int>(std::count_if(runs.begin(), runs.end(), [](const RunResult& r) {
          return r.status != RunStatus::kCompleted && r.status != RunStatus::kFailed;
        })));
    out.deployment.push_back(SummarizeDeployment(runs));
  }
  for (std::size_t ch = 0; ch < kComparisonChannels; ++ch) {
    std::size_t b = 0;
    for (std::size_t c = 1; c < out.itae.size(); ++c) {
      if (out.itae[c][ch].mean < out.itae[b][ch].mean) b = c;
    }
    out.best[ch] = b;
  }
  return out;
}

}  // namespace adrc
