#pragma once
// The files of a Pareto sweep (`adrc tune --pareto METRIC --points N`, docs/tuning.md), in its
// directory DIR:
//
//   job.json                 the tune job (tune_job_json.h) with "pareto": {"metric", "points"}
//   pareto-checkpoint.json   {"schema": "adrc.pareto-checkpoint/1", "job": <job.json>,
//                             "finished": [<point>, …]}: the points done (not recomputed on
//                             --resume); the point under way checkpoints as a tune job in
//                             DIR/points/K/checkpoint.json
//   points/K/                that point's tune outputs: gains.json (adrc.gains/1, loadable by
//                            --gains), summary.json, history.csv, checkpoint.json
//   pareto.csv               point,epsilon,feasible,dominated,knee,objective,metric,
//                            validation_objective,validation_metric,evaluations,gains_file
//   pareto.json              {"schema": "adrc.pareto/1", "metric", "unit", "objective",
//                             "points": [<point> + "gains_file", "gains" (the gain set)], "knee"
//                             (its index or null)}
// where <point> = {"index", "epsilon" (null: unconstrained), "best_x" (unit cube), "training":
// {"objective", "metric"}, "validation": {"objective", "metric"}, "feasible", "evaluations",
// "lowest_metric", "archive": [{"x", "objective", "metric"}, …] (the point's non-dominated
// evaluations, for warm starts), "dominated", "knee"}. Errors throw InputError naming the file.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "optim/tuner/pareto_sweep.h"

namespace adrc {

inline constexpr const char* kParetoSchema = "adrc.pareto/1";
inline constexpr const char* kParetoCheckpointSchema = "adrc.pareto-checkpoint/1";

/// job.json's "pareto" object, and back (InputError naming `source` and the JSON path on a
/// missing or unknown member or one of another type; the caller applies ValidateParetoOptions).
nlohmann::json ParetoOptionsToJson(const ParetoOptions& options);
ParetoOptions ParetoOptionsFromJson(const nlohmann::json& json, const std::string& source);

nlohmann::json ParetoCheckpointToJson(const nlohmann::json& job_json,
                                      const std::vector<ParetoPoint>& finished);
/// The finished points of DIR/pareto-checkpoint.json of the sweep `options` of `job` (job.json's
/// object `job_json`); refused, naming the file and the JSON path, when it belongs to another
/// job, holds more than options.points points or a point that is not of the job (out of order,
/// a point of other dimensions or outside the unit cube, more evaluations than the budget, …).
std::vector<ParetoPoint> LoadParetoCheckpointFile(const std::string& path,
                                                  const nlohmann::json& job_json,
                                                  const TuneJob& job, const ParetoOptions& options);

/// "points/K" (relative to DIR).
std::string ParetoPointDir(int k);
std::string ParetoCsv(const std::vector<ParetoPoint>& points);
/// pareto.json; reads each point's gains.json from `dir`.
nlohmann::json ParetoJson(const std::filesystem::path& dir, const ParetoOptions& options,
                          const TuneJob& job, const ParetoResult& result);
/// Writes pareto.csv and pareto.json into `dir` (atomically).
void WriteParetoOutputs(const std::filesystem::path& dir, const ParetoOptions& options,
                        const TuneJob& job, const ParetoResult& result);

}  // namespace adrc
