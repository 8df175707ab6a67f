#include "src/batch/robustness_study.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <span>
#include <utility>

#include "src/batch/run_record.h"
#include "src/control/controller.h"
#include "src/sim/controller_for_plant.h"

namespace adrc {

namespace {

std::string OutOfRange(const char* field, long long value, const std::string& allowed) {
  return std::string(field) + " = " + std::to_string(value) + ": must be " + allowed;
}

std::vector<ErrorNormTrace> MakeTraces(const ErrorTraceShape& shape, std::size_t count) {
  std::vector<ErrorNormTrace> traces;
  traces.reserve(count);
  for (std::size_t i = 0; i < count; ++i) traces.emplace_back(shape.every, shape.rows);
  return traces;
}

std::size_t EnvelopeRuns(const RobustnessStudyOptions& o, const RobustnessStudy& study) {
  return std::min<std::size_t>(static_cast<std::size_t>(o.envelope_runs), study.samples.size());
}

std::vector<ControllerConfig> Configs(const RobustnessStudy& study) {
  std::vector<ControllerConfig> configs;
  for (const RobustnessController& c : study.controllers) configs.push_back(c.config);
  return configs;
}

// A trace for (controller c, run i) is kept from before when that run completed before and
// its trace is not empty.
bool HasTrace(const std::vector<std::vector<ErrorNormTrace>>& traces, std::size_t c,
              std::size_t i) {
  return c < traces.size() && i < traces[c].size() && !traces[c][i].time().empty();
}

// study->envelope_traces as [controller][n_env]: the given traces of the runs `previous` holds as
// completed, an empty trace ready to record for every other run.
void PrepareEnvelopeTraces(std::size_t n_env, const std::vector<std::vector<RunResult>>& previous,
                           RobustnessStudy* study) {
  std::vector<std::vector<ErrorNormTrace>>& traces = study->envelope_traces;
  traces.resize(study->controllers.size());
  for (std::size_t c = 0; c < traces.size(); ++c) {
    std::vector<ErrorNormTrace> kept =
        MakeTraces(ErrorTraceShape{study->trace_shape.every, 0}, n_env);
    for (std::size_t i = 0; i < n_env; ++i) {
      const bool completed = c < previous.size() && previous[c][i].status == RunStatus::kCompleted;
      if (completed && HasTrace(traces, c, i)) kept[i] = std::move(traces[c][i]);
    }
    traces[c] = std::move(kept);
  }
}

// Simulates the selected runs (tracing those of the first n_env into study->envelope_traces) and
// merges them into study->results. A new study's results are filled in place (no second copy).
void SimulateSelection(const RobustnessStudyOptions& o, const RunSelection& selection,
                       const RobustnessStudyHooks& hooks, std::size_t n_env, bool fresh_study,
                       RobustnessStudy* study, RobustnessRunSummary* summary) {
  std::vector<PerturbationSample> picked;
  const bool all = selection.runs.size() == study->samples.size();  // positions 0 … n-1
  if (!all) {
    picked.reserve(selection.runs.size());
    for (std::size_t i : selection.runs) picked.push_back(study->samples[i]);
  }
  const std::span<const PerturbationSample> run_samples =
      all ? std::span<const PerturbationSample>(study->samples) : picked;
  auto& env = study->envelope_traces;
  for (std::size_t i : selection.runs) {
    if (i >= n_env) break;
    for (auto& per : env)
      per[i] = ErrorNormTrace(study->trace_shape.every, study->trace_shape.rows);
  }
  BatchOptions options;
  options.threads = o.threads;
  options.stop = hooks.stop;
  options.progress = hooks.progress;
  options.trace = [&](std::size_t c, std::size_t j) -> TraceSink* {
    const std::size_t i = selection.runs[j];
    return i < n_env ? &env[c][i] : nullptr;
  };
  const auto t0 = std::chrono::steady_clock::now();
  std::optional<BatchRunner> local;
  if (hooks.evaluator == nullptr) local.emplace(o.threads);
  const RunEvaluator& evaluator = hooks.evaluator ? *hooks.evaluator : *local;
  const std::vector<ControllerConfig> configs = Configs(*study);
  if (fresh_study && all) {  // into the planned results, as they are
    evaluator.RunInto(study->scenario, configs, run_samples, options, &study->results);
    for (const auto& per : study->results) {
      summary->simulated += std::count_if(per.begin(), per.end(), IsFinished);
    }
  } else {
    const auto fresh = evaluator.Run(study->scenario, configs, run_samples, options);
    summary->simulated = MergeResumedRuns(fresh, selection.runs, &study->results);
  }
  summary->interrupted = hooks.stop != nullptr && *hooks.stop;
  summary->wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void BuildEnvelopes(std::size_t n_env, RobustnessStudy* study) {
  study->envelopes.clear();
  for (std::size_t c = 0; c < study->controllers.size(); ++c) {
    std::vector<const ErrorNormTrace*> complete;
    for (std::size_t i = 0; i < n_env; ++i) {
      if (study->results[c][i].status == RunStatus::kCompleted) {
        complete.push_back(&study->envelope_traces[c][i]);
      }
    }
    study->envelopes.push_back(EndEffectorEnvelope(complete));
  }
}

// The worst run of each controller, simulated again with a trace (a run is a pure function of
// its inputs, so this also checks that it reproduces its record).
void ReplayWorstRuns(bool interrupted, RobustnessStudy* study, RobustnessRunSummary* summary) {
  study->worst_traces = MakeTraces(study->trace_shape, study->controllers.size());
  if (interrupted) return;
  for (std::size_t c = 0; c < study->controllers.size(); ++c) {
    if (study->analysis[c].worst.empty()) continue;
    const std::size_t pos = study->analysis[c].worst.front().position;
    Scenario s = ApplyPerturbation(study->scenario, study->samples[pos]);
    s.controller = study->controllers[c].config;
    auto controller = MakeControllerForPlant(s.controller, s.nominal, s.hardware);
    const RunResult again =
        RunClosedLoop(s, *controller, study->samples[pos].seed, &study->worst_traces[c]);
    if (!SameRecord(again, study->results[c][pos])) summary->not_reproduced.push_back(c);
  }
}

// The analysis over the runs some controller finished. A study interrupted early (at most an
// eighth of its runs finished) is analysed on a copy of those runs only, its worst runs' positions
// mapped back: every statistic leaves unfinished runs out and keeps the run order, so the result
// is the same, in a moment however many runs were planned.
std::vector<ControllerRobustness> Analyze(const RobustnessStudyOptions& o,
                                          const RobustnessAnalysisOptions& options,
                                          const RobustnessStudy& study) {
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < study.samples.size(); ++i) {
    bool any = false;
    for (const auto& per : study.results) any = any || IsFinished(per[i]);
    if (any) kept.push_back(i);
  }
  if (kept.size() > study.samples.size() / 8) {
    return AnalyzeRobustness(study.results, study.samples, o.spec, options);
  }
  std::vector<PerturbationSample> samples;
  samples.reserve(kept.size());
  for (std::size_t i : kept) samples.push_back(study.samples[i]);
  std::vector<std::vector<RunResult>> results(study.results.size());
  for (std::size_t c = 0; c < results.size(); ++c) {
    results[c].reserve(kept.size());
    for (std::size_t i : kept) results[c].push_back(study.results[c][i]);
  }
  std::vector<ControllerRobustness> out = AnalyzeRobustness(results, samples, o.spec, options);
  for (ControllerRobustness& a : out) {
    for (WorstRun& w : a.worst) w.position = kept[w.position];
  }
  return out;
}

void CountRuns(const RobustnessStudy& study, RobustnessRunSummary* summary) {
  for (const auto& per : study.results) {
    for (const RunResult& r : per) {
      ++summary->total;
      if (IsFinished(r)) ++summary->finished;
    }
  }
}

}  // namespace

std::string RobustnessStudyOptions::Validate() const {
  if (runs < 1 || runs > kMaxStudyRuns) {
    return OutOfRange("runs", runs, "in [1, " + std::to_string(kMaxStudyRuns) + "]");
  }
  if (threads < 1) return OutOfRange("threads", threads, ">= 1");
  if (worst < 0) return OutOfRange("worst", worst, ">= 0");
  if (envelope_runs < 0) return OutOfRange("envelope_runs", envelope_runs, ">= 0");
  if (bootstrap < 100 || bootstrap > 1000000) {
    return OutOfRange("bootstrap", bootstrap, "in [100, 1000000]");
  }
  return "";
}

RobustnessStudy PlanRobustnessStudy(const Scenario& base,
                                    const std::vector<RobustnessController>& controllers,
                                    const RobustnessStudyOptions& o) {
  RobustnessStudy study;
  study.scenario = base;
  study.scenario.controller = controllers.front().config;
  study.spec = o.spec;
  study.sampling = o.sampling;
  study.base_seed = o.base_seed;
  study.controllers = controllers;
  study.reference = o.reference;
  study.bootstrap_resamples = o.bootstrap;
  study.trace_shape = ErrorTraceShapeFor(base);
  study.samples =
      SamplePerturbations(o.spec, base.plant, base.hardware, o.runs, o.base_seed, o.sampling);
  study.results.assign(controllers.size(), std::vector<RunResult>(study.samples.size()));
  for (std::vector<RunResult>& per : study.results) {
    for (std::size_t i = 0; i < per.size(); ++i) {
      per[i].status = RunStatus::kInterrupted;
      per[i].seed = study.samples[i].seed;  // as the batch leaves a run it did not reach
    }
  }
  return study;
}

RunSelection SelectRunsToSimulate(const std::vector<std::vector<RunResult>>& previous,
                                  std::size_t runs, int envelope_runs,
                                  const std::vector<std::vector<ErrorNormTrace>>& traces) {
  const std::size_t n_env = std::min<std::size_t>(static_cast<std::size_t>(envelope_runs), runs);
  RunSelection selection;
  for (std::size_t i = 0; i < runs; ++i) {
    bool all = true, untraced = false;
    for (std::size_t c = 0; c < previous.size(); ++c) {
      all = all && IsFinished(previous[c][i]);
      untraced = untraced || (i < n_env && previous[c][i].status == RunStatus::kCompleted &&
                              !HasTrace(traces, c, i));
    }
    if (previous.empty() || !all || untraced) selection.runs.push_back(i);
    if (previous.empty()) continue;
    selection.finished_before += all;
    selection.again += all && untraced;
  }
  return selection;
}

long MergeResumedRuns(const std::vector<std::vector<RunResult>>& fresh,
                      const std::vector<std::size_t>& positions,
                      std::vector<std::vector<RunResult>>* results) {
  long finished = 0;
  for (std::size_t c = 0; c < fresh.size(); ++c) {
    for (std::size_t j = 0; j < positions.size(); ++j) {
      const RunResult& r = fresh[c][j];
      RunResult& slot = (*results)[c][positions[j]];
      if (IsFinished(r)) ++finished;
      if (IsFinished(r) || !IsFinished(slot)) slot = r;
    }
  }
  return finished;
}

ErrorTraceShape ErrorTraceShapeFor(const Scenario& base) {
  const long steps = std::lround(base.simulation.duration / base.controller.sample_time);
  ErrorTraceShape shape;
  shape.every = static_cast<int>(std::max<long>(10, (steps + 999) / 1000));
  shape.rows = static_cast<std::size_t>(steps / shape.every + 2);
  return shape;
}

RobustnessRunSummary RunRobustnessStudy(const RobustnessStudyOptions& o,
                                        const std::vector<std::vector<RunResult>>& previous,
                                        const RobustnessStudyHooks& hooks, RobustnessStudy* study) {
  RobustnessRunSummary summary;
  if (!previous.empty()) study->results = previous;
  const std::size_t n_env = EnvelopeRuns(o, *study);
  PrepareEnvelopeTraces(n_env, previous, study);
  const RunSelection selection = SelectRunsToSimulate(previous, study->samples.size(),
                                                      o.envelope_runs, study->envelope_traces);
  SimulateSelection(o, selection, hooks, n_env, previous.empty(), study, &summary);
  CountRuns(*study, &summary);
  study->partial = summary.interrupted || summary.finished < summary.total;
  if (!study->partial && hooks.runs_finished) hooks.runs_finished(*study);

  RobustnessAnalysisOptions analysis_options;
  analysis_options.reference = o.reference;
  analysis_options.worst_runs = o.worst;
  analysis_options.bootstrap_resamples = o.bootstrap;
  analysis_options.bootstrap_seed = o.base_seed;
  study->analysis = Analyze(o, analysis_options, *study);
  for (const ControllerRobustness& a : study->analysis) {
    summary.diverged += a.diverged;
    summary.failed += a.failed;
  }
  BuildEnvelopes(n_env, study);
  ReplayWorstRuns(summary.interrupted, study, &summary);
  return summary;
}

}  // namespace adrc
