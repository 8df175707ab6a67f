#include "src/cli/tune_command.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "optim/tuner/gain_tuner.h"
#include "src/cli/cli_common.h"
#include "src/cli/interrupt.h"
#include "src/common/atomic_file.h"
#include "src/common/input_error.h"
#include "src/io/gain_set_json.h"
#include "src/io/identification_json.h"
#include "src/io/json_reader.h"
#include "src/io/perturbation_json.h"
#include "src/io/run_result_json.h"
#include "src/io/scenario_json.h"
#include "src/io/search_space_json.h"
#include "src/plot/gnuplot_figures.h"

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
  cmd->add_option("--peak-torque", o->peak_torque,
                  "Soft limit on the peak torque [N·m] (penalty beyond it)");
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

// Everything that defines a job, resolved (so --resume needs no other file).
struct TuneJob {
  nlohmann::json scenario_json;  // ScenarioToJson of the base scenario (controller = start gains)
  std::string scenario_file;
  nlohmann::json space_json;
  std::string space_file;
  std::string gains_file;
  TunerOptions tuner;
  ObjectiveOptions objective;
  PerturbationSpec perturbation;
  int train_seeds = 8;
  int validate_seeds = 16;
  std::uint64_t seed = 1;
};

constexpr std::uint64_t kValidationSeedOffset = 1000000;  // validation seeds: seed + 1e6 + i

nlohmann::json JobToJson(const TuneJob& j) {
  return {{"schema", "adrc.tune-job/1"},
          {"scenario_file", j.scenario_file},
          {"scenario", j.scenario_json},
          {"space_file", j.space_file},
          {"space", j.space_json},
          {"gains_file", j.gains_file},
          {"global_algorithm", j.tuner.global_algorithm},
          {"local_algorithm", j.tuner.local_algorithm},
          {"budget", j.tuner.budget},
          {"global_fraction", j.tuner.global_fraction},
          {"time_limit", j.tuner.time_limit},
          {"nlopt_seed", j.tuner.seed},
          {"objective", ObjectiveKindString(j.objective)},
          {"weights", {j.objective.weight_end_effector, j.objective.weight_platform}},
          {"diverged_penalty", j.objective.diverged_penalty},
          {"peak_torque_limit", std::isfinite(j.objective.peak_torque_limit)
                                    ? nlohmann::json(j.objective.peak_torque_limit)
                                    : nlohmann::json(nullptr)},
          {"perturbation",
           j.perturbation.empty() ? std::string("none") : PerturbationSpecToText(j.perturbation)},
          {"sampling", "lhs"},
          {"train_seeds", j.train_seeds},
          {"validate_seeds", j.validate_seeds},
          {"seed", j.seed},
          {"validation_seed", j.seed + kValidationSeedOffset}};
}

TuneJob JobFromJson(const nlohmann::json& j, const std::string& source) {
  TuneJob job;
  try {
    if (j.at("schema") != "adrc.tune-job/1") throw InputError(source + ": not a tune job file");
    job.scenario_file = j.at("scenario_file");
    job.scenario_json = j.at("scenario");
    job.space_file = j.at("space_file");
    job.space_json = j.at("space");
    job.gains_file = j.at("gains_file");
    job.tuner.global_algorithm = j.at("global_algorithm");
    job.tuner.local_algorithm = j.at("local_algorithm");
    job.tuner.budget = j.at("budget");
    job.tuner.global_fraction = j.at("global_fraction");
    job.tuner.time_limit = j.at("time_limit");
    job.tuner.seed = j.at("nlopt_seed");
    if (const std::string e = ParseObjectiveKind(j.at("objective"), &job.objective); !e.empty())
      throw InputError(source + ": " + e);
    job.objective.weight_end_effector = j.at("weights").at(0);
    job.objective.weight_platform = j.at("weights").at(1);
    job.objective.diverged_penalty = j.at("diverged_penalty");
    if (!j.at("peak_torque_limit").is_null())
      job.objective.peak_torque_limit = j.at("peak_torque_limit");
    const std::string p = j.at("perturbation");
    if (p != "none") job.perturbation = ParsePerturbationText(p, source + ": perturbation");
    job.train_seeds = j.at("train_seeds");
    job.validate_seeds = j.at("validate_seeds");
    job.seed = j.at("seed");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source + ": not a valid tune job file (" + e.what() + ")");
  }
  return job;
}

nlohmann::json RecordToJson(const TuningRecord& r) {
  return {{"stage", r.stage},
          {"x", r.x},
          {"objective", r.objective},
          {"diverged", r.diverged},
          {"wall_time", r.wall_time}};
}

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

}  // namespace

int RunTune(const TuneOptions& o) {
  TuneJob job;
  std::filesystem::path out(o.resume ? *o.resume : o.out);
  std::vector<TuningRecord> replay;
  if (o.resume) {
    // The job is DIR/job.json; options that would change it are refused, not ignored.
    for (const std::string& name : o.given) {
      if (name == "--resume" || name == "--threads" || name == "--checkpoint-every") continue;
      throw InputError("--resume continues the job as " + (out / "job.json").string() +
                       " defines it; drop " + (name.rfind("-", 0) == 0 ? name : "SCENARIO") +
                       " (only --threads and --checkpoint-every may be given; for another job, "
                       "start a new one with --out)");
    }
    const std::string job_path = (out / "job.json").string();
    job = JobFromJson(ParseJsonStrict(ReadTextFile(job_path, "tune job file"), job_path), job_path);
    const std::string ck_path = (out / "checkpoint.json").string();
    if (std::filesystem::exists(ck_path)) {
      const nlohmann::json ck = ParseJsonStrict(ReadTextFile(ck_path, "checkpoint"), ck_path);
      if (ck.value("job", nlohmann::json()) != JobToJson(job)) {
        throw InputError(ck_path + ": the checkpoint belongs to another job than " + job_path);
      }
      for (const auto& r : ck.at("history")) {
        TuningRecord rec;
        rec.stage = r.at("stage");
        rec.x = r.at("x").get<std::vector<double>>();
        rec.objective = r.at("objective");
        rec.diverged = r.at("diverged");
        replay.push_back(rec);
      }
    }
  } else {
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
    Scenario scenario = LoadScenarioForRun(o.scenario, o.controller, o.gains);
    if (o.model) ApplyModelFile(*o.model, &scenario);
    job.scenario_file = o.scenario;
    job.scenario_json = ScenarioToJson(scenario);
    job.gains_file = o.gains.value_or("");
    job.space_file = o.space.value_or(DefaultSearchSpacePath(kind));
    const SearchSpace space = LoadSearchSpaceFile(job.space_file);
    if (space.controller != kind) {
      throw InputError(
          job.space_file + ": $.controller = \"" + std::string(ControllerName(space.controller)) +
          "\": this search space is for another controller than --controller " + *o.controller);
    }
    if (const std::string e = ValidateSearchSpaceStart(space, scenario.controller); !e.empty()) {
      throw InputError(job.space_file + ": $." + e);
    }
    job.space_json = SearchSpaceToJson(space);
    const auto comma = o.algorithm.find(',');
    job.tuner.global_algorithm = o.algorithm.substr(0, comma);
    job.tuner.local_algorithm = comma == std::string::npos ? "none" : o.algorithm.substr(comma + 1);
    job.tuner.budget = o.budget;
    job.tuner.time_limit = o.time_limit;
    job.tuner.seed = o.seed;
    if (const std::string e = ValidateTunerOptions(job.tuner); !e.empty()) throw InputError(e);
    if (const std::string e = ParseObjectiveKind(o.objective, &job.objective); !e.empty())
      throw InputError(e);
    std::tie(job.objective.weight_end_effector, job.objective.weight_platform) =
        ParseWeights(o.weights);
    if (o.peak_torque) job.objective.peak_torque_limit = *o.peak_torque;
    if (const std::string e = ValidateObjectiveOptions(job.objective); !e.empty())
      throw InputError(e);
    if (o.perturb != "none") job.perturbation = ParsePerturbationText(o.perturb);
    if (const std::string e = ValidatePerturbationForScenario(job.perturbation, scenario);
        !e.empty())
      throw InputError("--perturb: " + e);
    if (o.train_seeds < 1 || o.train_seeds > 100000)
      throw InputError("--train-seeds = " + std::to_string(o.train_seeds) +
                       ": must be in [1, 100000]");
    if (o.validate_seeds < 1 || o.validate_seeds > 100000)
      throw InputError("--validate-seeds = " + std::to_string(o.validate_seeds) +
                       ": must be in [1, 100000]");
    job.train_seeds = o.train_seeds;
    job.validate_seeds = o.validate_seeds;
    job.seed = o.seed;
  }
  if (o.threads < 0)
    throw InputError("--threads = " + std::to_string(o.threads) +
                     ": must be >= 1 (or 0 = all cores)");
  if (o.checkpoint_every < 1)
    throw InputError("--checkpoint-every = " + std::to_string(o.checkpoint_every) +
                     ": must be >= 1");

  const Scenario base = ScenarioFromJson(job.scenario_json, "", job.scenario_file);
  const SearchSpace space = SearchSpaceFromJson(job.space_json, job.space_file);
  const nlohmann::json job_json = JobToJson(job);
  if (!o.resume) WriteFileAtomically(out / "job.json", DumpJson(job_json));

  BatchRunner runner(o.threads);
  const auto train_runs = SamplePerturbations(job.perturbation, base.plant, job.train_seeds,
                                              job.seed, SamplingMethod::kLhs);
  const auto validation_runs =
      SamplePerturbations(job.perturbation, base.plant, job.validate_seeds,
                          job.seed + kValidationSeedOffset, SamplingMethod::kLhs);
  const TuningObjective train(base, space, train_runs, job.objective, runner);
  const TuningObjective validation(base, space, validation_runs, job.objective, runner);

  const volatile bool* stop = InstallInterruptHandler();
  GainTuner tuner(train, job.tuner);
  tuner.SetStopFlag(stop);
  tuner.SetReplayHistory(replay);
  const bool tty = isatty(2) != 0;
  const auto t0 = std::chrono::steady_clock::now();
  double last_print = -1e9;
  double best = std::numeric_limits<double>::infinity(), first = 0.0;
  auto write_checkpoint = [&](const std::vector<TuningRecord>& history) {
    nlohmann::json h = nlohmann::json::array();
    for (const TuningRecord& r : history) h.push_back(RecordToJson(r));
    WriteFileAtomically(
        out / "checkpoint.json",
        DumpJson({{"schema", "adrc.tune-checkpoint/1"}, {"job", job_json}, {"history", h}}));
  };
  int new_evals = 0;
  tuner.SetObserver([&](const TuningRecord& /*latest*/, const std::vector<TuningRecord>& history) {
    first = history.front().objective;  // also after a resume, whose replay is not observed
    for (const TuningRecord& h : history) best = std::min(best, h.objective);
    ++new_evals;
    if (static_cast<int>(history.size()) % o.checkpoint_every == 0) write_checkpoint(history);
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (el - last_print < (tty ? 0.2 : 10.0) &&
        static_cast<int>(history.size()) != job.tuner.budget)
      return;
    last_print = el;
    const double rate = new_evals / std::max(el, 1e-9);
    const int left = job.tuner.budget - static_cast<int>(history.size());
    std::fprintf(stderr, "%stune: eval %zu/%d  best %.6g (%+.1f%% vs start)  %.1f eval/s  ETA %s%s",
                 tty ? "\r" : "", history.size(), job.tuner.budget, best,
                 first != 0 ? 100.0 * (best - first) / first : 0.0, rate,
                 FormatDuration(left / std::max(rate, 1e-9)).c_str(), tty ? "   " : "\n");
    std::fflush(stderr);
  });
  const ControllerConfig& start_config = base.controller;
  const std::vector<double> x0 = space.StartPoint(start_config);
  std::fprintf(
      stderr, "tune: %s on %s, %d dimensions, %d training runs (%s), budget %d, %s%s%s\n",
      std::string(ControllerName(space.controller)).c_str(), base.name.c_str(), space.size(),
      job.train_seeds,
      job.perturbation.empty() ? "nominal plant" : PerturbationSpecToText(job.perturbation).c_str(),
      job.tuner.budget, job.tuner.global_algorithm.c_str(),
      job.tuner.local_algorithm == "none" ? "" : " then ",
      job.tuner.local_algorithm == "none" ? "" : job.tuner.local_algorithm.c_str());
  if (!replay.empty())
    std::fprintf(stderr, "tune: resuming, replaying %zu evaluations\n", replay.size());
  const TuningSummary summary = tuner.Run(x0);
  if (tty) std::fprintf(stderr, "\n");
  write_checkpoint(tuner.history());
  const bool interrupted = summary.termination == TuningTermination::kInterrupted;

  // Held-out validation of the start and the best gains (skipped when interrupted).
  const ControllerConfig best_config = space.Apply(start_config, summary.best_x);
  TuningObjective::Evaluation val_start, val_best;
  if (!interrupted) {
    val_start = validation.EvaluateConfig(space.Apply(start_config, x0));
    val_best = validation.EvaluateConfig(best_config);
  }

  // history.csv: every evaluation with its gains.
  {
    std::ostringstream csv;
    csv << "evaluation,stage,objective,best_so_far,diverged_runs,wall_time";
    for (const SearchDimension& d : space.dimensions) csv << "," << d.Label();
    csv << "\n";
    double b = std::numeric_limits<double>::infinity();
    csv.precision(17);
    for (std::size_t i = 0; i < tuner.history().size(); ++i) {
      const TuningRecord& r = tuner.history()[i];
      b = std::min(b, r.objective);
      csv << i << "," << r.stage << "," << r.objective << "," << b << "," << r.diverged << ","
          << r.wall_time;
      for (int d = 0; d < space.size(); ++d)
        csv << "," << space.ToValue(d, r.x[static_cast<std::size_t>(d)]);
      csv << "\n";
    }
    WriteFileAtomically(out / "history.csv", csv.str());
  }
  nlohmann::json summary_json = {{"schema", "adrc.tune-summary/1"},
                                 {"termination", TuningTerminationName(summary.termination)},
                                 {"message", summary.message},
                                 {"evaluations", summary.evaluations},
                                 {"replayed_evaluations", summary.replayed_evaluations},
                                 {"wall_time", summary.wall_time},
                                 {"training",
                                  {{"runs", job.train_seeds},
                                   {"initial_objective", summary.initial_objective},
                                   {"final_objective", summary.final_objective}}},
                                 {"program", ProgramInfoJson()}};
  if (!interrupted) {
    summary_json["validation"] = {{"runs", job.validate_seeds},
                                  {"seeds_from", job.seed + kValidationSeedOffset},
                                  {"initial_objective", val_start.objective},
                                  {"final_objective", val_best.objective},
                                  {"initial_diverged", val_start.diverged},
                                  {"final_diverged", val_best.diverged},
                                  {"initial_itae", val_start.itae},
                                  {"final_itae", val_best.itae},
                                  {"initial_peak_torque", val_start.peak_torque},
                                  {"final_peak_torque", val_best.peak_torque},
                                  {"improvement", 1.0 - val_best.objective / val_start.objective}};
  }
  WriteFileAtomically(out / "summary.json", DumpJson(summary_json));

  GainSet gains;
  gains.controller = best_config;
  gains.provenance = {{"tool", "adrc tune"},
                      {"program", ProgramInfoJson()},
                      {"job", job_json},
                      {"scenario_hash", ScenarioHash(base)},
                      {"summary", summary_json}};
  gains.provenance["job"].erase("scenario");  // the hash identifies it; keep the file small
  // The nominal model the gains were tuned with (an adrc.model/1 object): adrc export puts it
  // into the deployment files unless told otherwise.
  gains.provenance["nominal_model"] = {
      {"schema", kModelSchema},
      {"description",
       "the nominal model " + std::string(ControllerName(space.controller)) + " was tuned with: " +
           (o.model ? "model file " + *o.model : "nominal_model of " + job.scenario_file)},
      {"model", ModelParamsToJson(base.nominal)}};
  WriteFileAtomically(out / "gains.json", DumpJson(GainSetToJson(gains)));

  try {
    std::filesystem::create_directories(out / "figures");
    PlotLines(
        {{"best objective so far", (out / "history.csv").string(), "evaluation", "best_so_far", 1.0,
          1.0, "lines"},
         {"objective of each evaluation", (out / "history.csv").string(), "evaluation", "objective",
          1.0, 1.0, "points pt 7 ps 0.3"}},
        {"Convergence: " + std::string(ControllerName(space.controller)) + " on " + base.name,
         "evaluation", "training objective (" + ObjectiveKindString(job.objective) + ") [m·s²]",
         1000, 600, 100000, "below", true, "set logscale y"},
        (out / "figures" / "convergence").string());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "warning: convergence figure not drawn: %s\n", e.what());
  }

  std::printf("%s: %s after %d evaluations (%s)\n",
              std::string(ControllerName(space.controller)).c_str(),
              std::string(TuningTerminationName(summary.termination)).c_str(), summary.evaluations,
              FormatDuration(summary.wall_time).c_str());
  std::printf("  %s\n", summary.message.c_str());
  std::printf("  training objective   %.6g -> %.6g (%+.1f%%)\n", summary.initial_objective,
              summary.final_objective,
              100.0 * (summary.final_objective / summary.initial_objective - 1.0));
  if (!interrupted) {
    std::printf("  validation objective %.6g -> %.6g (%+.1f%%) on %d held-out runs\n",
                val_start.objective, val_best.objective,
                100.0 * (val_best.objective / val_start.objective - 1.0), job.validate_seeds);
    if (val_best.itae != val_best.objective || val_start.itae != val_start.objective) {
      std::printf(
          "  validation ITAE      %.6g -> %.6g (%+.1f%%) without the constraint penalties\n",
          val_start.itae, val_best.itae, 100.0 * (val_best.itae / val_start.itae - 1.0));
    }
    std::printf("  validation peak torque %.4g -> %.4g N·m (largest over the held-out runs)\n",
                val_start.peak_torque, val_best.peak_torque);
  } else {
    std::printf("  interrupted: best-so-far gains written; continue with: adrc tune --resume %s\n",
                out.c_str());
  }
  if (summary.final_objective >= job.objective.diverged_penalty) {
    std::fprintf(stderr,
                 "warning: the best objective %.6g is a divergence penalty (diverged_penalty = "
                 "%g, docs/tuning.md): runs diverged for every gain set tried; check the "
                 "scenario (divergence_bound, initial state) and the search space\n",
                 summary.final_objective, job.objective.diverged_penalty);
  }
  std::printf("wrote %s, %s, %s, %s\n", (out / "gains.json").c_str(),
              (out / "summary.json").c_str(), (out / "history.csv").c_str(),
              (out / "figures" / "convergence.png").c_str());
  return interrupted ? 130 : 0;
}

}  // namespace adrc::cli
