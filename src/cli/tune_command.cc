#include "src/cli/tune_command.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>

#include "optim/tuner/constraint_report.h"
#include "optim/tuner/tune_diagnostics.h"
#include "optim/tuner/tune_job.h"
#include "src/cli/cli_common.h"
#include "src/cli/interrupt.h"
#include "src/cli/perturb_from.h"
#include "src/cli/run_engine.h"
#include "src/cli/tune_pareto.h"
#include "src/common/atomic_file.h"
#include "src/common/input_error.h"
#include "src/common/number_format.h"
#include "src/common/output_marker.h"
#include "src/io/inputs/perturbation_json.h"
#include "src/io/inputs/search_space_json.h"
#include "src/io/inputs/tune_job_json.h"
#include "src/io/json/json_writing.h"
#include "src/io/reports/run_result_json.h"
#include "src/io/reports/tune_outputs.h"
#include "src/plot/tune_figures.h"

namespace adrc::cli {

void AddTuneCommand(CLI::App& app, TuneOptions* o) {
  CLI::App* cmd = app.add_subcommand(
      "tune", "Tune a controller's gains with NLopt on a robust ITAE objective (docs/tuning.md)");
  cmd->add_option("scenario", o->scenario, "Scenario JSON file");
  cmd->add_option("--controller", o->controller, "fuzzy-adrc, adrc, ladrc or ctc-pd");
  cmd->add_option("--space", o->space,
                  "Search-space file (adrc.space/1; default optim/spaces/<controller>.json)");
  cmd->add_option("--algorithm", o->algorithm,
                  "NLopt algorithms GLOBAL[,LOCAL] (e.g. GN_ISRES,LN_SBPLX; 'none' skips a stage)")
      ->capture_default_str();
  cmd->add_option("--budget", o->budget, "Objective evaluations in all")->capture_default_str();
  cmd->add_option("--time-limit", o->time_limit, "Wall-time limit [s] (0 = none)")
      ->capture_default_str();
  cmd->add_option("--train-seeds", o->train_seeds, "Training runs per evaluation")
      ->capture_default_str();
  cmd->add_option("--validate-seeds", o->validate_seeds, "Held-out validation runs")
      ->capture_default_str();
  cmd->add_option("--objective", o->objective, "mean | mean_std:K | cvar:ALPHA | worst")
      ->capture_default_str();
  cmd->add_option("--weights", o->weights, "Weights of the end-effector and platform ITAE, A,C")
      ->capture_default_str();
  cmd->add_option("--perturb", o->perturb,
                  "Plant perturbation of the runs (docs/robustness.md), or 'none'")
      ->capture_default_str();
  AddPerturbFromOption(cmd, &o->perturb_from);
  cmd->add_option("--peak-torque", o->peak_torque,
                  "Soft limit on the peak torque [N·m] (penalty beyond it)");
  cmd->add_option("--constraint", o->constraints,
                  "Deployment constraint METRIC<=LIMIT[@STAT] (repeatable; METRIC "
                  "peak_after_start, saturation, total_variation, rms_torque; STAT max or qQ)");
  cmd->add_option("--pareto", o->pareto,
                  "Pareto front of the objective against total_variation, rms_torque or "
                  "peak_after_start (docs/tuning.md)");
  cmd->add_option("--points", o->points, "Points of the --pareto front (default 5)");
  cmd->add_option("--pareto-start", o->pareto_start,
                  "Where the points after the first start: chain (from the points before, one "
                  "after another; default) or first (from point 0, all at once)");
  cmd->add_option("--seed", o->seed, "Seed of the training runs and of NLopt")
      ->capture_default_str()
      ->check(SeedValidator());
  cmd->add_option("--threads", o->threads, "Worker threads (0 = all cores)")->capture_default_str();
  cmd->add_option("--gains", o->gains, "Start from this gain set instead of the scenario's");
  AddModelOption(cmd, &o->model);
  cmd->add_option("--out", o->out, "Output directory")->capture_default_str();
  cmd->add_option("--resume", o->resume, "Continue the interrupted job in this directory");
  cmd->add_option("--checkpoint-every", o->checkpoint_every, "Checkpoint every N evaluations")
      ->capture_default_str();
  cmd->add_flag("--force", o->force, "Replace a tune job that already is in --out");
  cmd->final_callback([cmd, o]() {
    for (const CLI::Option* opt : cmd->get_options()) {
      if (opt->count() > 0) o->given.push_back(opt->get_name());
    }
  });
}

namespace {

std::string FormatDuration(double s) {
  char buf[32];
  if (s < 60) {
    std::snprintf(buf, sizeof buf, "%.0fs", s);
  } else if (s < 3600) {
    std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s / 60), static_cast<int>(s) % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s / 3600),
                  static_cast<int>(s / 60) % 60);
  }
  return buf;
}

std::pair<double, double> ParseWeights(const std::string& text) {
  double a = 0, c = 0;
  char comma = 0, extra = 0;
  std::istringstream is(text);
  if (!(is >> a >> comma >> c) || comma != ',' || (is >> extra)) {
    throw InputError("--weights = \"" + text +
                     "\": must be two numbers A,C (end effector, platform), e.g. 1,1");
  }
  return {a, c};
}

void ThrowIfError(const std::string& error) {
  if (!error.empty()) throw InputError(error);
}

bool Given(const TuneOptions& o, const std::string& name) {
  return std::find(o.given.begin(), o.given.end(), name) != o.given.end();
}

// --algorithm GLOBAL[,LOCAL] (with --constraint or --pareto and no --algorithm: the constrained
// default), --budget, --time-limit, --seed.
TunerOptions TunerFromOptions(const TuneOptions& o) {
  TunerOptions t;
  const bool constrained = !o.constraints.empty() || o.pareto.has_value();
  const std::string algorithm = constrained && !Given(o, "--algorithm")
                                    ? std::string(kConstrainedDefaultAlgorithms)
                                    : o.algorithm;
  const auto comma = algorithm.find(',');
  t.global_algorithm = algorithm.substr(0, comma);
  t.local_algorithm = comma == std::string::npos ? "none" : algorithm.substr(comma + 1);
  t.budget = o.budget;
  t.time_limit = o.time_limit;
  t.seed = o.seed;
  return t;
}

// --objective, --weights, --peak-torque, --constraint.
ObjectiveOptions ObjectiveFromOptions(const TuneOptions& o) {
  ObjectiveOptions objective;
  ThrowIfError(ParseObjectiveKind(o.objective, &objective));
  std::tie(objective.weight_end_effector, objective.weight_platform) = ParseWeights(o.weights);
  if (o.peak_torque) objective.peak_torque_limit = *o.peak_torque;
  for (const std::string& text : o.constraints) {
    DeploymentConstraint c;
    ThrowIfError(ParseDeploymentConstraint(text, &c));
    objective.constraints.push_back(c);
  }
  return objective;
}

// A new job from the command line, validated.
TuneJob NewJob(const TuneOptions& o, const std::filesystem::path& out) {
  if (o.scenario.empty()) throw InputError("tune: give a SCENARIO file (or --resume DIR)");
  if (!o.force && std::filesystem::exists(out / "job.json")) {
    throw InputError("--out " + o.out +
                     " already holds a tune job (job.json): continue it with "
                     "--resume " +
                     o.out + ", choose another --out, or pass --force to replace it");
  }
  if (!o.controller)
    throw InputError("tune: --controller is required (fuzzy-adrc, adrc, ladrc, ctc-pd)");
  const ControllerKind kind = ParseControllerOrThrow(*o.controller, "--controller");
  TuneJob job;
  job.scenario = LoadScenarioForRun(o.scenario, o.controller, o.gains);
  if (o.model) ApplyModelFile(*o.model, &job.scenario);
  job.scenario_file = o.scenario;
  job.gains_file = o.gains.value_or("");
  job.model_file = o.model.value_or("");
  // The default space is recorded by its name in the repository, not this machine's path.
  job.space_file = o.space.value_or(DefaultSearchSpaceName(kind));
  job.space = LoadSearchSpaceFile(o.space.value_or(DefaultSearchSpacePath(kind)));
  job.tuner = TunerFromOptions(o);
  job.objective = ObjectiveFromOptions(o);
  if (o.perturb != "none") job.perturbation = ParsePerturbationText(o.perturb);
  if (o.perturb_from) {
    const bool given = std::find(o.given.begin(), o.given.end(), "--perturb") != o.given.end();
    ApplyPerturbFrom(*o.perturb_from, given, o.perturb, &job.perturbation);
  }
  job.train_seeds = o.train_seeds;
  job.validate_seeds = o.validate_seeds;
  job.seed = o.seed;
  ThrowIfError(job.Validate());
  return job;
}

// The job of DIR/job.json and the history of DIR/checkpoint.json (if any) to replay.
TuneJob ResumedJob(const TuneOptions& o, const std::filesystem::path& out,
                   std::vector<TuningRecord>* replay) {
  // The job is DIR/job.json; options that would change it are refused, not ignored.
  for (const std::string& name : o.given) {
    if (name == "--resume" || name == "--threads" || name == "--checkpoint-every") continue;
    throw InputError("--resume continues the job as " + (out / "job.json").string() +
                     " defines it; drop " + (name.rfind("-", 0) == 0 ? name : "SCENARIO") +
                     " (only --threads and --checkpoint-every may be given; for another job, "
                     "start a new one with --out)");
  }
  const std::string job_path = (out / "job.json").string();
  TuneJob job = LoadTuneJobFile(job_path);  // checked by the rules of a new job
  const std::string ck_path = (out / "checkpoint.json").string();
  if (std::filesystem::exists(ck_path)) *replay = LoadTuneCheckpointFile(ck_path, job, job_path);
  return job;
}

// The progress line on stderr: rewritten in place on a terminal (5 a second), else a line
// every 10 s; always after the last evaluation of the budget. With constraints, "best" is the
// best feasible evaluation so far.
class ProgressLine {
 public:
  ProgressLine(int budget, std::vector<DeploymentConstraint> constraints)
      : budget_(budget),
        tty_(isatty(2) != 0),
        t0_(std::chrono::steady_clock::now()),
        constraints_(std::move(constraints)) {}

  void Update(const std::vector<TuningRecord>& history) {
    first_ = history.front().objective;  // also after a resume, whose replay is not observed
    for (const TuningRecord& h : history) {
      if (MeetsConstraints(constraints_, h.constraints)) best_ = std::min(best_, h.objective);
    }
    ++new_evals_;
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    const int n = static_cast<int>(history.size());
    if (el - last_print_ < (tty_ ? 0.2 : 10.0) && n != budget_) return;
    last_print_ = el;
    const double rate = new_evals_ / std::max(el, 1e-9);
    std::fprintf(stderr, "%stune: eval %d/%d  best %.6g (%+.1f%% vs start)  %.1f eval/s  ETA %s%s",
                 tty_ ? "\r" : "", n, budget_, best_,
                 first_ != 0 ? 100.0 * (best_ - first_) / first_ : 0.0, rate,
                 FormatDuration((budget_ - n) / std::max(rate, 1e-9)).c_str(), tty_ ? "   " : "\n");
    std::fflush(stderr);
  }
  /// Ends a line rewritten in place.
  void Finish() const {
    if (tty_) std::fprintf(stderr, "\n");
  }

 private:
  int budget_;
  bool tty_;
  std::chrono::steady_clock::time_point t0_;
  double last_print_ = -1e9;
  std::vector<DeploymentConstraint> constraints_;
  double best_ = std::numeric_limits<double>::infinity(), first_ = 0.0;
  int new_evals_ = 0;
};

void PrintStart(const TuneJob& job, std::size_t replayed) {
  const bool local = job.tuner.local_algorithm != "none";
  std::fprintf(
      stderr, "tune: %s on %s, %d dimensions, %d training runs (%s), budget %d, %s%s%s\n",
      std::string(ControllerName(job.space.controller)).c_str(), job.scenario.name.c_str(),
      job.space.size(), job.train_seeds,
      job.perturbation.empty() ? "nominal plant" : PerturbationSummary(job.perturbation).c_str(),
      job.tuner.budget, job.tuner.global_algorithm.c_str(), local ? " then " : "",
      local ? job.tuner.local_algorithm.c_str() : "");
  if (replayed > 0) std::fprintf(stderr, "tune: resuming, replaying %zu evaluations\n", replayed);
  if (auto w = IdealHardwareWarning(job.scenario.hardware)) {
    std::fprintf(stderr, "warning: %s\n", w->c_str());
  }
}

// The dimensions the best point left within 1 % of a bound (docs/tuning.md#diagnostics).
void PrintBoundContacts(const TuneJob& job, const TuningSummary& s) {
  const std::vector<BoundContact> at = DimensionsAtBounds(job.space, s.best_x);
  if (at.empty()) {
    std::printf("  no dimension ends within 1 %% of a bound\n");
    return;
  }
  std::printf(
      "  %zu of %d dimensions end within 1 %% of a bound (the optimum may lie beyond; "
      "docs/tuning.md#diagnostics):\n",
      at.size(), job.space.size());
  for (const BoundContact& b : at) {
    std::printf("    %s = %.6g at its %s bound %.6g\n", b.label.c_str(), b.value,
                b.upper ? "upper" : "lower", b.bound);
  }
}

// One deployment field per actuator, start -> best.
void PrintActuatorField(const char* label, const DeploymentMetrics& a, const DeploymentMetrics& b,
                        double ActuatorMetrics::*field, double scale) {
  std::printf("    %s:", label);
  for (std::size_t i = 0; i < a.actuator.size(); ++i) {
    std::printf("%s %s %.3g -> %.3g", i ? "," : "", kActuatorNames[i],
                scale * (a.actuator[i].*field), scale * (b.actuator[i].*field));
  }
  std::printf("\n");
}

void PrintValidationDeployment(const DeploymentMetrics& a, const DeploymentMetrics& b) {
  std::printf("  validation deployment (worst over the held-out runs), start -> best:\n");
  PrintActuatorField("peak after t_s [N·m]", a, b, &ActuatorMetrics::peak_applied_after_start, 1);
  PrintActuatorField("saturation [%]", a, b, &ActuatorMetrics::saturation_fraction, 100);
  PrintActuatorField("TV [N·m]", a, b, &ActuatorMetrics::total_variation, 1);
  std::printf("    heading excursion [rad]: %.3g -> %.3g\n", a.heading_excursion,
              b.heading_excursion);
}

void PrintValidation(const TuneValidation& v, int runs) {
  const TuningObjective::Evaluation &a = v.start, &b = v.best;
  std::printf("  validation objective %.6g -> %.6g (%+.1f%%) on %d held-out runs\n", a.objective,
              b.objective, 100.0 * (b.objective / a.objective - 1.0), runs);
  if (b.itae != b.objective || a.itae != a.objective) {
    std::printf("  validation ITAE      %.6g -> %.6g (%+.1f%%) without the constraint penalties\n",
                a.itae, b.itae, 100.0 * (b.itae / a.itae - 1.0));
  }
  std::printf("  validation peak torque %.4g -> %.4g N·m (largest over the held-out runs)\n",
              a.peak_torque, b.peak_torque);
  std::printf("  validation failed runs %d -> %d, diverged %d -> %d\n", a.failed, b.failed,
              a.diverged, b.diverged);
  PrintValidationDeployment(a.worst_deployment, b.worst_deployment);
}

// Per constraint: its value at the best point on training (active?) and on the held-out runs.
void PrintConstraints(const TuneJob& job, const TuneJobResult& r) {
  const std::vector<ConstraintReport> reports = ReportConstraints(job, r);
  if (reports.empty()) return;
  std::printf("  constraints at the best point (%s):\n",
              r.summary.feasible ? "feasible on training"
                                 : "NO evaluation met them all on training; this is the least "
                                   "infeasible one");
  for (const ConstraintReport& c : reports) {
    std::printf("    %-36s training %.4g (%+.1f%%%s)",
                DeploymentConstraintString(c.constraint).c_str(), c.training,
                100.0 * c.training_margin(),
                c.active() ? ", active" : (c.met_on_training() ? "" : ", VIOLATED"));
    if (c.validation) {
      std::printf("  validation %.4g (%+.1f%%, %s)", *c.validation,
                  100.0 * c.constraint.Normalized(*c.validation),
                  c.met_on_validation() ? "met" : "NOT met");
    }
    std::printf("\n");
  }
}

void PrintResult(const TuneJob& job, const TuneJobResult& r, const std::filesystem::path& out) {
  const TuningSummary& s = r.summary;
  std::printf("%s: %s after %d evaluations (%s)\n",
              std::string(ControllerName(job.space.controller)).c_str(),
              std::string(TuningTerminationName(s.termination)).c_str(), s.evaluations,
              FormatDuration(s.wall_time).c_str());
  std::printf("  %s\n", s.message.c_str());
  std::printf("  training objective   %.6g -> %.6g (%+.1f%%)\n", s.initial_objective,
              s.final_objective, 100.0 * (s.final_objective / s.initial_objective - 1.0));
  PrintConstraints(job, r);
  PrintBoundContacts(job, s);
  if (r.validation) {
    PrintValidation(*r.validation, job.validate_seeds);
  } else {
    std::printf("  interrupted: best-so-far gains written; continue with: adrc tune --resume %s\n",
                out.c_str());
  }
  if (s.final_objective >= job.objective.diverged_penalty) {
    std::fprintf(stderr,
                 "warning: the best objective %.6g is a divergence penalty (diverged_penalty = "
                 "%s, docs/tuning.md): runs diverged for every gain set tried; check the "
                 "scenario (divergence_bound, initial state) and the search space\n",
                 s.final_objective, FormatNumber(job.objective.diverged_penalty).c_str());
  }
  std::printf("wrote %s, %s, %s, %s\n", (out / "gains.json").c_str(),
              (out / "summary.json").c_str(), (out / "history.csv").c_str(),
              (out / "figures" / "convergence.png").c_str());
}

// Optional (gnuplot may be missing): says why the figure was not drawn.
void DrawConvergenceFigure(const std::filesystem::path& out, const TuneJob& job) {
  try {
    DrawTuneConvergence((out / "history.csv").string(), (out / "figures" / "convergence").string(),
                        TuneConvergenceTitle(job), TuneObjectiveLabel(job));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "warning: convergence figure not drawn: %s\n", e.what());
  }
}

}  // namespace

int RunTune(const TuneOptions& o) {
  RequireNonEmptyPath(o.resume ? *o.resume : o.out, o.resume ? "--resume" : "--out");
  const std::filesystem::path out(o.resume ? *o.resume : o.out);
  TuneRunOptions run;
  const TuneJob job = o.resume ? ResumedJob(o, out, &run.replay) : NewJob(o, out);
  const auto pareto = ParetoOptionsFor(o, out, job.tuner.budget);
  run.threads = o.threads;
  run.evaluator = ProcessRunEvaluator();
  run.checkpoint_every = o.checkpoint_every;
  ThrowIfError(run.Validate());
  PrepareOutputDirectory(out.string(), o.resume ? "--resume" : "--out");
  if (pareto) return RunParetoTune(o, job, *pareto, out);
  const nlohmann::json job_json = TuneJobToJson(job);
  MarkOutputIncomplete(out, "adrc tune");
  if (!o.resume) WriteFileAtomically(out / "job.json", DumpJson(job_json));

  run.stop = InstallInterruptHandler();
  run.checkpoint = [&](const std::vector<TuningRecord>& history) {
    WriteFileAtomically(out / "checkpoint.json", DumpJson(TuneCheckpointToJson(job_json, history)));
  };
  ProgressLine progress(job.tuner.budget, job.objective.constraints);
  run.progress = [&](const TuningRecord&, const std::vector<TuningRecord>& history) {
    progress.Update(history);
  };
  PrintStart(job, run.replay.size());
  const TuneJobResult result = RunTuneJob(job, run);
  progress.Finish();

  WriteTuneOutputs(out, job, result);
  DrawConvergenceFigure(out, job);
  MarkOutputComplete(out);
  PrintResult(job, result, out);
  return result.interrupted() ? InterruptExitCode() : 0;
}

}  // namespace adrc::cli
