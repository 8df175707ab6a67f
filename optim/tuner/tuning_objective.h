#pragma once
// The tuning objective: a robust aggregate of per-run ITAE over a fixed set of training runs
// (disturbance seeds and plant perturbations: common random numbers for every candidate).
//
// Per run i (metrics from RunClosedLoop, ITAE in m·s²):
//   J_i = w_a (ITAE_xa + ITAE_ya) + w_c (ITAE_xc + ITAE_yc)
//         + ρ · max(0, peak_torque / τ_max − 1) + ρ · max(0, effort / E_max − 1)   (if limits set)
//   a diverged run:  J_i = P (2 − t_div / T)      (P = diverged_penalty; earlier is worse)
//   gains the controller rejects (e.g. an unstable discrete ESO): every J_i = 2P.
// Aggregate over the N runs:
//   mean:        (1/N) Σ J_i
//   mean_std:K   mean + K · std        (sample standard deviation)
//   cvar:α       mean of the worst ⌈(1 − α) N⌉ runs (conditional value at risk at level α)
//   worst:       max_i J_i
// Never NaN: a non-finite J_i counts as diverged at t = 0.
// Deployment constraints (deployment_constraint.h) are reported per evaluation, not added to J.

#include <limits>
#include <span>
#include <string>
#include <vector>

#include "optim/tuner/deployment_constraint.h"
#include "optim/tuner/search_space.h"
#include "src/batch/batch_runner.h"
#include "src/batch/deployment_summary.h"
#include "src/batch/plant_perturbation.h"
#include "src/batch/run_evaluator.h"

namespace adrc {

enum class ObjectiveKind { kMean, kMeanStd, kCvar, kWorst };

struct ObjectiveOptions {
  ObjectiveKind kind = ObjectiveKind::kMean;
  double k = 1.0;                                                      ///< for mean_std
  double alpha = 0.95;                                                 ///< for cvar, in (0, 1)
  double weight_end_effector = 1.0;                                    ///< w_a ≥ 0
  double weight_platform = 1.0;                                        ///< w_c ≥ 0
  double diverged_penalty = 1000.0;                                    ///< P > 0 [m·s²]
  double peak_torque_limit = std::numeric_limits<double>::infinity();  ///< τ_max [N·m]
  double effort_limit = std::numeric_limits<double>::infinity();       ///< E_max [N²m²s]
  double constraint_penalty = 10.0;                                    ///< ρ ≥ 0
  /// Deployment constraints (deployment_constraint.h): not part of J; each evaluation reports
  /// their statistics, which the tuner hands to NLopt as inequality constraints.
  std::vector<DeploymentConstraint> constraints;
};

/// Parses "mean", "mean_std:K", "cvar:ALPHA", "worst" into *out (other fields unchanged).
/// Returns an error message or empty.
std::string ParseObjectiveKind(const std::string& spec, ObjectiveOptions* out);
/// "mean", "mean_std:1.5", ….
std::string ObjectiveKindString(const ObjectiveOptions& options);
/// Empty when valid, else a message naming the field.
std::string ValidateObjectiveOptions(const ObjectiveOptions& options);

/// J_i of one run (see the header comment); `duration` is the scenario's T.
double RunCost(const RunResult& run, double duration, const ObjectiveOptions& options);
/// The aggregate of the per-run costs.
double AggregateCosts(std::vector<double> costs, const ObjectiveOptions& options);

/// The objective over a fixed run set, evaluated in parallel by a RunEvaluator (a BatchRunner,
/// or the ranks of an MPI job).
class TuningObjective {
 public:
  TuningObjective(const Scenario& base, const SearchSpace& space,
                  std::vector<PerturbationSample> runs, const ObjectiveOptions& options,
                  const RunEvaluator& runner, int threads = 0)
      : base_(base),
        space_(space),
        runs_(std::move(runs)),
        options_(options),
        runner_(runner),
        threads_(threads) {}

  struct Evaluation {
    double objective = 0.0;
    /// The same aggregate without the constraint penalties (peak torque, effort): the ITAE
    /// part alone, for reports (equal to `objective` when no limit is set).
    double itae = 0.0;
    double peak_torque = 0.0;  ///< the largest peak torque over the runs [N·m]
    int diverged = 0;          ///< runs that diverged (or all, for rejected gains)
    int failed = 0;            ///< runs a failure criterion stopped (kFailed)
    /// The deployment metrics, field by field the largest over the runs (deployment_summary.h;
    /// zero for rejected gains).
    DeploymentMetrics worst_deployment;
    /// Per ObjectiveOptions::constraints, its statistic over the runs (in the metric's unit;
    /// 2 · limit for rejected gains).
    std::vector<double> constraint_values;
    bool rejected = false;  ///< the gains failed ValidateControllerConfig
    bool interrupted = false;
  };

  /// The objective of unit-cube point x. `stop` (may be null) interrupts the batch.
  Evaluation Evaluate(const std::vector<double>& x, const volatile bool* stop = nullptr) const;
  /// The same for an explicit configuration.
  Evaluation EvaluateConfig(const ControllerConfig& config,
                            const volatile bool* stop = nullptr) const;

  int runs() const { return static_cast<int>(runs_.size()); }
  const SearchSpace& space() const { return space_; }

 private:
  const Scenario& base_;
  const SearchSpace& space_;
  std::vector<PerturbationSample> runs_;
  ObjectiveOptions options_;
  const RunEvaluator& runner_;
  int threads_;  ///< BatchOptions::threads of every batch (0: the evaluator's own)
};

}  // namespace adrc
