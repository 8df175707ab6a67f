#pragma once
// How a tune job's deployment constraints (deployment_constraint.h) stand at its best point:
// per constraint, its statistic s on the training runs and on the held-out validation runs,
//   margin  c = s / limit − 1            (≤ 0: met; −0.2: 20 % below the limit)
//   active  |c_train| ≤ kActiveTolerance  (the optimum presses against the limit; NLopt gives
//           no multipliers for derivative-free algorithms, so this is judged from the values)

#include <optional>
#include <vector>

#include "optim/tuner/tune_job.h"

namespace adrc {

inline constexpr double kActiveTolerance = 0.01;

struct ConstraintReport {
  DeploymentConstraint constraint;
  double training = 0.0;             ///< s on the training runs [the metric's unit]
  std::optional<double> validation;  ///< s on the held-out runs (absent when interrupted)
  double training_margin() const { return constraint.Normalized(training); }
  bool active() const;
  bool met_on_training() const { return training_margin() <= 0.0; }
  bool met_on_validation() const { return validation && constraint.Normalized(*validation) <= 0.0; }
};

/// One report per constraint of the job with a finite limit (empty without constraints).
std::vector<ConstraintReport> ReportConstraints(const TuneJob& job, const TuneJobResult& result);

}  // namespace adrc
