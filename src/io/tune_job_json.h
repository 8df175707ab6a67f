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
// A checkpoint is only replayed for the job it names. Errors throw InputError naming the file.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "optim/tuner/tune_job.h"

namespace adrc {

inline constexpr const char* kTuneJobSchema = "adrc.tune-job/1";
inline constexpr const char* kTuneCheckpointSchema = "adrc.tune-checkpoint/1";

nlohmann::json TuneJobToJson(const TuneJob& job);
/// The job of a job.json object (its scenario and space read and validated like their files;
/// `model_file` stays empty). `source` names the file in messages.
TuneJob TuneJobFromJson(const nlohmann::json& json, const std::string& source);
TuneJob LoadTuneJobFile(const std::string& path);

/// checkpoint.json of a job (`job_json` = TuneJobToJson(job)) after `history`.
nlohmann::json TuneCheckpointToJson(const nlohmann::json& job_json,
                                    const std::vector<TuningRecord>& history);
/// The history of a checkpoint file; refused when it belongs to another job than `job_json`
/// (read from `job_path`).
std::vector<TuningRecord> LoadTuneCheckpointFile(const std::string& path,
                                                 const nlohmann::json& job_json,
                                                 const std::string& job_path);

}  // namespace adrc
