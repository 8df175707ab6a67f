#pragma once
// A tune job (`adrc tune`, docs/tuning.md): the gain search of GainTuner on training runs, then
// the held-out validation of the start and the best gains.
//
//   training runs:    train_seeds plant draws (SamplePerturbations, LHS) from seed s
//   validation runs:  validate_seeds draws from seed s + kValidationSeedOffset (never trained on)
//   search:           GainTuner minimizing the training objective J_train(x) (tuning_objective.h)
//                     over the unit cube of the search space, from x0 = the start gains
//   validation:       J_val(start gains) and J_val(best gains) [m·s²], skipped when interrupted
//
// Resume: the history of an interrupted job (its checkpoint) is replayed by GainTuner, which
// brings NLopt back to the state it had; the result equals that of an uninterrupted job.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "optim/tuner/gain_tuner.h"
#include "optim/tuner/search_space.h"
#include "optim/tuner/tuning_objective.h"
#include "src/batch/plant_perturbation.h"
#include "src/batch/run_evaluator.h"
#include "src/sim/scenario.h"

namespace adrc {

/// The validation runs' seeds start at seed + kValidationSeedOffset.
inline constexpr std::uint64_t kValidationSeedOffset = 1000000;

/// Everything that defines a job, resolved (so that a resumed job needs no other file).
struct TuneJob {
  Scenario scenario;  ///< the base scenario, valid (as its loader returns it); its controller
                      ///< holds the start gains
  SearchSpace space;  ///< for scenario.controller.kind
  TunerOptions tuner;
  ObjectiveOptions objective;
  PerturbationSpec perturbation;  ///< of the training and validation runs; empty: nominal plant
  int train_seeds = 8;            ///< training runs per evaluation, in [1, 100000]
  int validate_seeds = 16;        ///< held-out validation runs, in [1, 100000]
  std::uint64_t seed = 1;         ///< the first training run's seed

  /// Where the inputs came from (provenance; file names as given). `model_file` (the nominal
  /// model's file, empty: the scenario's nominal_model) is not part of the job's file.
  std::string scenario_file, space_file, gains_file, model_file;

  std::uint64_t validation_seed() const { return seed + kValidationSeedOffset; }

  /// Empty when the job can run, otherwise a message naming the first bad field: a space for
  /// another controller, a start gain outside its bounds, the tuner, objective and perturbation
  /// settings, the run counts. Does not re-validate the scenario (its loader did).
  std::string Validate() const;
};

/// How to run a job (none of it changes the result).
struct TuneRunOptions {
  int threads = 0;            ///< worker threads, 0 = all cores
  int checkpoint_every = 10;  ///< call `checkpoint` every this many evaluations, and at the end
  std::vector<TuningRecord> replay;     ///< the history of an interrupted run of the same job
  const volatile bool* stop = nullptr;  ///< polled during the search (SIGINT); may be null
  /// Runs the training and validation batches; null: a BatchRunner of `threads` here.
  const RunEvaluator* evaluator = nullptr;
  /// Receives the whole history (replayed records included) to keep as a checkpoint.
  std::function<void(const std::vector<TuningRecord>& history)> checkpoint;
  /// Called after every new evaluation, after `checkpoint` (progress lines).
  std::function<void(const TuningRecord& latest, const std::vector<TuningRecord>& history)>
      progress;

  /// Empty when valid, else a message naming the option.
  std::string Validate() const;
};

/// The held-out validation of the start and the best gains.
struct TuneValidation {
  TuningObjective::Evaluation start, best;
};

/// In the spirit of ceres::Solver::Summary: what a job did and found.
struct TuneJobResult {
  TuningSummary summary;
  std::vector<TuningRecord> history;         ///< every evaluation, in order (replayed included)
  ControllerConfig best_config;              ///< the start configuration with the best gains
  std::optional<TuneValidation> validation;  ///< absent when the job was interrupted

  bool interrupted() const { return summary.termination == TuningTermination::kInterrupted; }
};

/// Runs the job: search, final checkpoint, validation. Throws std::invalid_argument when
/// job.Validate() or options.Validate() fails; otherwise never throws for expected outcomes
/// (interruption, NLopt failures), which the summary reports.
TuneJobResult RunTuneJob(const TuneJob& job, const TuneRunOptions& options);

}  // namespace adrc
