#include "src/cli/robustness_command.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "src/batch/robustness_study.h"
#include "src/batch/study_memory.h"
#include "src/cli/cli_common.h"
#include "src/cli/gain_files.h"
#include "src/cli/interrupt.h"
#include "src/cli/perturb_from.h"
#include "src/cli/run_engine.h"
#include "src/common/available_memory.h"
#include "src/common/input_error.h"
#include "src/common/output_marker.h"
#include "src/io/inputs/perturbation_json.h"
#include "src/io/reports/robustness_report_json.h"
#include "src/io/reports/robustness_report_markdown.h"
#include "src/io/reports/robustness_runs_json.h"
#include "src/io/reports/robustness_traces_json.h"
#include "src/plot/robustness_figures.h"

namespace adrc::cli {

namespace {

// Progress on stderr: in place (\r) on a terminal, a line every 5 s otherwise.
class ProgressLine {
 public:
  explicit ProgressLine(bool enabled)
      : enabled_(enabled), tty_(isatty(STDERR_FILENO) == 1), start_(Clock::now()), last_(start_) {}
  void Update(const BatchProgress& p) {
    if (!enabled_) return;
    const auto now = Clock::now();
    const double since = std::chrono::duration<double>(now - last_).count();
    const bool final = p.done == p.total;
    if (!final && since < (tty_ ? 0.2 : 5.0)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0 ? static_cast<double>(p.done) / elapsed : 0.0;
    const double eta = rate > 0 ? static_cast<double>(p.total - p.done) / rate : 0.0;
    std::fprintf(stderr, "%srobustness: %ld/%ld runs (%.0f %%), %.1f runs/s, ETA %s%s",
                 tty_ ? "\r" : "", p.done, p.total,
                 100.0 * static_cast<double>(p.done) / static_cast<double>(p.total), rate,
                 FormatSeconds(eta).c_str(), tty_ ? "   " : "\n");
    if (tty_ && final) std::fputc('\n', stderr);
    std::fflush(stderr);
    printed_ = true;
    ended_ = final;
  }
  /// Ends an in-place line that did not reach 100 % (an interrupted batch).
  void Finish() {
    if (enabled_ && tty_ && printed_ && !ended_) {
      std::fputc('\n', stderr);
      std::fflush(stderr);
    }
  }

 private:
  using Clock = std::chrono::steady_clock;
  static std::string FormatSeconds(double s) {
    char buf[32];
    if (s < 90) {
      std::snprintf(buf, sizeof buf, "%.0f s", s);
    } else {
      std::snprintf(buf, sizeof buf, "%d min %02d s", static_cast<int>(s) / 60,
                    static_cast<int>(s) % 60);
    }
    return buf;
  }
  bool enabled_, tty_;
  Clock::time_point start_, last_;
  bool printed_ = false;
  bool ended_ = false;
};

}  // namespace

void AddRobustnessCommand(CLI::App& app, RobustnessOptions* o) {
  CLI::App* cmd = app.add_subcommand(
      "robustness",
      "Monte Carlo robustness study: every controller on the same perturbed plants and "
      "disturbance seeds, with statistics, paired comparison, worst runs and figures");
  cmd->add_option("scenario", o->scenario,
                  "Scenario JSON file (its optional \"robustness\" "
                  "section gives defaults for the options below)")
      ->required();
  cmd->add_option("--controllers", o->controllers,
                  "Comma-separated controllers, or 'all' (default: the scenario's list, or all)");
  cmd->add_option("--runs", o->runs, "Runs per controller (default: the scenario's, or 100)");
  cmd->add_option("--perturb", o->perturb,
                  "Plant perturbation relative to nominal, e.g. 'masses=20%,inertias=20%', "
                  "'J0=normal:10%', 'amplitude=2..8', 'hold=0.005/0.01', or 'none' "
                  "(default: the scenario's, or none)");
  AddPerturbFromOption(cmd, &o->perturb_from);
  cmd->add_option("--sampling", o->sampling,
                  "lhs (Latin hypercube) or random (default: the scenario's, or lhs)");
  cmd->add_option("--threads", o->threads, "Worker threads, >= 1 (default: all cores)");
  cmd->add_option("--seed", o->seed,
                  "Base seed S: run k has disturbance seed S + k (default: the scenario's)")
      ->check(SeedValidator());
  cmd->add_option("--gains", o->gains,
                  "Gain-set file for one of the controllers (repeatable); the others keep the "
                  "scenario's gains");
  AddModelOption(cmd, &o->model);
  cmd->add_option("--reference", o->reference,
                  "Controller the others are compared with (default: the first)");
  cmd->add_option("--worst", o->worst, "Worst runs listed per controller")->capture_default_str();
  cmd->add_option("--envelope-runs", o->envelope_runs,
                  "Runs per controller whose decimated error traces make the p5-p95 envelope")
      ->capture_default_str();
  cmd->add_option("--bootstrap", o->bootstrap, "Bootstrap resamples for the confidence intervals")
      ->capture_default_str();
  cmd->add_option("--out", o->out, "Output directory")->capture_default_str();
  cmd->add_flag("--no-figures", o->no_figures, "Do not draw figures");
  cmd->add_flag("--quiet", o->quiet, "No progress line on stderr");
  cmd->add_flag("--resume", o->resume,
                "Continue the interrupted batch in --out: the runs its runs.json holds are kept, "
                "the others simulated (give the same options as the first time)");
}

namespace {

// "--<field> = …" from RobustnessStudyOptions::Validate()'s "<field> = …" (envelope_runs is
// --envelope-runs).
std::string OptionMessage(std::string err) {
  const std::size_t end = err.find(' ');
  std::replace(err.begin(), err.begin() + static_cast<std::ptrdiff_t>(end), '_', '-');
  return "--" + err;
}

// The options given on the command line, checked before any work (the others come from the
// scenario's robustness section, or their defaults).
struct GivenOptions {
  RobustnessStudyOptions study;  ///< runs, spec, sampling, seed and threads not resolved yet
  std::optional<SamplingMethod> sampling;
  std::optional<PerturbationSpec> spec;
};

GivenOptions ParseGivenOptions(const RobustnessOptions& o) {
  GivenOptions given;
  given.study.runs = o.runs.value_or(given.study.runs);
  given.study.threads = o.threads.value_or(1);
  given.study.worst = o.worst;
  given.study.envelope_runs = o.envelope_runs;
  given.study.bootstrap = o.bootstrap;
  if (const std::string err = given.study.Validate(); !err.empty()) {
    throw InputError(OptionMessage(err));
  }
  if (o.sampling) {
    SamplingMethod m;
    if (!ParseSamplingMethod(*o.sampling, &m)) {
      throw InputError("--sampling = \"" + *o.sampling + "\": must be lhs or random");
    }
    given.sampling = m;
  }
  if (o.perturb) {
    given.spec = *o.perturb == "none" ? PerturbationSpec{} : ParsePerturbationText(*o.perturb);
  }
  return given;
}

// --controllers, else the scenario's list, else all.
std::string ControllerList(const RobustnessOptions& o, const RobustnessSettings& settings) {
  if (o.controllers) return *o.controllers;
  if (!settings.controllers) return "all";
  std::string list;
  for (const std::string& n : *settings.controllers) list += (list.empty() ? "" : ",") + n;
  return list;
}

std::vector<RobustnessController> ResolveControllers(const RobustnessOptions& o,
                                                     const std::vector<ControllerKind>& kinds,
                                                     const std::string& list,
                                                     const Scenario& base) {
  const std::vector<std::optional<GainSet>> gain_sets =
      LoadGainFiles(o.gains, kinds, base, "the controllers (" + list + ")");
  std::vector<RobustnessController> controllers(kinds.size());
  for (std::size_t c = 0; c < kinds.size(); ++c) {
    controllers[c].name = std::string(ControllerName(kinds[c]));
    controllers[c].config = base.controller;
    controllers[c].config.kind = kinds[c];
    if (gain_sets[c]) {
      controllers[c].config = gain_sets[c]->controller;
      controllers[c].gains_file = gain_sets[c]->source;
    }
  }
  return controllers;
}

std::size_t ResolveReference(const RobustnessOptions& o, const std::vector<ControllerKind>& kinds,
                             const std::string& list) {
  if (!o.reference) return 0;
  const ControllerKind ref = ParseControllerOrThrow(*o.reference, "--reference");
  const auto it = std::find(kinds.begin(), kinds.end(), ref);
  if (it == kinds.end()) {
    throw InputError("--reference " + *o.reference + ": not among the controllers (" + list + ")");
  }
  return static_cast<std::size_t>(it - kinds.begin());
}

// The study's options: the command line's, else the scenario's robustness section's, else the
// defaults. Throws InputError for a perturbation the scenario cannot take.
RobustnessStudyOptions ResolveOptions(const RobustnessOptions& o, const GivenOptions& given,
                                      const RobustnessSettings& settings, const Scenario& base,
                                      const std::vector<RobustnessController>& controllers) {
  RobustnessStudyOptions study = given.study;
  study.spec = given.spec ? *given.spec : settings.perturbation.value_or(PerturbationSpec{});
  if (o.perturb_from) {
    ApplyPerturbFrom(*o.perturb_from, given.spec.has_value(), o.perturb.value_or(""), &study.spec);
  }
  Scenario with = base;  // each controller's sample time (a latency is whole periods of it)
  for (const RobustnessController& c : controllers) {
    with.controller = c.config;
    if (const std::string err = ValidatePerturbationForScenario(study.spec, with); !err.empty()) {
      throw InputError(
          (given.spec ? std::string("--perturb: ") : o.scenario + ": $.robustness.perturbation.") +
          err);
    }
  }
  study.runs = o.runs.value_or(settings.runs.value_or(100));
  study.sampling = given.sampling.value_or(settings.sampling.value_or(SamplingMethod::kLhs));
  study.base_seed = o.seed.value_or(settings.seed.value_or(base.seed));
  study.threads = ResolveThreadCount(o.threads.value_or(0));
  return study;
}

// Refuses a study whose estimated peak memory (src/batch/study_memory.h) exceeds the memory
// available now, before any sampling or allocation.
void RequireMemoryFor(const RobustnessOptions& o, const RobustnessStudyOptions& options,
                      const Scenario& base, std::size_t controllers) {
  StudyMemoryInput input = StudyMemoryInputFor(options, base, controllers);
  if (o.resume) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(std::filesystem::path(o.out) / "runs.json", ec);
    input.resume = true;
    input.resume_file_bytes = ec ? 0 : size;
  }
  const std::uint64_t needed = EstimateStudyMemory(input);
  const std::optional<AvailableMemory> available = QueryAvailableMemory();
  if (!available || needed <= available->bytes) return;
  throw InputError("--runs = " + std::to_string(options.runs) + " with " +
                   std::to_string(controllers) + " controller" + (controllers == 1 ? "" : "s") +
                   ": the study needs about " + FormatBytes(needed) +
                   " of memory (estimate: docs/robustness.md#memory), more than the " +
                   FormatBytes(available->bytes) + " available (" + available->source +
                   "); give fewer --runs or --controllers, or split the study with --seed");
}

// The planned study of the command line's job; its reference is options->reference.
RobustnessStudy PlanStudy(const RobustnessOptions& o, RobustnessStudyOptions* options) {
  const GivenOptions given = ParseGivenOptions(o);
  Scenario base = LoadScenarioForRun(o.scenario, std::nullopt);
  if (o.model) ApplyModelFile(*o.model, &base);
  const RobustnessSettings settings = LoadRobustnessSettings(o.scenario);
  const std::string list = ControllerList(o, settings);
  const std::vector<ControllerKind> kinds = ParseControllerList(list);
  const std::vector<RobustnessController> controllers = ResolveControllers(o, kinds, list, base);
  const std::size_t reference = ResolveReference(o, kinds, list);
  *options = ResolveOptions(o, given, settings, base, controllers);
  options->reference = reference;
  RequireMemoryFor(o, *options, base, controllers.size());
  RobustnessStudy study = PlanRobustnessStudy(base, controllers, *options);
  study.scenario_file = o.scenario;
  study.model_file = o.model.value_or("");
  study.out_dir = o.out;
  return study;
}

// --resume: the runs an earlier batch of this job finished, taken from its runs.json, and the
// envelope traces it recorded (into study->envelope_traces).
std::vector<std::vector<RunResult>> LoadResumeState(const RobustnessOptions& o,
                                                    RobustnessStudy* study) {
  if (!o.resume) return {};
  const std::filesystem::path dir(o.out);
  const std::string runs_file = (dir / "runs.json").string();
  if (!std::filesystem::exists(runs_file)) {
    throw InputError("--resume: " + runs_file +
                     " does not exist (no batch to continue there; run without --resume)");
  }
  std::vector<std::vector<RunResult>> previous = LoadFinishedRuns(runs_file, *study);
  const std::string traces_file = (dir / kRobustnessTracesFile).string();
  std::string why;
  if (std::filesystem::exists(traces_file) && LoadEnvelopeTraces(traces_file, study, &why) == 0 &&
      !why.empty()) {
    std::fprintf(stderr, "warning: %s not used (%s): its runs are simulated again\n",
                 traces_file.c_str(), why.c_str());
  }
  return previous;
}

void PrintStart(const RobustnessOptions& o, const RobustnessStudyOptions& options,
                const RobustnessStudy& study, const std::vector<std::vector<RunResult>>& previous) {
  std::printf("robustness: %s, %zu controllers x %d runs (%s, perturbation: %s), %d threads\n",
              o.scenario.c_str(), study.controllers.size(), options.runs,
              std::string(SamplingMethodName(options.sampling)).c_str(),
              PerturbationSummary(options.spec).c_str(), options.threads);
  std::fflush(stdout);
  if (!o.resume) return;
  const RunSelection selection = SelectRunsToSimulate(previous, study.samples.size(),
                                                      options.envelope_runs, study.envelope_traces);
  std::printf(
      "resuming: %zu of %zu runs finished before; simulating %zu (%zu of them again, "
      "for the error envelope)\n",
      selection.finished_before, study.samples.size(), selection.runs.size(), selection.again);
  std::fflush(stdout);
}

// The figures' data: per controller its completed runs' ITAE sums, its envelope and the trace
// of its worst run.
RobustnessFigureData FigureData(const RobustnessStudy& study) {
  RobustnessFigureData data{study.scenario.name, study.samples.size(), study.partial, {}};
  for (std::size_t c = 0; c < study.controllers.size(); ++c) {
    RobustnessFigureController f;
    f.name = study.controllers[c].name;
    for (const RunResult& r : study.results[c]) {
      if (r.status == RunStatus::kCompleted) f.itae.push_back(r.metrics.sum.itae);
    }
    if (c < study.envelopes.size()) {
      const PercentileEnvelope& e = study.envelopes[c];
      f.envelope_time = e.time;
      f.envelope_p5 = e.p5;
      f.envelope_p50 = e.p50;
      f.envelope_p95 = e.p95;
      f.envelope_traces = e.traces;
    }
    if (c < study.worst_traces.size() && !study.analysis[c].worst.empty()) {
      const ErrorNormTrace& t = study.worst_traces[c];
      f.worst_index = study.samples[study.analysis[c].worst.front().position].index;
      f.worst_time = t.time();
      f.worst_end_effector = t.end_effector();
      f.worst_platform = t.platform();
    }
    data.controllers.push_back(std::move(f));
  }
  return data;
}

// runs.json, report.json, the figures (unless `figures` is false) and report.md.
RobustnessFigures WriteReport(const RobustnessStudy& study, bool figures, bool runs_saved) {
  WriteRobustnessJsonFiles(study, runs_saved);
  RobustnessFigures drawn;
  if (figures) {
    drawn = DrawRobustnessFigures(FigureData(study), study.out_dir);
  } else {
    drawn.error = "--no-figures";
  }
  WriteRobustnessMarkdown(study, RobustnessFiguresMarkdown(drawn));
  return drawn;
}

void PrintEnd(const RobustnessOptions& o, const RobustnessStudyOptions& options,
              const RobustnessStudy& study, const RobustnessRunSummary& run,
              const RobustnessFigures& figures) {
  std::printf("%s", RobustnessSummaryText(study).c_str());
  const double wall = run.wall_seconds, simulated = static_cast<double>(run.simulated);
  std::printf(
      "%ld of %ld runs finished; %ld simulated in %.2f s wall: %.1f runs/s on %d threads (%.1f ms "
      "per run-thread)\n",
      run.finished, run.total, run.simulated, wall, wall > 0 ? simulated / wall : 0.0,
      options.threads, run.simulated > 0 ? 1000.0 * wall * options.threads / simulated : 0.0);
  if (study.partial) {
    std::printf(
        "interrupted: partial report of the finished runs; continue with the same "
        "command and --resume\n");
  }
  const std::filesystem::path out(o.out);
  std::printf("wrote %s, %s, %s\n", (out / "report.json").c_str(), (out / "runs.json").c_str(),
              (out / "report.md").c_str());
  if (!figures.error.empty() && !o.no_figures) {
    std::fprintf(stderr, "warning: figures not drawn: %s\n", figures.error.c_str());
  } else if (!o.no_figures) {
    std::printf("figures: %s/figures/ (PNG and SVG)\n", o.out.c_str());
  }
}

}  // namespace

int RunRobustness(const RobustnessOptions& o) {
  // Everything is checked before any work.
  RequireNonEmptyPath(o.out, "--out");
  RobustnessStudyOptions options;
  RobustnessStudy study = PlanStudy(o, &options);
  const std::vector<std::vector<RunResult>> previous = LoadResumeState(o, &study);
  PrepareOutputDirectory(o.out);
  MarkOutputIncomplete(o.out, "adrc robustness");

  // Ctrl-C from here on: running simulations stop at their next control step, the rest are
  // not started, and the report covers the finished runs.
  const volatile bool* stop = InstallInterruptHandler();
  PrintStart(o, options, study, previous);
  ProgressLine progress(!o.quiet);
  RobustnessStudyHooks hooks;
  hooks.stop = stop;
  hooks.evaluator = ProcessRunEvaluator();
  hooks.progress = [&](const BatchProgress& p) { progress.Update(p); };
  // Every run finished: save them first, so that a signal during the analysis (which does not
  // poll `stop`) can end the process at once and lose nothing.
  bool runs_saved = false;
  hooks.runs_finished = [&o, &runs_saved](const RobustnessStudy& finished) {
    WriteRobustnessResumeFiles(finished);
    runs_saved = true;
    if (!o.quiet) {
      std::printf("every run finished (saved in %s); analysing: %d bootstrap resamples\n",
                  (std::filesystem::path(o.out) / "runs.json").string().c_str(), o.bootstrap);
      std::fflush(stdout);
    }
    EndAtOnceOnSignal(
        "\nadrc robustness: stopped during the analysis; runs.json holds every run, and "
        "--resume writes the report without simulating them\n");
  };
  const RobustnessRunSummary run = RunRobustnessStudy(options, previous, hooks, &study);
  progress.Finish();
  for (const std::size_t c : run.not_reproduced) {
    std::fprintf(stderr,
                 "warning: run %zu of %s did not reproduce its result when simulated "
                 "again (non-deterministic build?)\n",
                 study.analysis[c].worst.front().position, study.controllers[c].name.c_str());
  }
  const RobustnessFigures figures = WriteReport(study, !o.no_figures, runs_saved);
  MarkOutputComplete(o.out);
  PrintEnd(o, options, study, run, figures);
  if (run.interrupted) return InterruptExitCode();
  return run.diverged + run.failed > 0 ? 3 : 0;
}

}  // namespace adrc::cli
