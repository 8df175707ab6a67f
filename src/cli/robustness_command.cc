#include "src/cli/robustness_command.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "src/batch/batch_runner.h"
#include "src/batch/plant_perturbation.h"
#include "src/batch/robustness_analysis.h"
#include "src/cli/cli_common.h"
#include "src/cli/interrupt.h"
#include "src/common/input_error.h"
#include "src/io/gain_set_json.h"
#include "src/io/perturbation_json.h"
#include "src/io/robustness_report.h"
#include "src/io/run_result_json.h"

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

int RunRobustness(const RobustnessOptions& o) {
  // ---- Everything is checked before any work. ----
  if (o.runs && (*o.runs < 1 || *o.runs > kMaxRobustnessRuns)) {
    throw InputError("--runs = " + std::to_string(*o.runs) + ": must be in [1, " +
                     std::to_string(kMaxRobustnessRuns) + "]");
  }
  if (o.threads && *o.threads < 1) {
    throw InputError("--threads = " + std::to_string(*o.threads) + ": must be >= 1");
  }
  if (o.worst < 0) throw InputError("--worst = " + std::to_string(o.worst) + ": must be >= 0");
  if (o.envelope_runs < 0) {
    throw InputError("--envelope-runs = " + std::to_string(o.envelope_runs) + ": must be >= 0");
  }
  if (o.bootstrap < 100 || o.bootstrap > 1000000) {
    throw InputError("--bootstrap = " + std::to_string(o.bootstrap) +
                     ": must be in [100, 1000000]");
  }
  std::optional<SamplingMethod> sampling_option;
  if (o.sampling) {
    SamplingMethod m;
    if (!ParseSamplingMethod(*o.sampling, &m)) {
      throw InputError("--sampling = \"" + *o.sampling + "\": must be lhs or random");
    }
    sampling_option = m;
  }
  std::optional<PerturbationSpec> spec_option;
  if (o.perturb) {
    spec_option = *o.perturb == "none" ? PerturbationSpec{} : ParsePerturbationText(*o.perturb);
  }

  Scenario base = LoadScenarioForRun(o.scenario, std::nullopt);
  if (o.model) ApplyModelFile(*o.model, &base);
  const RobustnessSettings settings = LoadRobustnessSettings(o.scenario);

  std::string controller_list = o.controllers.value_or("");
  if (!o.controllers) {
    if (settings.controllers) {
      for (const std::string& n : *settings.controllers) {
        controller_list += (controller_list.empty() ? "" : ",") + n;
      }
    } else {
      controller_list = "all";
    }
  }
  const std::vector<ControllerKind> kinds = ParseControllerList(controller_list);
  std::vector<RobustnessController> controllers(kinds.size());
  for (std::size_t c = 0; c < kinds.size(); ++c) {
    controllers[c].name = std::string(ControllerName(kinds[c]));
    Scenario s = base;
    s.controller.kind = kinds[c];
    controllers[c].config = s.controller;
  }
  std::vector<bool> has_gains(kinds.size(), false);
  for (const std::string& file : o.gains) {
    const GainSet g = LoadGainSetFile(file);
    bool used = false;
    for (std::size_t c = 0; c < kinds.size(); ++c) {
      if (kinds[c] != g.controller.kind) continue;
      if (has_gains[c]) {
        throw InputError("--gains " + file + ": a second gain set for " + controllers[c].name);
      }
      Scenario check = base;
      ApplyGainSet(g, kinds[c], &check);  // validates against this scenario
      controllers[c].config = check.controller;
      controllers[c].gains_file = file;
      has_gains[c] = true;
      used = true;
    }
    if (!used) {
      throw InputError("--gains " + file + ": gain set for " +
                       std::string(ControllerName(g.controller.kind)) +
                       ", which is not among the controllers (" + controller_list + ")");
    }
  }
  std::size_t reference = 0;
  if (o.reference) {
    const ControllerKind ref = ParseControllerOrThrow(*o.reference, "--reference");
    const auto it = std::find(kinds.begin(), kinds.end(), ref);
    if (it == kinds.end()) {
      throw InputError("--reference " + *o.reference + ": not among the controllers (" +
                       controller_list + ")");
    }
    reference = static_cast<std::size_t>(it - kinds.begin());
  }

  const PerturbationSpec spec =
      spec_option ? *spec_option : settings.perturbation.value_or(PerturbationSpec{});
  if (const std::string err = ValidatePerturbationForScenario(spec, base); !err.empty()) {
    throw InputError(
        (spec_option ? std::string("--perturb: ") : o.scenario + ": $.robustness.perturbation.") +
        err);
  }
  const int n_runs = o.runs.value_or(settings.runs.value_or(100));
  const SamplingMethod sampling =
      sampling_option.value_or(settings.sampling.value_or(SamplingMethod::kLhs));
  const std::uint64_t base_seed = o.seed.value_or(settings.seed.value_or(base.seed));
  const int threads = ResolveThreadCount(o.threads.value_or(0));

  // ---- The batch. ----
  RobustnessBatch batch;
  batch.scenario_file = o.scenario;
  batch.model_file = o.model.value_or("");
  batch.scenario = base;
  batch.scenario.controller = controllers.front().config;
  batch.spec = spec;
  batch.sampling = sampling;
  batch.base_seed = base_seed;
  batch.controllers = controllers;
  batch.reference = reference;
  batch.bootstrap_resamples = o.bootstrap;
  batch.out_dir = o.out;
  batch.samples = SamplePerturbations(spec, base.plant, n_runs, base_seed, sampling);

  // --resume: the runs an earlier batch of this job finished are taken from its runs.json.
  std::vector<std::vector<RunResult>> previous;
  if (o.resume) {
    const std::string runs_file = (std::filesystem::path(o.out) / "runs.json").string();
    if (!std::filesystem::exists(runs_file)) {
      throw InputError("--resume: " + runs_file +
                       " does not exist (no batch to continue there; run without --resume)");
    }
    previous = LoadFinishedRuns(runs_file, batch);
  }
  {
    std::error_code ec;
    std::filesystem::create_directories(o.out, ec);
    if (ec || !std::filesystem::is_directory(o.out)) {
      throw InputError("--out " + o.out + ": cannot create the output directory" +
                       (ec ? ": " + ec.message() : std::string()));
    }
  }

  // Decimated error traces of the first M runs of every controller, for the envelope.
  const long steps = std::lround(base.simulation.duration / base.controller.sample_time);
  const int every = static_cast<int>(std::max<long>(10, (steps + 999) / 1000));
  const std::size_t n_env =
      std::min<std::size_t>(static_cast<std::size_t>(o.envelope_runs), batch.samples.size());
  std::vector<std::vector<ErrorNormTrace>> env_traces(controllers.size());
  for (auto& v : env_traces) {
    v.reserve(n_env);
    for (std::size_t i = 0; i < n_env; ++i) {
      v.emplace_back(every, static_cast<std::size_t>(steps / every + 2));
    }
  }
  std::vector<ControllerConfig> configs;
  for (const RobustnessController& c : controllers) configs.push_back(c.config);

  // Ctrl-C from here on: running simulations stop at their next control step, the rest are
  // not started, and the report covers the finished runs.
  const volatile bool* stop = InstallInterruptHandler();
  std::printf("robustness: %s, %zu controllers x %d runs (%s, perturbation: %s), %d threads\n",
              o.scenario.c_str(), controllers.size(), n_runs,
              std::string(SamplingMethodName(sampling)).c_str(),
              spec.empty() ? "none" : PerturbationSpecToText(spec).c_str(), threads);
  std::fflush(stdout);

  ProgressLine progress(!o.quiet);
  BatchOptions options;
  options.threads = threads;
  options.stop = stop;
  options.progress = [&](const BatchProgress& p) { progress.Update(p); };
  // The runs to simulate: all of them, or on --resume those not finished before plus the first
  // M (their traces make the envelope; a run is a pure function of its inputs, so simulating
  // them again reproduces their records).
  std::vector<std::size_t> to_run;
  for (std::size_t i = 0; i < batch.samples.size(); ++i) {
    bool needed = previous.empty() || i < n_env;
    for (std::size_t c = 0; c < previous.size() && !needed; ++c) {
      needed = !IsFinished(previous[c][i]);
    }
    if (needed) to_run.push_back(i);
  }
  if (o.resume) {
    std::size_t before = 0, again = 0;
    for (std::size_t i = 0; i < batch.samples.size(); ++i) {
      bool all = true;
      for (const auto& per : previous) all = all && IsFinished(per[i]);
      before += all;
      again += all && i < n_env;
    }
    std::printf(
        "resuming: %zu of %zu runs finished before; simulating %zu (%zu of them again, "
        "for the error envelope)\n",
        before, batch.samples.size(), to_run.size(), again);
    std::fflush(stdout);
  }
  std::vector<PerturbationSample> run_samples;
  run_samples.reserve(to_run.size());
  for (std::size_t i : to_run) run_samples.push_back(batch.samples[i]);
  options.trace = [&](std::size_t c, std::size_t j) -> TraceSink* {
    const std::size_t i = to_run[j];
    return i < n_env ? &env_traces[c][i] : nullptr;
  };
  const auto t0 = std::chrono::steady_clock::now();
  bool interrupted = false;
  long simulated = 0;
  {
    BatchRunner runner(threads);
    const auto fresh = runner.Run(base, configs, run_samples, options);
    interrupted = *stop;
    if (previous.empty()) {
      RunResult not_run;
      not_run.status = RunStatus::kInterrupted;
      batch.results.assign(controllers.size(),
                           std::vector<RunResult>(batch.samples.size(), not_run));
    } else {
      batch.results = previous;
    }
    for (std::size_t c = 0; c < controllers.size(); ++c) {
      for (std::size_t j = 0; j < to_run.size(); ++j) {
        const RunResult& r = fresh[c][j];
        if (IsFinished(r)) ++simulated;
        // A run finished before keeps its record unless it was simulated to the end again.
        if (IsFinished(r) || !IsFinished(batch.results[c][to_run[j]])) {
          batch.results[c][to_run[j]] = r;
        }
      }
    }
  }
  progress.Finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  long finished = 0, total = 0;
  for (const auto& per : batch.results) {
    for (const RunResult& r : per) {
      ++total;
      if (IsFinished(r)) ++finished;
    }
  }
  batch.partial = interrupted || finished < total;

  RobustnessAnalysisOptions analysis_options;
  analysis_options.reference = reference;
  analysis_options.worst_runs = o.worst;
  analysis_options.bootstrap_resamples = o.bootstrap;
  analysis_options.bootstrap_seed = base_seed;
  batch.analysis = AnalyzeRobustness(batch.results, batch.samples, spec, analysis_options);

  for (std::size_t c = 0; c < controllers.size(); ++c) {
    std::vector<const ErrorNormTrace*> complete;
    for (std::size_t i = 0; i < n_env; ++i) {
      if (batch.results[c][i].status == RunStatus::kCompleted)
        complete.push_back(&env_traces[c][i]);
    }
    batch.envelopes.push_back(EndEffectorEnvelope(complete));
  }
  env_traces.clear();

  // The worst run of each controller, simulated again with a trace (a run is a pure function
  // of its inputs, so this also checks that it reproduces its record).
  batch.worst_traces.reserve(controllers.size());
  for (std::size_t c = 0; c < controllers.size(); ++c) {
    batch.worst_traces.emplace_back(every, static_cast<std::size_t>(steps / every + 2));
    if (interrupted || batch.analysis[c].worst.empty()) continue;
    const std::size_t pos = batch.analysis[c].worst.front().position;
    Scenario s = ApplyPerturbation(base, batch.samples[pos]);
    s.controller = configs[c];
    auto controller = MakeController(s.controller, s.nominal);
    const RunResult again =
        RunClosedLoop(s, *controller, batch.samples[pos].seed, &batch.worst_traces[c]);
    if (RunRecordJson(again) != RunRecordJson(batch.results[c][pos])) {
      std::fprintf(stderr,
                   "warning: run %zu of %s did not reproduce its result when simulated "
                   "again (non-deterministic build?)\n",
                   pos, controllers[c].name.c_str());
    }
  }

  const RobustnessFigures figures = WriteRobustnessReport(batch, !o.no_figures);

  std::printf("%s", RobustnessSummaryText(batch).c_str());
  std::printf(
      "%ld of %ld runs finished; %ld simulated in %.2f s wall: %.1f runs/s on %d threads (%.1f ms "
      "per run-thread)\n",
      finished, total, simulated, wall, wall > 0 ? static_cast<double>(simulated) / wall : 0.0,
      threads, simulated > 0 ? 1000.0 * wall * threads / static_cast<double>(simulated) : 0.0);
  if (batch.partial) {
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
  long diverged = 0;
  for (const ControllerRobustness& a : batch.analysis) diverged += a.diverged;
  if (interrupted) return 130;
  return diverged > 0 ? 3 : 0;
}

}  // namespace adrc::cli
