#pragma once
// The files of a resumable tune job (docs/tuning.md), in the job's output directory:
//
//   job.json         {"schema": "adrc.tune-job/1", "scenario_file", "scenario" (the whole
//                    resolved base scenario), "space_file", "space", "gains_file",
//                    "global_algorithm", "local_algorithm", "budget", "global_fraction",
//                    "time_limit", "nlopt_seed", "objective", "weights": [A, C],
//                    "diverged_penalty", "peak_torque_limit" (null: none), "perturbation"
//                    (text form, or "none"), "sampling": "lhs", "train_seeds",
//                    "validate_seeds", "seed", "validation_seed", "constraints" (only when
//                    given: their text forms, "peak_after_start<=8@max", …)}
//   checkpoint.json  {"schema": "adrc.tune-checkpoint/1", "job": <job.json's object>,
//                     "history": [{"stage", "x" (unit cube), "objective", "diverged",
//                                  "wall_time", "constraints" (with constraints: their
//                                  statistics, which a resume replays)}, …]}
// A checkpoint is only replayed for the job it names. Errors throw InputError naming the file
// and the JSON path.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "optim/tuner/tune_job.h"
#include "src/io/json/json_reader.h"

namespace adrc {

inline constexpr const char* kTuneJobSchema = "adrc.tune-job/1";
inline constexpr const char* kTuneCheckpointSchema = "adrc.tune-checkpoint/1";

nlohmann::json TuneJobToJson(const TuneJob& job);
/// The job of a job.json object, checked as the command line checks a new job: every member
/// present and of its type, no other member (but "pareto", pareto_outputs.h), its scenario and
/// space read and validated like their files, then TuneJob::Validate(), the command line's own
/// rules, with the message naming the JSON path instead of the option ("job.json: $.budget =
/// -5: must be >= 1"). `model_file` stays empty. `source` names the file in messages.
TuneJob TuneJobFromJson(const nlohmann::json& json, const std::string& source);
TuneJob LoadTuneJobFile(const std::string& path);

/// A message of the shared rules (TuneJob::Validate, ValidateParetoOptions), which name the
/// command-line option, for a job file: "<source>: " and the field's JSON path in its place.
std::string JobFileMessage(const std::string& message, const std::string& source);

/// A point of the search's unit cube: exactly `n` numbers in [0, 1] (InputError naming the path).
std::vector<double> UnitCubePointFromJson(const JsonNode& node, int n);

/// checkpoint.json of a job (`job_json` = TuneJobToJson(job)) after `history`.
nlohmann::json TuneCheckpointToJson(const nlohmann::json& job_json,
                                    const std::vector<TuningRecord>& history);
/// The history of a checkpoint file of `job` (read from `job_path`, valid): refused when it
/// belongs to another job, holds more evaluations than the budget, or a record is not of the
/// job (a stage other than start, global, local; x not job.space.size() numbers in [0, 1]; an
/// objective < 0; diverged not in [0, train_seeds]; not one statistic per constraint), naming
/// the file and the record's JSON path.
std::vector<TuningRecord> LoadTuneCheckpointFile(const std::string& path, const TuneJob& job,
                                                 const std::string& job_path);

}  // namespace adrc
