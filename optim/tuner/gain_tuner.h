#pragma once
// Gain tuning with NLopt: a global stage on the unit cube of the search space, then a local
// polish from the best point found, within one evaluation budget (and optionally wall time).
//
//   evaluation 0:        the start point x0 (the scenario's or the space's start gains)
//   global stage:        `global_algorithm` (default GN_CRS2_LM), ⌊global_fraction · budget⌋
//                        evaluations; G_MLSL/G_MLSL_LDS get `local_algorithm` as their local
//                        optimizer
//   local stage:         `local_algorithm` (default LN_BOBYQA) from the best point so far, the
//                        rest of the budget, initial step 0.1 (unit cube), xtol_rel 1e-4
// NLopt's stochastic algorithms are seeded with `seed` (nlopt::srand), so an evaluation-budget
// job is reproducible.
//
// Checkpoint and resume: every evaluation (point, objective) is kept in the history; a
// checkpoint holds it with the job's fingerprint. Resuming replays the same optimizer sequence,
// answering the first evaluations from the history (no simulation), which brings NLopt back to
// exactly the state it had, then continues: the final result equals an uninterrupted job's.
// A wall-time limit makes a job depend on the machine's speed and is not reproducible.
//
// Deployment constraints (SetConstraints, deployment_constraint.h): every evaluation's
// constraint statistics are kept in its record; NLopt gets c_i(x) = s_i / limit_i − 1 ≤ 0 as
// one vector inequality constraint (asked at the point it just evaluated, so answered from that
// evaluation, and from the history on replay). Only LN_COBYLA, GN_ISRES, GN_ORIG_DIRECT and
// GN_ORIG_DIRECT_L take constraints themselves; another local algorithm runs inside NLopt's
// AUGLAG (augmented Lagrangian), another global one is refused. The best point is the feasible
// evaluation (every c_i ≤ 0) of lowest objective, or, if none is feasible, the least infeasible
// (smallest max_i c_i).

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "optim/tuner/tuning_objective.h"

namespace nlopt {
class opt;
}

namespace adrc {

/// The algorithms `adrc tune` uses with constraints when no --algorithm is given (measured in
/// docs/tuning.md#constraints).
inline constexpr const char* kConstrainedDefaultAlgorithms = "GN_ORIG_DIRECT_L,LN_COBYLA";

struct TunerOptions {
  std::string global_algorithm = "GN_CRS2_LM";  ///< any NLopt name, or "none"
  std::string local_algorithm = "LN_BOBYQA";    ///< any NLopt name, or "none"
  int budget = 400;                             ///< objective evaluations in all, ≥ 1 (x0 counts)
  double global_fraction = 0.6;  ///< share of the budget for the global stage, in [0, 1]
  double time_limit = 0.0;       ///< [s], 0 = none
  std::uint64_t seed = 1;        ///< NLopt's RNG seed
};

/// Empty when valid, otherwise a message naming the option: unknown algorithm names (the
/// message lists the accepted prefixes), a global algorithm that is not global (or a local one
/// that needs gradients), a zero budget, ….
std::string ValidateTunerOptions(const TunerOptions& options);
/// With deployment constraints: empty when both stages can take them (see the header comment),
/// else a message naming the algorithm and listing those that can.
std::string ValidateConstrainedTunerOptions(const TunerOptions& options);
/// True if NLopt's `algorithm` takes inequality constraints without gradients.
bool AcceptsConstraints(const std::string& algorithm);

struct TuningRecord {
  int index = 0;
  std::string stage;      ///< "start", "global", "local"
  std::vector<double> x;  ///< unit cube
  double objective = 0.0;
  int diverged = 0;
  std::vector<double> constraints;  ///< the constraint statistics (deployment_constraint.h)
  double wall_time = 0.0;           ///< since the job started [s] (0 for replayed records)
  bool replayed = false;            ///< answered from a checkpoint's history
};

enum class TuningTermination { kBudgetExhausted, kConverged, kTimeLimit, kInterrupted, kFailure };
std::string_view TuningTerminationName(TuningTermination t);

/// In the spirit of ceres::Solver::Summary.
struct TuningSummary {
  TuningTermination termination = TuningTermination::kFailure;
  std::string message;  ///< human-readable, with NLopt's own result codes
  double initial_objective = 0.0;
  double final_objective = 0.0;
  std::vector<double> initial_x, best_x;  ///< unit cube
  std::vector<double> best_constraints;   ///< the best point's constraint statistics
  bool feasible = true;  ///< the best point meets every constraint (else it is the least
                         ///< infeasible evaluation)
  int evaluations = 0;
  int replayed_evaluations = 0;
  double wall_time = 0.0;  ///< [s] this session
};

/// What the tuner minimizes: the objective of a unit-cube point (TuningObjective::Evaluate for
/// the simulator; any function in tests).
using TuningFunction = std::function<TuningObjective::Evaluation(const std::vector<double>& x,
                                                                 const volatile bool* stop)>;

class GainTuner {
 public:
  GainTuner(const TuningObjective& objective, const TunerOptions& options)
      : objective_([&objective](const std::vector<double>& x, const volatile bool* stop) {
          return objective.Evaluate(x, stop);
        }),
        options_(options) {}
  GainTuner(TuningFunction objective, const TunerOptions& options)
      : objective_(std::move(objective)), options_(options) {}

  /// Records from a checkpoint to replay before evaluating anything new.
  void SetReplayHistory(std::vector<TuningRecord> history) { replay_ = std::move(history); }
  /// Called after every new evaluation (progress line, checkpointing), on the caller's thread.
  void SetObserver(std::function<void(const TuningRecord&, const std::vector<TuningRecord>&)> f) {
    observer_ = std::move(f);
  }
  /// Deployment constraints on the evaluations' `constraint_values` (those with an infinite
  /// limit are only recorded, not given to NLopt).
  void SetConstraints(std::vector<DeploymentConstraint> constraints) {
    constraints_ = std::move(constraints);
  }
  /// Polled before and during every evaluation (SIGINT).
  void SetStopFlag(const volatile bool* stop) { stop_ = stop; }

  /// Runs the job from x0 (unit cube). Never throws for expected outcomes (interruption, NLopt
  /// failures): the summary says what happened; the history has every evaluation.
  TuningSummary Run(const std::vector<double>& x0);

  const std::vector<TuningRecord>& history() const { return history_; }

 private:
  double Evaluate(const std::vector<double>& x, const std::string& stage);
  /// For NLopt's objective (callback 0) and constraint (callback 1) calls: the last evaluation
  /// if it is at x and this callback has not had it yet, else a new one.
  const TuningRecord& EvaluateShared(const std::vector<double>& x, const std::string& stage,
                                     int callback);
  /// max_i c_i over the constrained limits, at least 0 (0: feasible).
  double Violation(const TuningRecord& r) const;
  bool Constrained() const;  ///< some constraint has a finite limit
  /// What NLopt's callbacks of a stage get.
  struct StageContext {
    GainTuner* self;
    std::string stage;
  };
  /// Adds the vector constraint to a stage's optimizer (when a limit is finite).
  void AddConstraints(nlopt::opt* opt, StageContext* context);
  /// The global stage, then the local one from the best point so far (the rest of the
  /// budget); how they ended.
  TuningTermination RunStages(int dimension, std::string* message);
  /// One stage of at most `budget` evaluations (skipped for "none" or no budget): sets
  /// `last_result` to NLopt's result code (nlopt_result) and appends the stage's line to
  /// `message`. Throws StopRequested (private) on a stop request or the time limit.
  void RunStage(const std::string& stage, const std::string& algorithm, int budget, int dimension,
                int* last_result, std::string* message);
  /// The feasible evaluation with the lowest objective (the first of equals), else the least
  /// infeasible; history_ not empty.
  const TuningRecord& Best() const;
  /// Fills the summary's counts, objectives, best point, wall time and message.
  void Summarize(std::string message, TuningSummary* s) const;

  TuningFunction objective_;
  TunerOptions options_;
  std::vector<TuningRecord> replay_;
  std::vector<DeploymentConstraint> constraints_;
  std::array<bool, 2> served_ = {true, true};  ///< callbacks that had history_.back()
  std::vector<TuningRecord> history_;
  std::function<void(const TuningRecord&, const std::vector<TuningRecord>&)> observer_;
  const volatile bool* stop_ = nullptr;
  double start_time_ = 0.0;
  bool stop_requested_ = false;
  bool time_exceeded_ = false;
  bool budget_reached_ = false;  ///< a constrained stage asked beyond the budget
};

}  // namespace adrc
