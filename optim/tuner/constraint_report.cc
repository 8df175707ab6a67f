#include "optim/tuner/constraint_report.h"

#include <cmath>

namespace adrc {

bool ConstraintReport::active() const { return std::abs(training_margin()) <= kActiveTolerance; }

std::vector<ConstraintReport> ReportConstraints(const TuneJob& job, const TuneJobResult& result) {
  std::vector<ConstraintReport> reports;
  const std::vector<DeploymentConstraint>& cs = job.objective.constraints;
  for (std::size_t i = 0; i < cs.size(); ++i) {
    if (!std::isfinite(cs[i].limit)) continue;
    ConstraintReport r;
    r.constraint = cs[i];
    if (i < result.summary.best_constraints.size()) r.training = result.summary.best_constraints[i];
    if (result.validation && i < result.validation->best.constraint_values.size())
      r.validation = result.validation->best.constraint_values[i];
    reports.push_back(r);
  }
  return reports;
}

}  // namespace adrc
