#pragma once
// Paired comparison of controllers on the same disturbance seeds (`adrc compare`): every
// controller runs the nominal plant with seeds S, S+1, …, S+N−1, in parallel; per controller the
// ITAE of each channel and of their sum, as mean and sample standard deviation over the seeds
//   mean = (1/N) Σ_k ITAE_k,   std = sqrt(Σ_k (ITAE_k − mean)² / (N − 1))   (0 for N = 1),
// the diverged and the failed runs, the deployment metrics' mean and worst over the seeds
// (deployment_summary.h), and per channel the controller with the lowest mean (the first on
// ties).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "src/batch/deployment_summary.h"
#include "src/batch/run_evaluator.h"
#include "src/control/controller_gains.h"
#include "src/sim/closed_loop_simulator.h"
#include "src/sim/scenario.h"

namespace adrc {

/// The seed of run k of a comparison with base seed s: s + k (each run's disturbance stream is
/// then keyed by Mix64(seed ^ stream constant), see counter_random.h).
inline std::uint64_t ComparisonSeed(std::uint64_t base, int k) {
  return base + static_cast<std::uint64_t>(k);
}

/// The channels of a comparison: the four task channels and their sum.
inline constexpr int kComparisonChannels = 5;

struct ComparisonOptions {
  int seeds = 8;                 ///< runs per controller, in [1, 100000]
  std::uint64_t first_seed = 1;  ///< run k: ComparisonSeed(first_seed, k)
  int threads = 0;               ///< worker threads, ≥ 0 (0 = all cores)
  /// Per controller, a sink for the trace of its first run (null: none); distinct sinks.
  std::vector<TraceSink*> first_seed_traces;
  /// Runs the simulations; null: a BatchRunner of `threads` in this process.
  const RunEvaluator* evaluator = nullptr;

  /// Empty when valid, else "<field> = <value>: must be …" naming the first bad field.
  std::string Validate() const;
};

struct MeanStd {
  double mean = 0.0, std = 0.0;
};

struct ControllerComparison {
  std::vector<std::uint64_t> seeds;
  std::vector<std::vector<RunResult>> results;                 ///< [controller][seed]
  std::vector<std::array<MeanStd, kComparisonChannels>> itae;  ///< [controller][channel]
  std::vector<int> diverged;  ///< runs neither completed nor failed
  std::vector<int> failed;    ///< runs that ended kFailed (a failure criterion tripped)
  std::vector<DeploymentSummary> deployment;            ///< over the seeds
  std::array<std::size_t, kComparisonChannels> best{};  ///< lowest mean ITAE
  int threads = 0;                                      ///< worker threads used
  double wall_seconds = 0.0;
};

/// Runs every configuration (at least one, each valid for `base`) on the seeds of `options`
/// (which must be valid).
ControllerComparison CompareControllers(const Scenario& base,
                                        const std::vector<ControllerConfig>& configs,
                                        const ComparisonOptions& options);

}  // namespace adrc
