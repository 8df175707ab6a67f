#include "src/cli/compare_command.h"

#include <cstdio>
#include <filesystem>
#include <memory>

#include "src/batch/controller_comparison.h"
#include "src/cli/cli_common.h"
#include "src/cli/gain_files.h"
#include "src/cli/run_engine.h"
#include "src/common/atomic_file.h"
#include "src/common/input_error.h"
#include "src/common/output_marker.h"
#include "src/io/json/json_writing.h"
#include "src/io/reports/compare_json.h"
#include "src/io/reports/run_result_json.h"
#include "src/io/reports/trace_csv.h"
#include "src/model/task_space.h"
#include "src/plot/compare_figures.h"

namespace adrc::cli {

void AddCompareCommand(CLI::App& app, CompareOptions* o) {
  CLI::App* cmd = app.add_subcommand(
      "compare", "Run every controller on the same seeds and compare ITAE per channel");
  cmd->add_option("scenario", o->scenario, "Scenario JSON file")->required();
  cmd->add_option("--seeds", o->seeds, "Number of disturbance seeds per controller")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "First seed (default: the scenario's seed)")
      ->check(SeedValidator());
  cmd->add_option("--controllers", o->controllers,
                  "Comma-separated controllers, or 'all' (fuzzy-adrc,adrc,ladrc,ctc-pd)")
      ->capture_default_str();
  cmd->add_option("--gains", o->gains,
                  "Gain-set file for one of the controllers (repeatable); the others keep the "
                  "scenario's gains");
  AddModelOption(cmd, &o->model);
  cmd->add_option("--threads", o->threads, "Worker threads (0 = all cores)")->capture_default_str();
  cmd->add_option("--out", o->out, "Output directory")->capture_default_str();
  cmd->add_flag("--no-figures", o->no_figures, "Do not draw figures");
}

namespace {

// The controllers' configurations: the scenario's, with the kind replaced, or a gain set's.
// Fills job->controllers and job->gains_files. Throws InputError (LoadGainFiles).
std::vector<ControllerConfig> ResolveConfigs(const CompareOptions& o,
                                             const std::vector<ControllerKind>& kinds,
                                             ComparisonJob* job) {
  std::vector<ControllerConfig> configs;
  for (ControllerKind k : kinds) {
    configs.push_back(job->base.controller);
    configs.back().kind = k;
    job->controllers.emplace_back(ControllerName(k));
  }
  job->gains_files.assign(kinds.size(), "");
  const std::vector<std::optional<GainSet>> gain_sets =
      LoadGainFiles(o.gains, kinds, job->base, "--controllers " + o.controllers);
  for (std::size_t c = 0; c < kinds.size(); ++c) {
    if (!gain_sets[c]) continue;
    configs[c] = gain_sets[c]->controller;
    job->gains_files[c] = gain_sets[c]->source;
  }
  return configs;
}

void PrintTable(const ComparisonJob& job, const ControllerComparison& cmp, int seeds) {
  std::printf("%s: %zu controllers x %d seeds (%llu..%llu), %.2f s wall on %d threads\n",
              job.base.name.c_str(), job.controllers.size(), seeds,
              static_cast<unsigned long long>(cmp.seeds.front()),
              static_cast<unsigned long long>(cmp.seeds.back()), cmp.wall_seconds, cmp.threads);
  std::printf("ITAE [m·s²], mean ± std over seeds (* = lowest mean)\n");
  std::printf("%-11s", "controller");
  for (int ch = 0; ch < 5; ++ch) std::printf(" %21s", ch < 4 ? kChannelNames[ch] : "sum");
  std::printf("  diverged  failed\n");
  for (std::size_t c = 0; c < job.controllers.size(); ++c) {
    std::printf("%-11s", job.controllers[c].c_str());
    for (std::size_t ch = 0; ch < kComparisonChannels; ++ch) {
      const MeanStd& s = cmp.itae[c][ch];
      char cell[64];
      std::snprintf(cell, sizeof(cell), "%.4g ± %.2g%s", s.mean, s.std,
                    cmp.best[ch] == c ? " *" : "  ");
      std::printf(" %21s", cell);
    }
    const std::string diverged = std::to_string(cmp.diverged[c]) + "/" + std::to_string(seeds);
    std::printf("  %-8s  %d/%d\n", diverged.c_str(), cmp.failed[c], seeds);
  }
}

// "mean / worst" of one deployment field.
std::string MeanWorst(double mean, double worst, double scale = 1.0) {
  char cell[64];
  std::snprintf(cell, sizeof(cell), "%.3g / %.3g", scale * mean, scale * worst);
  return cell;
}

// Per controller and actuator what the drives had to deliver; the heading.
void PrintDeploymentTable(const ComparisonJob& job, const ControllerComparison& cmp) {
  std::printf("deployment, mean / worst over seeds (torques [N·m]; after t_s = %g s)\n",
              job.base.simulation.evaluation_start);
  std::printf("%-11s %-6s %15s %19s %19s %19s %19s\n", "controller", "torque", "sat [%]",
              "peak applied", "peak t >= t_s", "RMS", "TV");
  for (std::size_t c = 0; c < job.controllers.size(); ++c) {
    const DeploymentSummary& d = cmp.deployment[c];
    for (std::size_t i = 0; i < d.mean.actuator.size(); ++i) {
      const ActuatorMetrics &m = d.mean.actuator[i], &w = d.worst.actuator[i];
      std::printf("%-11s %-6s %15s %19s %19s %19s %19s\n", job.controllers[c].c_str(),
                  kActuatorNames[i],
                  MeanWorst(m.saturation_fraction, w.saturation_fraction, 100.0).c_str(),
                  MeanWorst(m.peak_applied, w.peak_applied).c_str(),
                  MeanWorst(m.peak_applied_after_start, w.peak_applied_after_start).c_str(),
                  MeanWorst(m.rms_applied, w.rms_applied).c_str(),
                  MeanWorst(m.total_variation, w.total_variation).c_str());
    }
    std::printf("%-11s heading excursion %s rad, peak heading rate %s rad/s\n",
                job.controllers[c].c_str(),
                MeanWorst(d.mean.heading_excursion, d.worst.heading_excursion).c_str(),
                MeanWorst(d.mean.peak_heading_rate, d.worst.peak_heading_rate).c_str());
  }
}

}  // namespace

int RunCompare(const CompareOptions& o) {
  RequireNonEmptyPath(o.out, "--out");
  ComparisonOptions options;
  options.seeds = o.seeds;
  options.threads = o.threads;
  options.evaluator = ProcessRunEvaluator();
  if (const std::string err = options.Validate(); !err.empty()) throw InputError("--" + err);
  ComparisonJob job;
  job.scenario_file = o.scenario;
  job.model_file = o.model;
  job.base = LoadScenarioForRun(o.scenario, std::nullopt);
  if (o.model) ApplyModelFile(*o.model, &job.base);
  const std::vector<ControllerKind> kinds = ParseControllerList(o.controllers);
  const std::vector<ControllerConfig> configs = ResolveConfigs(o, kinds, &job);
  options.first_seed = o.seed.value_or(job.base.seed);
  PrepareOutputDirectory(o.out);
  const std::filesystem::path out(o.out);
  MarkOutputIncomplete(out, "adrc compare");
  const std::filesystem::path data_dir = out / "figure-data";

  // The first seed's path and errors, every 20th control step, for the figures.
  std::vector<std::unique_ptr<AtomicFileWriter>> files;
  std::vector<std::unique_ptr<FigureDataWriter>> writers;
  std::vector<std::unique_ptr<DecimatedTrace>> traces;
  for (const std::string& name : job.controllers) {
    files.push_back(std::make_unique<AtomicFileWriter>(data_dir / (name + ".csv")));
    writers.push_back(std::make_unique<FigureDataWriter>(files.back()->stream()));
    traces.push_back(std::make_unique<DecimatedTrace>(writers.back().get(), 20));
    options.first_seed_traces.push_back(traces.back().get());
  }
  const ControllerComparison cmp = CompareControllers(job.base, configs, options);
  for (const auto& file : files) file->Commit();
  WriteFileAtomically(out / "compare.json", DumpJson(ComparisonJson(job, cmp)));

  PrintTable(job, cmp, o.seeds);
  PrintDeploymentTable(job, cmp);
  std::printf("wrote %s\n", (out / "compare.json").c_str());
  if (!o.no_figures) {
    const CompareFigureData figure_data{job.controllers, data_dir.string(), job.base.name,
                                        options.first_seed};
    const auto f = DrawCompareFigures(figure_data, (out / "figures").string());
    std::printf("figures: %s (and .svg)\n", PngPaths(f).c_str());
  }
  MarkOutputComplete(out);
  int not_completed = 0;
  for (std::size_t c = 0; c < cmp.diverged.size(); ++c)
    not_completed += cmp.diverged[c] + cmp.failed[c];
  return not_completed == 0 ? 0 : 3;
}

}  // namespace adrc::cli
