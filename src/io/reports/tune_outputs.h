#pragma once
// The outputs of a tune job (docs/tuning.md, docs/output-format.md), in its directory:
//
//   history.csv    evaluation,stage,objective,best_so_far,diverged_runs,wall_time,
//                  [<metric>@<stat>…,]<gain>… (one row per evaluation, the constraint
//                  statistics when constrained, the gains as values, 17 significant digits)
//   summary.json   {"schema": "adrc.tune-summary/1", "termination", "message", "evaluations",
//                   "replayed_evaluations", "wall_time", "training": {runs, initial and final
//                   objective}, "validation": {…, failed runs, the deployment metrics'
//                   worst over the held-out runs} (absent when interrupted), "program",
//                   with constraints "training.feasible" and "constraints": [{"constraint",
//                   "metric", "statistic", "limit", "training", "training_margin",
//                   "met_on_training", "active", "validation", "validation_margin",
//                   "met_on_validation"}, …] (constraint_report.h)}
//   gains.json     the best gains as an adrc.gains/1 gain set; its provenance holds the job
//                  (without the scenario, which "scenario_hash" identifies), the summary and
//                  the nominal model the gains were tuned with ("nominal_model", adrc.model/1)
// and, drawn from history.csv by src/plot/tune_figures.h (called by the tune command):
//   figures/convergence.{png,svg,gp}   the training objective of each evaluation and the best
//                  so far (log scale)

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "optim/tuner/tune_job.h"
#include "src/io/inputs/gain_set_json.h"

namespace adrc {

std::string TuneHistoryCsv(const SearchSpace& space, const std::vector<TuningRecord>& history,
                           const std::vector<DeploymentConstraint>& constraints = {});
nlohmann::json TuneSummaryToJson(const TuneJob& job, const TuneJobResult& result);
/// The best gains with their provenance; `summary_json` = TuneSummaryToJson(job, result).
GainSet TunedGainSet(const TuneJob& job, const TuneJobResult& result,
                     const nlohmann::json& summary_json);

/// Writes history.csv, summary.json and gains.json (atomically, in that order) into `dir`.
/// Throws when a file cannot be written.
void WriteTuneOutputs(const std::filesystem::path& dir, const TuneJob& job,
                      const TuneJobResult& result);

/// The convergence figure's title ("Convergence: <controller> on <scenario>") and y label
/// ("training objective (<objective kind>) [m·s²]"), for src/plot/tune_figures.h.
std::string TuneConvergenceTitle(const TuneJob& job);
std::string TuneObjectiveLabel(const TuneJob& job);

}  // namespace adrc
