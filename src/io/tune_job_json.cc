#include "src/io/tune_job_json.h"

#include <cmath>

#include "src/common/input_error.h"
#include "src/io/identified_distribution_json.h"
#include "src/io/json_reader.h"
#include "src/io/perturbation_json.h"
#include "src/io/scenario_json.h"
#include "src/io/search_space_json.h"

namespace adrc {

namespace {

nlohmann::json RecordToJson(const TuningRecord& r) {
  nlohmann::json j = {{"stage", r.stage},
                      {"x", r.x},
                      {"objective", r.objective},
                      {"diverged", r.diverged},
                      {"wall_time", r.wall_time}};
  if (!r.constraints.empty()) j["constraints"] = r.constraints;
  return j;
}

TuningRecord RecordFromJson(const nlohmann::json& r) {
  TuningRecord rec;
  rec.stage = r.at("stage");
  rec.x = r.at("x").get<std::vector<double>>();
  rec.objective = r.at("objective");
  rec.diverged = r.at("diverged");
  if (r.contains("constraints")) rec.constraints = r.at("constraints").get<std::vector<double>>();
  return rec;
}

// Everything of job.json but the scenario and the space (which have readers of their own).
void ReadJobSettings(const nlohmann::json& j, const std::string& source, TuneJob* job) {
  if (j.at("schema") != kTuneJobSchema) throw InputError(source + ": not a tune job file");
  job->scenario_file = j.at("scenario_file");
  static_cast<void>(j.at("scenario"));  // read by its own reader; here only checked, in order
  job->space_file = j.at("space_file");
  static_cast<void>(j.at("space"));
  job->gains_file = j.at("gains_file");
  job->tuner.global_algorithm = j.at("global_algorithm");
  job->tuner.local_algorithm = j.at("local_algorithm");
  job->tuner.budget = j.at("budget");
  job->tuner.global_fraction = j.at("global_fraction");
  job->tuner.time_limit = j.at("time_limit");
  job->tuner.seed = j.at("nlopt_seed");
  if (const std::string e = ParseObjectiveKind(j.at("objective"), &job->objective); !e.empty())
    throw InputError(source + ": " + e);
  job->objective.weight_end_effector = j.at("weights").at(0);
  job->objective.weight_platform = j.at("weights").at(1);
  job->objective.diverged_penalty = j.at("diverged_penalty");
  if (!j.at("peak_torque_limit").is_null())
    job->objective.peak_torque_limit = j.at("peak_torque_limit");
  for (const std::string text : j.value("constraints", nlohmann::json::array())) {
    DeploymentConstraint c;
    if (const std::string e = ParseDeploymentConstraint(text, &c); !e.empty())
      throw InputError(source + ": $.constraints: " + e);
    job->objective.constraints.push_back(c);
  }
  const std::string p = j.at("perturbation");
  if (p != "none") job->perturbation = ParsePerturbationText(p, source + ": perturbation");
  if (j.contains("perturb_from")) {  // (absent from older jobs and without --perturb-from)
    job->perturbation.identified = std::make_shared<const IdentifiedPlantDistribution>(
        IdentifiedDistributionFromJson(JsonNode(j.at("perturb_from"), "$.perturb_from", source)));
    if (const std::string e = ValidatePerturbationSpec(job->perturbation); !e.empty())
      throw InputError(source + ": $.perturbation: " + e);
  }
  job->train_seeds = j.at("train_seeds");
  job->validate_seeds = j.at("validate_seeds");
  job->seed = j.at("seed");
}

// Everything of job.json but the constraints and the identified distribution.
nlohmann::json JobSettingsJson(const TuneJob& j) {
  return {{"schema", kTuneJobSchema},
          {"scenario_file", j.scenario_file},
          {"scenario", ScenarioToJson(j.scenario)},
          {"space_file", j.space_file},
          {"space", SearchSpaceToJson(j.space)},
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
          {"validation_seed", j.validation_seed()}};
}

}  // namespace

nlohmann::json TuneJobToJson(const TuneJob& j) {
  nlohmann::json json = JobSettingsJson(j);
  // Only with constraints, so that the files of unconstrained jobs stay as they were.
  if (!j.objective.constraints.empty()) {
    nlohmann::json c = nlohmann::json::array();
    for (const DeploymentConstraint& k : j.objective.constraints)
      c.push_back(DeploymentConstraintString(k));
    json["constraints"] = c;
  }
  // The identification's distribution itself (not only its file name), so that --resume needs
  // nothing else; "perturbation" then holds the hardware and disturbance items only.
  if (const auto& d = j.perturbation.identified) {
    if (PerturbationSpecToText(j.perturbation).empty()) json["perturbation"] = "none";
    json["perturb_from"] = IdentifiedDistributionToJson(*d);
  }
  return json;
}

TuneJob TuneJobFromJson(const nlohmann::json& j, const std::string& source) {
  TuneJob job;
  try {
    ReadJobSettings(j, source, &job);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source + ": not a valid tune job file (" + e.what() + ")");
  }
  job.scenario = ScenarioFromJson(j.at("scenario"), "", job.scenario_file);
  job.space = SearchSpaceFromJson(j.at("space"), job.space_file);
  return job;
}

TuneJob LoadTuneJobFile(const std::string& path) {
  return TuneJobFromJson(ParseJsonStrict(ReadTextFile(path, "tune job file"), path), path);
}

nlohmann::json TuneCheckpointToJson(const nlohmann::json& job_json,
                                    const std::vector<TuningRecord>& history) {
  nlohmann::json h = nlohmann::json::array();
  for (const TuningRecord& r : history) h.push_back(RecordToJson(r));
  return {{"schema", kTuneCheckpointSchema}, {"job", job_json}, {"history", h}};
}

std::vector<TuningRecord> LoadTuneCheckpointFile(const std::string& path,
                                                 const nlohmann::json& job_json,
                                                 const std::string& job_path) {
  const nlohmann::json ck = ParseJsonStrict(ReadTextFile(path, "checkpoint"), path);
  if (ck.value("job", nlohmann::json()) != job_json) {
    throw InputError(path + ": the checkpoint belongs to another job than " + job_path);
  }
  std::vector<TuningRecord> history;
  for (const auto& r : ck.at("history")) history.push_back(RecordFromJson(r));
  return history;
}

}  // namespace adrc
