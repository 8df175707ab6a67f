#include "src/io/inputs/tune_job_json.h"

#include <cmath>
#include <limits>
#include <optional>
#include <string_view>

#include "src/common/input_error.h"
#include "src/common/message_prefix.h"
#include "src/io/inputs/identified_distribution_json.h"
#include "src/io/inputs/perturbation_json.h"
#include "src/io/inputs/scenario_json.h"
#include "src/io/inputs/search_space_json.h"
#include "src/io/json/json_reader.h"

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

constexpr long long kIntMin = std::numeric_limits<int>::min();
constexpr long long kIntMax = std::numeric_limits<int>::max();

// The shared rules (TuneJob::Validate, ValidateParetoOptions) name a field by its command-line
// option; in job.json the same field is at a JSON path. Longer options before their prefixes.
struct FieldName {
  std::string_view option, path;
};
constexpr FieldName kFieldNames[] = {
    {"--algorithm global", "$.global_algorithm"},
    {"--algorithm local", "$.local_algorithm"},
    {"--algorithm", "$.global_algorithm, $.local_algorithm"},
    {"--budget", "$.budget"},
    {"global fraction", "$.global_fraction"},
    {"--time-limit", "$.time_limit"},
    {"--objective", "$.objective"},
    {"objective", "$.objective"},
    {"weights", "$.weights"},
    {"diverged penalty", "$.diverged_penalty"},
    {"peak torque limit", "$.peak_torque_limit"},
    {"--constraint", "$.constraints"},
    {"--perturb", "$.perturbation"},
    {"--train-seeds", "$.train_seeds"},
    {"--validate-seeds", "$.validate_seeds"},
    {"--pareto", "$.pareto.metric"},
    {"--points", "$.pareto.points"},
    {"$.", "$.space."},  // the search space's own messages
};

// `message` with its leading `option` replaced by `path` (unchanged when it does not start so).
std::string Renamed(const std::string& message, std::string_view option, std::string_view path) {
  if (message.rfind(option, 0) != 0) return message;
  const std::string rest = message.substr(option.size());
  if (option.back() != '.' && !rest.empty() && rest[0] != ' ' && rest[0] != ':') return message;
  return std::string(path) + rest;
}

// A required member that is an int (its range is the shared rules' business).
int RequiredInt(JsonObjectReader& r, std::string_view key) {
  return static_cast<int>(r.Required(key).Integer(kIntMin, kIntMax));
}

void RequireSchema(JsonObjectReader& r, const char* schema) {
  const std::string allowed = std::string("must be \"") + schema + "\"";
  const JsonNode node = r.Required("schema", allowed);
  if (!node.value().is_string() || node.value().get<std::string>() != schema) node.Fail(allowed);
}

// One record of a checkpoint's history, checked against its job.
TuningRecord RecordFromJson(const JsonNode& node, const TuneJob& job) {
  JsonObjectReader r = node.Object();
  TuningRecord rec;
  const JsonNode stage = r.Required("stage", "\"start\", \"global\" or \"local\"");
  rec.stage = stage.String();
  if (rec.stage != "start" && rec.stage != "global" && rec.stage != "local")
    stage.Fail("must be \"start\", \"global\" or \"local\"");
  rec.x = UnitCubePointFromJson(r.Required("x", "the point in the unit cube"), job.space.size());
  rec.objective = r.Required("objective").Number(NumberRange::NonNegative());
  rec.diverged = static_cast<int>(r.Required("diverged").Integer(0, job.train_seeds));
  r.Required("wall_time").Number(NumberRange::NonNegative());  // not replayed
  const std::size_t k = job.objective.constraints.size();
  if (k > 0) {
    const JsonNode c = r.Required("constraints", "one statistic per constraint of the job");
    for (std::size_t i = 0; i < c.ArraySize(k, k); ++i)
      rec.constraints.push_back(c.Element(i).Number());
  }
  r.Finish();
  return rec;
}

// $.global_algorithm … $.nlopt_seed.
void ReadTuner(JsonObjectReader& r, TunerOptions* t) {
  t->global_algorithm = r.Required("global_algorithm").String();
  t->local_algorithm = r.Required("local_algorithm").String();
  t->budget = RequiredInt(r, "budget");
  t->global_fraction = r.Required("global_fraction").Number();
  t->time_limit = r.Required("time_limit").Number();
  t->seed = r.Required("nlopt_seed").Uint64();
}

// $.objective, $.weights, $.diverged_penalty, $.peak_torque_limit, $.constraints.
void ReadObjective(JsonObjectReader& r, ObjectiveOptions* o) {
  const JsonNode kind = r.Required("objective", "mean, mean_std:K, cvar:ALPHA or worst");
  if (const std::string e = ParseObjectiveKind(kind.String(), o); !e.empty())
    throw InputError(JobFileMessage(e, kind.source()));
  const auto w = r.Required("weights").Numbers<2>(NumberRange::Finite(), ArrayForm::kArrayOnly);
  o->weight_end_effector = w[0];
  o->weight_platform = w[1];
  o->diverged_penalty = r.Required("diverged_penalty").Number();
  o->peak_torque_limit =
      r.Required("peak_torque_limit").NullableNumber(NumberRange::Finite(), NumberRange::kInf);
  const std::optional<JsonNode> constraints = r.Get("constraints");
  for (std::size_t i = 0; constraints && i < constraints->ArraySize(1); ++i) {
    const JsonNode text = constraints->Element(i);
    DeploymentConstraint c;
    if (const std::string e = ParseDeploymentConstraint(text.String(), &c); !e.empty())
      throw InputError(MessagePrefix(text.source()) + Renamed(e, "--constraint", text.path()));
    o->constraints.push_back(c);
  }
}

// $.perturbation and $.perturb_from (absent from older jobs and without --perturb-from).
void ReadPerturbation(JsonObjectReader& r, PerturbationSpec* p) {
  const JsonNode text = r.Required("perturbation", "its text form, or \"none\"");
  if (text.String() != "none")
    *p = ParsePerturbationText(text.String(), MessagePrefix(text.source()) + text.path());
  if (const std::optional<JsonNode> from = r.Get("perturb_from")) {
    p->identified =
        std::make_shared<const IdentifiedPlantDistribution>(IdentifiedDistributionFromJson(*from));
    if (const std::string e = ValidatePerturbationSpec(*p); !e.empty())
      throw InputError(MessagePrefix(text.source()) + text.path() + ": " + e);
  }
}

// $.sampling, $.train_seeds, $.validate_seeds, $.seed, $.validation_seed.
void ReadRuns(JsonObjectReader& r, TuneJob* job) {
  const JsonNode sampling = r.Required("sampling", "\"lhs\"");
  if (sampling.String() != "lhs") sampling.Fail("must be \"lhs\"");
  job->train_seeds = RequiredInt(r, "train_seeds");
  job->validate_seeds = RequiredInt(r, "validate_seeds");
  job->seed = r.Required("seed").Uint64();
  const JsonNode validation = r.Required("validation_seed");
  if (validation.Uint64() != job->validation_seed()) {
    validation.Fail("must be $.seed + " + std::to_string(kValidationSeedOffset) + " = " +
                    std::to_string(job->validation_seed()));
  }
}

// Every member of job.json, present and of its type (ranges: the shared rules, after).
TuneJob ReadJob(const JsonNode& node) {
  const std::string& source = node.source();
  JsonObjectReader r = node.Object();
  RequireSchema(r, kTuneJobSchema);
  TuneJob job;
  job.scenario_file = r.Required("scenario_file").String();
  job.scenario = ScenarioFromJson(r.Required("scenario").value(), "",
                                  MessagePrefix(source) + JsonKeyPath(node.path(), "scenario"));
  job.space_file = r.Required("space_file").String();
  job.space = SearchSpaceFromJson(r.Required("space").value(),
                                  MessagePrefix(source) + JsonKeyPath(node.path(), "space"));
  job.gains_file = r.Required("gains_file").String();
  ReadTuner(r, &job.tuner);
  ReadObjective(r, &job.objective);
  ReadPerturbation(r, &job.perturbation);
  ReadRuns(r, &job);
  r.Allow("pareto");  // a Pareto sweep's options (pareto_outputs.h)
  r.Finish();
  return job;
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

std::string JobFileMessage(const std::string& message, const std::string& source) {
  for (const FieldName& f : kFieldNames) {
    const std::string renamed = Renamed(message, f.option, f.path);
    if (renamed != message) return MessagePrefix(source) + renamed;
  }
  return MessagePrefix(source) + message;
}

TuneJob TuneJobFromJson(const nlohmann::json& j, const std::string& source) {
  TuneJob job = ReadJob(JsonNode(j, "$", source));
  // The command line's rules; the space's messages are about $.space here, not its file.
  TuneJob unnamed = job;
  unnamed.space_file.clear();
  if (const std::string e = unnamed.Validate(); !e.empty())
    throw InputError(JobFileMessage(e, source));
  return job;
}

TuneJob LoadTuneJobFile(const std::string& path) {
  return TuneJobFromJson(ParseJsonStrict(ReadTextFile(path, "tune job file"), path), path);
}

std::vector<double> UnitCubePointFromJson(const JsonNode& node, int n) {
  std::vector<double> x(node.ArraySize(n, n));
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] = node.Element(i).Number(NumberRange::Closed(0.0, 1.0));
  return x;
}

nlohmann::json TuneCheckpointToJson(const nlohmann::json& job_json,
                                    const std::vector<TuningRecord>& history) {
  nlohmann::json h = nlohmann::json::array();
  for (const TuningRecord& r : history) h.push_back(RecordToJson(r));
  return {{"schema", kTuneCheckpointSchema}, {"job", job_json}, {"history", h}};
}

std::vector<TuningRecord> LoadTuneCheckpointFile(const std::string& path, const TuneJob& job,
                                                 const std::string& job_path) {
  const nlohmann::json ck = ParseJsonStrict(ReadTextFile(path, "checkpoint"), path);
  JsonObjectReader root(JsonNode(ck, "$", path));
  RequireSchema(root, kTuneCheckpointSchema);
  if (root.Required("job").value() != TuneJobToJson(job))
    throw InputError(path + ": the checkpoint belongs to another job than " + job_path);
  const JsonNode h = root.Required("history", "the evaluations so far");
  const std::size_t n = h.ArraySize();
  if (n > static_cast<std::size_t>(job.tuner.budget)) {
    h.Fail(std::to_string(n) + " evaluations, more than the job's budget ($.budget = " +
           std::to_string(job.tuner.budget) + " in " + job_path + ")");
  }
  std::vector<TuningRecord> history;
  for (std::size_t i = 0; i < n; ++i) history.push_back(RecordFromJson(h.Element(i), job));
  root.Finish();
  return history;
}

}  // namespace adrc
