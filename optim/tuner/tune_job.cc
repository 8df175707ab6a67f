#include "optim/tuner/tune_job.h"

#include <optional>
#include <stdexcept>

#include "src/batch/batch_runner.h"

namespace adrc {

namespace {

constexpr int kMaxSeeds = 100000;

std::string ValidateRunCount(const char* option, int n) {
  if (n >= 1 && n <= kMaxSeeds) return {};
  return std::string(option) + " = " + std::to_string(n) + ": must be in [1, " +
         std::to_string(kMaxSeeds) + "]";
}

// The job's runs (training or validation): n LHS draws of the perturbation from `seed` on.
std::vector<PerturbationSample> JobRuns(const TuneJob& job, int n, std::uint64_t seed) {
  return SamplePerturbations(job.perturbation, job.scenario.plant, job.scenario.hardware, n, seed,
                             SamplingMethod::kLhs);
}

}  // namespace

std::string TuneJob::Validate() const {
  const std::string space_prefix = space_file.empty() ? "" : space_file + ": ";
  if (space.controller != scenario.controller.kind) {
    return space_prefix + "$.controller = \"" + std::string(ControllerName(space.controller)) +
           "\": this search space is for another controller than --controller " +
           std::string(ControllerName(scenario.controller.kind));
  }
  if (const std::string e = ValidateSearchSpaceStart(space, scenario.controller); !e.empty())
    return space_prefix + "$." + e;
  if (std::string e = ValidateTunerOptions(tuner); !e.empty()) return e;
  if (std::string e = ValidateObjectiveOptions(objective); !e.empty()) return e;
  if (!objective.constraints.empty()) {
    if (std::string e = ValidateConstrainedTunerOptions(tuner); !e.empty()) return e;
  }
  if (const std::string e = ValidatePerturbationForScenario(perturbation, scenario); !e.empty())
    return "--perturb: " + e;
  if (std::string e = ValidateRunCount("--train-seeds", train_seeds); !e.empty()) return e;
  return ValidateRunCount("--validate-seeds", validate_seeds);
}

std::string TuneRunOptions::Validate() const {
  if (threads < 0)
    return "--threads = " + std::to_string(threads) + ": must be >= 1 (or 0 = all cores)";
  if (checkpoint_every < 1)
    return "--checkpoint-every = " + std::to_string(checkpoint_every) + ": must be >= 1";
  return {};
}

TuneJobResult RunTuneJob(const TuneJob& job, const TuneRunOptions& options) {
  for (const std::string& error : {job.Validate(), options.Validate()}) {
    if (!error.empty()) throw std::invalid_argument("RunTuneJob: " + error);
  }
  std::optional<BatchRunner> local;
  if (options.evaluator == nullptr) local.emplace(options.threads);
  const RunEvaluator& runner = options.evaluator ? *options.evaluator : *local;
  const TuningObjective train(job.scenario, job.space, JobRuns(job, job.train_seeds, job.seed),
                              job.objective, runner, options.threads);
  const TuningObjective validation(job.scenario, job.space,
                                   JobRuns(job, job.validate_seeds, job.validation_seed()),
                                   job.objective, runner, options.threads);
  GainTuner tuner(train, job.tuner);
  tuner.SetConstraints(job.objective.constraints);
  tuner.SetStopFlag(options.stop);
  tuner.SetReplayHistory(options.replay);
  tuner.SetObserver(
      [&options](const TuningRecord& latest, const std::vector<TuningRecord>& history) {
        if (options.checkpoint && static_cast<int>(history.size()) % options.checkpoint_every == 0)
          options.checkpoint(history);
        if (options.progress) options.progress(latest, history);
      });

  const ControllerConfig& start = job.scenario.controller;
  const std::vector<double> x0 = job.space.StartPoint(start);
  TuneJobResult result;
  result.summary = tuner.Run(x0);
  result.history = tuner.history();
  if (options.checkpoint) options.checkpoint(result.history);
  // Interrupted before the first evaluation, there is no best point: the start stands.
  const std::vector<double>& best_x = result.summary.best_x.empty() ? x0 : result.summary.best_x;
  result.best_config = job.space.Apply(start, best_x);
  if (!result.interrupted()) {
    result.validation = TuneValidation{validation.EvaluateConfig(job.space.Apply(start, x0)),
                                       validation.EvaluateConfig(result.best_config)};
  }
  return result;
}

}  // namespace adrc
