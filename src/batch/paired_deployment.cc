#include "src/batch/paired_deployment.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "src/sim/counter_random.h"

namespace adrc {

double PairedDeploymentValue(const DeploymentMetrics& deployment, PairedDeploymentMetric metric) {
  double value = 0.0;
  for (const ActuatorMetrics& a : deployment.actuator) {
    switch (metric) {
      case PairedDeploymentMetric::kPeakAfterStart:
        value = std::max(value, a.peak_applied_after_start);
        break;
      case PairedDeploymentMetric::kTotalVariation:
        value = std::max(value, a.total_variation);
        break;
      case PairedDeploymentMetric::kSaturation:
        value = std::max(value, a.saturation_fraction);
        break;
    }
  }
  return value;
}

std::vector<double> PairedDeploymentValues(const std::vector<RunResult>& runs, std::size_t n,
                                           PairedDeploymentMetric metric) {
  std::vector<double> values(n, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < n && i < runs.size(); ++i) {
    switch (runs[i].status) {
      case RunStatus::kInterrupted:
        break;
      case RunStatus::kCompleted:
        values[i] = PairedDeploymentValue(runs[i].metrics.deployment, metric);
        break;
      default:
        values[i] = std::numeric_limits<double>::infinity();
    }
  }
  return values;
}

std::array<SummaryStatistics, kPairedDeploymentMetrics> SummarizeDeploymentScalars(
    const std::vector<RunResult>& runs, std::size_t n) {
  std::array<SummaryStatistics, kPairedDeploymentMetrics> out;
  for (int m = 0; m < kPairedDeploymentMetrics; ++m) {
    std::vector<double> values =
        PairedDeploymentValues(runs, n, static_cast<PairedDeploymentMetric>(m));
    std::erase_if(values, [](double v) { return !std::isfinite(v); });
    out[static_cast<std::size_t>(m)] = Summarize(values);
  }
  return out;
}

std::vector<std::array<PairedComparison, kPairedDeploymentMetrics>> CompareDeploymentPaired(
    const std::vector<std::vector<RunResult>>& results, std::size_t n, std::size_t reference,
    std::uint64_t key, int resamples) {
  std::vector<std::array<PairedComparison, kPairedDeploymentMetrics>> out(results.size());
  if (results.empty()) return out;
  const std::size_t ref = std::min(reference, results.size() - 1);
  for (int m = 0; m < kPairedDeploymentMetrics; ++m) {
    const auto metric = static_cast<PairedDeploymentMetric>(m);
    const std::vector<double> ref_values = PairedDeploymentValues(results[ref], n, metric);
    for (std::size_t c = 0; c < results.size(); ++c) {
      const std::uint64_t stream = Mix64(
          key ^ Mix64(static_cast<std::uint64_t>(c) * 16 + static_cast<std::uint64_t>(m) + 1));
      out[c][static_cast<std::size_t>(m)] = ComparePaired(
          PairedDeploymentValues(results[c], n, metric), ref_values, stream, resamples);
    }
  }
  return out;
}

}  // namespace adrc
