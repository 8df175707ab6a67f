#pragma once
// The outputs of a tune job (docs/tuning.md, docs/output-format.md), in its directory:
//
//   history.csv    evaluation,stage,objective,best_so_far,diverged_runs,wall_time,<gain>…
//                  (one row per evaluation, the gains as values, 17 significant digits)
//   summary.json   {"schema": "adrc.tune-summary/1", "termination", "message", "evaluations",
//                   "replayed_evaluations", "wall_time", "training": {runs, initial and final
//                   objective}, "validation": {…} (absent when interrupted), "program"}
//   gains.json     the best gains as an adrc.gains/1 gain set; its provenance holds the job
//                  (without the scenario, which "scenario_hash" identifies), the summary and
//                  the nominal model the gains were tuned with ("nominal_model", adrc.model/1)
//   figures/convergence.{png,svg,gp}   the training objective of each evaluation and the best
//                  so far (log scale), drawn by src/plot

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "optim/tuner/tune_job.h"
#include "src/io/gain_set_json.h"

namespace adrc {

std::string TuneHistoryCsv(const SearchSpace& space, const std::vector<TuningRecord>& history);
nlohmann::json TuneSummaryToJson(const TuneJob& job, const TuneJobResult& result);
/// The best gains with their provenance; `summary_json` = TuneSummaryToJson(job, result).
GainSet TunedGainSet(const TuneJob& job, const TuneJobResult& result,
                     const nlohmann::json& summary_json);

/// Writes history.csv, summary.json, gains.json (atomically, in that order) and the
/// convergence figure into `dir`. The figure is optional (gnuplot may be missing): returns why
/// it was not drawn, empty when it was. Throws for the other files.
std::string WriteTuneOutputs(const std::filesystem::path& dir, const TuneJob& job,
                             const TuneJobResult& result);

}  // namespace adrc
