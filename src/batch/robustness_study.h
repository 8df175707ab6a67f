#pragma once
// The Monte Carlo robustness study (docs/robustness.md): every controller on the same N runs,
// run k with disturbance seed S + k and plant perturbation k (sampled from the spec), in
// parallel; then the statistics (robustness_analysis.h), the end-effector error envelopes of the
// first M runs and a traced replay of every controller's worst run.
//
// Stages, each a free function:
//   PlanRobustnessStudy   options + base scenario + controllers → a study with its samples and
//                         every result "not run" (kInterrupted)
//   SelectRunsToSimulate  which runs a (possibly resumed) study must simulate
//   RunRobustnessStudy    simulates them, merges them with the runs finished before (a resumed
//                         study), analyses, builds the envelopes and replays the worst runs
// A run is a pure function of its inputs, so a study resumed from any subset of finished runs
// ends with the same results as an uninterrupted one.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "src/batch/batch_runner.h"
#include "src/batch/plant_perturbation.h"
#include "src/batch/robustness_analysis.h"
#include "src/batch/run_evaluator.h"
#include "src/sim/closed_loop_simulator.h"
#include "src/sim/scenario.h"

namespace adrc {

/// Upper bound on the number of runs per controller, wherever runs are given (options, JSON).
inline constexpr long long kMaxStudyRuns = 10'000'000;

/// The decimation of the envelope and worst-run traces of a study on `base`: every 10th control
/// step, or more so that a trace holds about 1000 rows; `rows` is the most a trace holds.
struct ErrorTraceShape {
  int every = 10;
  std::size_t rows = 0;
};
ErrorTraceShape ErrorTraceShapeFor(const Scenario& base);

/// One controller of a study.
struct RobustnessController {
  std::string name;
  ControllerConfig config;
  std::string gains_file;  ///< empty: the scenario's configuration
};

struct RobustnessStudyOptions {
  int runs = 100;  ///< runs per controller, in [1, kMaxStudyRuns]
  PerturbationSpec spec;
  SamplingMethod sampling = SamplingMethod::kLhs;
  std::uint64_t base_seed = 1;  ///< run k: disturbance seed base_seed + k
  std::size_t reference = 0;    ///< the controller the others are compared with
  int threads = 1;              ///< worker threads, ≥ 1
  int worst = 5;                ///< worst runs listed per controller, ≥ 0
  int envelope_runs = 100;      ///< runs per controller traced for the envelope, ≥ 0
  int bootstrap = 2000;         ///< bootstrap resamples, in [100, 1000000]

  /// Empty when valid, else "<field> = <value>: must be …" naming the first bad field.
  std::string Validate() const;
};

/// Everything a report is made of.
struct RobustnessStudy {
  std::string scenario_file;
  std::string model_file;  ///< --model file of the nominal model; empty: the scenario's
  Scenario scenario;       ///< the base scenario (nominal plant)
  PerturbationSpec spec;
  SamplingMethod sampling = SamplingMethod::kLhs;
  std::uint64_t base_seed = 1;
  bool partial = false;  ///< interrupted: only finished runs are reported
  std::vector<RobustnessController> controllers;
  std::size_t reference = 0;
  int bootstrap_resamples = 2000;
  std::vector<PerturbationSample> samples;
  std::vector<std::vector<RunResult>> results;  ///< [controller][run]
  std::vector<ControllerRobustness> analysis;   ///< per controller
  std::vector<PercentileEnvelope> envelopes;    ///< per controller (may be empty)
  /// Per controller, the error-norm trace of its worst run (empty traces: none).
  std::vector<ErrorNormTrace> worst_traces;
  /// [controller][run < M]: the error-norm traces of the first M = min(envelope_runs, runs)
  /// runs, which make the envelope (empty: not traced). Given to RunRobustnessStudy, those of
  /// the runs `previous` holds as completed are kept (a resumed study: not simulated again).
  std::vector<std::vector<ErrorNormTrace>> envelope_traces;
  std::string out_dir;          ///< as given on the command line (used in replay commands)
  ErrorTraceShape trace_shape;  ///< of the base scenario as given to PlanRobustnessStudy
};

/// The study of `controllers` (at least one) on `base` with `options` (which must be valid):
/// its samples (SamplePerturbations) and every result kInterrupted. The base scenario's
/// controller becomes the first controller's configuration.
RobustnessStudy PlanRobustnessStudy(const Scenario& base,
                                    const std::vector<RobustnessController>& controllers,
                                    const RobustnessStudyOptions& options);

/// The runs that must be simulated: all of them when `previous` is empty, else those some
/// controller did not finish before plus those of the first `envelope_runs` that some controller
/// completed without a trace in `traces` ([controller][run], as RobustnessStudy::envelope_traces;
/// empty: none), whose traces make the envelope.
struct RunSelection {
  std::vector<std::size_t> runs;    ///< positions, ascending
  std::size_t finished_before = 0;  ///< runs every controller finished before
  std::size_t again = 0;            ///< of those, simulated again for the envelope
};
RunSelection SelectRunsToSimulate(const std::vector<std::vector<RunResult>>& previous,
                                  std::size_t runs, int envelope_runs,
                                  const std::vector<std::vector<ErrorNormTrace>>& traces = {});

/// Merges fresh results (fresh[c][j] for run positions[j]) into results[c][run]: a run finished
/// before keeps its record unless it was simulated to the end again. Returns the number of fresh
/// results that finished.
long MergeResumedRuns(const std::vector<std::vector<RunResult>>& fresh,
                      const std::vector<std::size_t>& positions,
                      std::vector<std::vector<RunResult>>* results);

struct RobustnessStudyHooks {
  std::function<void(const BatchProgress&)> progress;  ///< may be empty
  const volatile bool* stop = nullptr;                 ///< may be null
  /// Runs the simulations; null: a BatchRunner of options.threads in this process.
  const RunEvaluator* evaluator = nullptr;
  /// Called once every run of the study has finished (never for a partial study), before the
  /// analysis, whose bootstrap does not poll `stop`: e.g. to save the runs. May be empty.
  std::function<void(const RobustnessStudy&)> runs_finished;
};

/// What RunRobustnessStudy did.
struct RobustnessRunSummary {
  bool interrupted = false;
  long simulated = 0;         ///< runs simulated to the end in this call
  long finished = 0;          ///< finished runs of the study (all controllers)
  long total = 0;             ///< runs of the study (all controllers)
  long diverged = 0;          ///< diverged runs of the study
  long failed = 0;            ///< failed runs of the study (a failure criterion tripped)
  double wall_seconds = 0.0;  ///< simulating the batch
  /// Controllers whose worst run did not reproduce its record when simulated again.
  std::vector<std::size_t> not_reproduced;
};

/// Runs `study` (from PlanRobustnessStudy with the same `options`), taking the runs finished in
/// `previous` (results[controller][run] of an earlier batch of the same study; empty: none) and
/// the envelope traces of those already in study->envelope_traces, and fills results, partial,
/// analysis, envelope_traces, envelopes and worst_traces.
RobustnessRunSummary RunRobustnessStudy(const RobustnessStudyOptions& options,
                                        const std::vector<std::vector<RunResult>>& previous,
                                        const RobustnessStudyHooks& hooks, RobustnessStudy* study);

}  // namespace adrc
