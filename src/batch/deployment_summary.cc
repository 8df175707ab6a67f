#include "src/batch/deployment_summary.h"

#include <algorithm>

namespace adrc {

namespace {

// Applies f(summary field, run field) to every field of the two metrics.
template <typename F>
void ForEachField(DeploymentMetrics* out, const DeploymentMetrics& in, F f) {
  for (std::size_t i = 0; i < out->actuator.size(); ++i) {
    for (double ActuatorMetrics::*field : kActuatorMetricFields) {
      f(out->actuator[i].*field, in.actuator[i].*field);
    }
  }
  for (double DeploymentMetrics::*field : kDeploymentScalarFields) f(out->*field, in.*field);
}

}  // namespace

DeploymentSummary SummarizeDeployment(std::span<const RunResult> runs) {
  DeploymentSummary s;
  for (const RunResult& r : runs) {
    const DeploymentMetrics& d = r.metrics.deployment;
    ForEachField(&s.mean, d, [](double& sum, double x) { sum += x; });
    ForEachField(&s.worst, d, [](double& worst, double x) { worst = std::max(worst, x); });
  }
  if (runs.empty()) return s;
  const double n = static_cast<double>(runs.size());
  ForEachField(&s.mean, s.mean, [n](double& sum, double) { sum /= n; });
  return s;
}

}  // namespace adrc
