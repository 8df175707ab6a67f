#include "src/io/reports/robustness_runs_json.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "src/batch/run_record.h"
#include "src/common/number_format.h"
#include "src/common/output_marker.h"
#include "src/io/inputs/controller_json.h"
#include "src/io/inputs/perturbation_json.h"
#include "src/io/inputs/scenario_json.h"
#include "src/io/json/json_reader.h"
#include "src/io/json/json_writing.h"
#include "src/model/mobile_manipulator.h"

namespace adrc {

namespace {

using nlohmann::json;
using ojson = nlohmann::ordered_json;

std::string ShellQuote(const std::string& s) {
  bool plain = !s.empty();
  for (const char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.' || c == '/' || c == '#' || c == ':' ||
                    c == '=' || c == ',' || c == '+' || c == '@' || c == '%';
    if (!ok) plain = false;
  }
  if (plain) return s;
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string RunsPath(const std::string& out_dir) {
  return (std::filesystem::path(out_dir) / "runs.json").generic_string();
}

// The keys of the header that identify the job (the others are provenance and paths, which may
// differ: the same scenario reached another way).
bool IsJobKey(const std::string& key) {
  return key != "program" && key != "partial" && key != "scenario_file" && key != "model_file";
}

// A job key's value as compared: the controllers by name and configuration (not the gains
// file), the perturbation without the identification's file name (provenance, like paths).
void NormalizeJobEntry(const std::string& key, json* value) {
  if (key == "controllers" && value->is_array()) {
    for (json& c : *value) {
      if (c.is_object()) c.erase("gains_file");
    }
  }
  if (key == "perturbation" && value->is_object() && value->contains("identified")) {
    (*value)["identified"].erase("source");
  }
}

// Throws InputError when `have` (a runs file's header) is not the header of this job.
void RequireSameJob(const json& have_file, const ojson& expected, const std::string& source) {
  for (const auto& item : expected.items()) {  // in file order: the first difference
    const std::string& key = item.key();
    if (!IsJobKey(key)) continue;
    json want = json::parse(item.value().dump()), have = have_file.value(key, json());
    NormalizeJobEntry(key, &want);
    NormalizeJobEntry(key, &have);
    if (want != have) {
      const std::string shown = have.dump();
      throw InputError("--resume: " + source + " was written by another job: $." + key +
                       (key == "scenario" || key == "controllers"
                            ? " differs"
                            : " = " + shown.substr(0, 200) + ", this job has " + want.dump()) +
                       "; run it with the options of the interrupted batch, or without --resume "
                       "into another --out directory");
    }
  }
}

// A record written with a non-finite number (JSON null: a diverged run's NaN or ±inf) cannot be
// read back exactly; such a run is simulated again.
struct NotExactlyRecorded {};

double Number(const json& v) {
  if (v.is_null()) throw NotExactlyRecorded{};
  if (!v.is_number()) throw std::invalid_argument("not a number: " + v.dump());
  return v.get<double>();
}

// r[key], or an error naming the key (instead of the library's out_of_range text).
const json& Field(const json& r, const char* key) {
  const auto it = r.find(key);
  if (it == r.end())
    throw std::invalid_argument(std::string("missing required key \"") + key + "\"");
  return *it;
}

std::string StringField(const json& r, const char* key) {
  const json& v = Field(r, key);
  if (!v.is_string()) throw std::invalid_argument(std::string(key) + ": must be a string");
  return v.get<std::string>();
}

// A whole number ≥ 0 (steps, index, seed).
std::uint64_t CountField(const json& r, const char* key) {
  const json& v = Field(r, key);
  if (!v.is_number_unsigned()) {
    throw std::invalid_argument(std::string(key) + " = " + v.dump() + ": must be an integer >= 0");
  }
  return v.get<std::uint64_t>();
}

double NonNegativeNumber(const json& r, const char* key) {
  const double x = Number(Field(r, key));
  if (!(x >= 0.0)) {
    throw std::invalid_argument(std::string(key) + " = " + FormatNumber(x) + ": must be >= 0");
  }
  return x;
}

// Reads one record's results for one controller into `out`, field by field of VisitRunRecord
// (src/batch/run_record.h), in its order.
struct RecordReader {
  const json& r;
  RunResult& out;
  void Status(std::string_view key, auto get) {
    const std::string status = StringField(r, std::string(key).c_str());
    if (status == RunStatusName(RunStatus::kCompleted)) {
      get(out) = RunStatus::kCompleted;
    } else if (status == RunStatusName(RunStatus::kDiverged)) {
      get(out) = RunStatus::kDiverged;
    } else if (status == RunStatusName(RunStatus::kFailed)) {
      get(out) = RunStatus::kFailed;
    } else {
      throw std::invalid_argument("status \"" + status + "\" is not a finished run");
    }
  }
  void Reason(std::string_view key, auto get, auto recorded, const auto& values, auto name) {
    if (!recorded(out)) return;
    const std::string reason = StringField(r, std::string(key).c_str());
    for (const auto value : values) {
      if (reason == name(value)) {
        get(out) = value;
        return;
      }
    }
    throw std::invalid_argument("unknown " + std::string(key) + " \"" + reason + "\"");
  }
  void Count(std::string_view key, auto get) {
    const std::uint64_t n = CountField(r, std::string(key).c_str());
    if (n > static_cast<std::uint64_t>(std::numeric_limits<long>::max())) {
      throw std::invalid_argument(std::string(key) + " = " + std::to_string(n) + ": too large");
    }
    get(out) = static_cast<long>(n);
  }
  void Array(std::string_view key, auto get) {
    const json& a = Field(r, std::string(key).c_str());
    if (!a.is_array() || a.size() != kRecordArraySize) {
      throw std::invalid_argument(std::string(key) + ": not 4 numbers");
    }
    for (std::size_t i = 0; i < kRecordArraySize; ++i) get(out, i) = adrc::Number(a[i]);
  }
  void Number(std::string_view key, auto get) {
    get(out) = NonNegativeNumber(r, std::string(key).c_str());
  }
};

// One record's results for one controller, back to a RunResult (the channel sums are recomputed
// as the simulator computes them).
RunResult RunResultFromRecord(const json& r, std::uint64_t seed) {
  RunResult out;
  out.seed = seed;
  VisitRunRecord(RecordReader{r, out});
  ComputeChannelSum(&out.metrics);
  return out;
}

// Reads one run record of runs.json into results[controller][its index].
// `seen[index]` marks the runs read so far: a run listed twice is refused.
void ReadFinishedRun(const json& rec, const RobustnessStudy& study,
                     std::vector<std::vector<RunResult>>* results, std::vector<bool>* seen) {
  if (!rec.is_object()) throw std::invalid_argument("not an object");
  const std::uint64_t index = CountField(rec, "index");
  if (index >= study.samples.size()) {
    throw std::invalid_argument("index " + std::to_string(index) + " out of range [0, " +
                                std::to_string(study.samples.size()) + ")");
  }
  if ((*seen)[index]) {
    throw std::invalid_argument("index " + std::to_string(index) + ": run listed twice");
  }
  (*seen)[index] = true;
  const PerturbationSample& s = study.samples[static_cast<std::size_t>(index)];
  if (CountField(rec, "seed") != s.seed) {
    throw std::invalid_argument("seed differs from this job's run " + std::to_string(index));
  }
  const json& per_controller = Field(rec, "results");
  if (!per_controller.is_object()) throw std::invalid_argument("results: must be an object");
  for (std::size_t c = 0; c < study.controllers.size(); ++c) {
    const auto it = per_controller.find(study.controllers[c].name);
    if (it == per_controller.end()) continue;
    try {
      (*results)[c][static_cast<std::size_t>(index)] = RunResultFromRecord(*it, s.seed);
    } catch (const NotExactlyRecorded&) {
      // left kInterrupted: run again
    }
  }
}

std::string NameList(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  return list;
}

// "PATH#k" → run.runs_file, run.index; returns the index text.
std::string ParseReplayArgument(const std::string& argument, ReplayRun* run) {
  const std::size_t hash = argument.rfind('#');
  if (hash == std::string::npos) {
    throw InputError("--replay \"" + argument + "\": expected DIR/runs.json#K (K: the run index)");
  }
  run->runs_file = argument.substr(0, hash);
  const std::string index_text = argument.substr(hash + 1);
  if (index_text.empty() || index_text.find_first_not_of("0123456789") != std::string::npos ||
      index_text.size() > 9) {
    throw InputError("--replay \"" + argument + "\": the run index \"" + index_text +
                     "\" must be a non-negative integer");
  }
  run->index = static_cast<std::size_t>(std::stoul(index_text));
  return index_text;
}

// The position of the replayed controller among the batch's `controllers`.
std::size_t ChooseController(const JsonNode& controllers,
                             const std::optional<std::string>& controller,
                             const std::string& argument, const std::string& source) {
  const std::size_t n_ctrl = controllers.ArraySize(1);
  std::vector<std::string> names;
  for (std::size_t c = 0; c < n_ctrl; ++c) {
    names.push_back(controllers.Element(c).Object().Required("name").String());
  }
  if (controller) {
    const auto it = std::find(names.begin(), names.end(), *controller);
    if (it == names.end()) {
      throw InputError("--controller " + *controller + ": not in the batch of " + source +
                       " (controllers: " + NameList(names) + ")");
    }
    return static_cast<std::size_t>(it - names.begin());
  }
  if (n_ctrl > 1) {
    throw InputError("--replay " + argument + ": the batch has several controllers (" +
                     NameList(names) + "); choose one with --controller");
  }
  return 0;
}

std::vector<int> ParameterIndices(const JsonNode& params) {
  std::vector<int> param_index;
  for (std::size_t k = 0; k < params.ArraySize(); ++k) {
    const JsonNode e = params.Element(k);
    const int idx = ParameterIndex(e.String());
    if (idx < 0) e.Fail("unknown plant parameter");
    param_index.push_back(idx);
  }
  return param_index;
}

// The record of run `index` in `runs`, or nothing.
std::optional<JsonNode> FindRunRecord(const JsonNode& runs, std::size_t n_runs, std::size_t index) {
  for (std::size_t k = 0; k < n_runs; ++k) {
    const JsonNode r = runs.Element(k);
    if (r.value().is_object() && r.value().contains("index") &&
        r.value().at("index").is_number_unsigned() &&
        r.value().at("index").get<std::uint64_t>() == index) {
      return r;
    }
  }
  return std::nullopt;
}

// The run's hardware: the header's hardware sweep applied to the nominal hardware with the
// record's hardware_relative and latency (as SamplePerturbations built it, to the same bits).
void ReadReplayHardware(JsonObjectReader& rec, const HardwareSweep& sweep, ReplayRun* run) {
  std::vector<double> relative;
  if (const std::optional<JsonNode> r = rec.Get("hardware_relative")) {
    const std::size_t n = r->ArraySize(sweep.scaled.size(), sweep.scaled.size());
    for (std::size_t k = 0; k < n; ++k) relative.push_back(r->Element(k).Number());
  }
  std::optional<double> latency;
  if (const std::optional<JsonNode> l = rec.Get("latency")) {
    latency = l->Number(NumberRange::NonNegative());
  }
  run->scenario.hardware = PerturbedHardware(sweep, run->scenario.hardware, relative, latency);
}

// The run's seed, perturbed plant, hardware and disturbance, and its record for
// run->controller.
void ReadReplayRecord(JsonObjectReader& rec, const std::vector<int>& param_index,
                      const HardwareSweep& sweep, const std::string& argument,
                      const std::string& index_text, ReplayRun* run) {
  rec.Allow("index");
  rec.Allow("relative");
  run->seed = rec.Required("seed").Uint64();
  const JsonNode values = rec.Required("value");
  values.ArraySize(param_index.size(), param_index.size());
  for (std::size_t k = 0; k < param_index.size(); ++k) {
    const bool positive =
        kModelParameters[static_cast<std::size_t>(param_index[k])].info.range ==
        ParameterRange::kPositive;  // (friction drawn from an identification: ≥ 0)
    ParameterByIndex(run->scenario.plant, param_index[k]) =
        values.Element(k).Number(positive ? NumberRange::Positive() : NumberRange::NonNegative());
  }
  if (const std::optional<JsonNode> a = rec.Get("disturbance_amplitude")) {
    run->scenario.disturbance.amplitude.fill(a->Number(NumberRange::NonNegative()));
  }
  if (const std::optional<JsonNode> h = rec.Get("hold_interval")) {
    run->scenario.disturbance.hold_interval = h->Number(NumberRange::Positive());
  }
  ReadReplayHardware(rec, sweep, run);
  const JsonNode results = rec.Required("results");
  if (!results.value().is_object() || !results.value().contains(run->controller)) {
    throw InputError("--replay " + argument + ": run " + index_text + " has no result for " +
                     run->controller + " (the batch was interrupted before it)");
  }
  run->record = results.value().at(run->controller);
  rec.Finish();
}

void ValidateReplayRun(const ReplayRun& run, const std::string& index_text) {
  if (const std::string err = ValidateModelParameters(run.scenario.plant); !err.empty()) {
    throw InputError(run.runs_file + ": run " + index_text + ": " + err);
  }
  if (const std::string err = ValidateScenario(run.scenario); !err.empty()) {
    throw InputError(run.runs_file + ": run " + index_text + ": " + err);
  }
}

}  // namespace

namespace {

// Writes a record, one field of VisitRunRecord at a time.
struct RecordWriter {
  const RunResult& r;
  json j = json::object();
  void Status(std::string_view key, auto get) { j[std::string(key)] = RunStatusName(get(r)); }
  void Reason(std::string_view key, auto get, auto recorded, const auto&, auto name) {
    if (recorded(r)) j[std::string(key)] = name(get(r));
  }
  void Count(std::string_view key, auto get) { j[std::string(key)] = get(r); }
  void Array(std::string_view key, auto get) {
    json a = json::array();
    for (std::size_t i = 0; i < kRecordArraySize; ++i) a.push_back(get(r, i));
    j[std::string(key)] = std::move(a);
  }
  void Number(std::string_view key, auto get) { j[std::string(key)] = get(r); }
};

}  // namespace

json RunRecordJson(const RunResult& r) {
  RecordWriter write{r};
  VisitRunRecord(write);
  return std::move(write.j);
}

std::string ReplayCommand(const std::string& out_dir, std::size_t index,
                          const std::string& controller) {
  return "adrc simulate --replay " + ShellQuote(RunsPath(out_dir) + "#" + std::to_string(index)) +
         " --controller " + controller;
}

ojson RobustnessFileHeadJson(const char* schema, const RobustnessStudy& b) {
  ojson j;
  j["schema"] = schema;
  j["program"] = ProgramInfoJson();
  j["partial"] = b.partial;
  j["scenario_file"] = b.scenario_file;
  j["model_file"] = b.model_file.empty() ? ojson(nullptr) : ojson(b.model_file);
  return j;
}

ojson RobustnessRunsHeaderJson(const RobustnessStudy& b) {
  ojson h = RobustnessFileHeadJson(kRobustnessRunsSchema, b);
  h["base_seed"] = b.base_seed;
  h["sampling"] = SamplingMethodName(b.sampling);
  h["runs_requested"] = b.samples.size();
  h["perturbation"] = PerturbationSpecToJson(b.spec);
  ojson names = ojson::array(), nominal = ojson::array();
  for (const std::string& name : PerturbedParameterNames(b.spec)) {
    names.push_back(name);
    ModelParams plant = b.scenario.plant;
    nominal.push_back(ParameterByIndex(plant, ParameterIndex(name)));
  }
  h["parameters"] = names;
  h["nominal_values"] = nominal;
  ojson controllers = ojson::array();
  for (const RobustnessController& c : b.controllers) {
    controllers.push_back(
        {{"name", c.name},
         {"gains_file", c.gains_file.empty() ? ojson("scenario") : ojson(c.gains_file)},
         {"config", ControllerToJson(c.config)}});
  }
  h["controllers"] = controllers;
  h["scenario"] = ScenarioToJson(b.scenario);
  std::string fields =
      "per run: index, seed (disturbance), relative (p/p0 - 1 per parameter), value (p per "
      "parameter), disturbance_amplitude [N] and hold_interval [s] if swept, ";
  if (!b.spec.hardware.empty()) {  // (absent otherwise: the header of older batches stays)
    fields +=
        "hardware_relative (f - 1 per perturbation.hardware.scaled quantity, scaled by f) and "
        "latency [s] if swept, ";
  }
  h["record_fields"] =
      fields +
      "results per controller: status, steps, itae/iae/ise/rms/max_abs per channel [x_a, y_a, "
      "x_c, y_c], control_effort, peak_torque, jacobian_sigma_min, duration, "
      "peak_applied_after_start/saturation_fraction/total_variation per actuator [tau_l, tau_r, "
      "tau_1, tau_2], heading_excursion";
  return h;
}

json RobustnessJobJson(const RobustnessStudy& study) {
  const ojson header = RobustnessRunsHeaderJson(study);
  json job = json::object();
  for (const auto& item : header.items()) {
    if (!IsJobKey(item.key())) continue;
    json value = json::parse(item.value().dump());
    NormalizeJobEntry(item.key(), &value);
    job[item.key()] = std::move(value);
  }
  return job;
}

void WriteRobustnessRunsJson(std::ostream& out, const RobustnessStudy& b) {
  const ojson h = RobustnessRunsHeaderJson(b);
  bool first = true;
  for (const auto& item : h.items()) {
    out << (first ? "{\n  " : ",\n  ") << ojson(item.key()).dump() << ": " << item.value().dump();
    first = false;
  }
  out << ",\n  \"runs\": [";
  first = true;
  for (std::size_t i = 0; i < b.samples.size(); ++i) {
    const PerturbationSample& s = b.samples[i];
    ojson results = ojson::object();
    for (std::size_t c = 0; c < b.controllers.size(); ++c) {
      const RunResult& r = b.results[c][i];
      if (r.status == RunStatus::kInterrupted) continue;
      results[b.controllers[c].name] = RunRecordJson(r);
    }
    if (results.empty()) continue;  // not run (interrupted batch)
    ojson rec = {
        {"index", s.index}, {"seed", s.seed}, {"relative", s.relative}, {"value", s.value}};
    if (s.disturbance_amplitude) rec["disturbance_amplitude"] = (*s.disturbance_amplitude)[0];
    if (s.hold_interval) rec["hold_interval"] = *s.hold_interval;
    if (!s.hardware_relative.empty()) rec["hardware_relative"] = s.hardware_relative;
    if (s.latency) rec["latency"] = *s.latency;
    rec["results"] = results;
    out << (first ? "\n    " : ",\n    ") << rec.dump();
    first = false;
  }
  out << (first ? "]\n}\n" : "\n  ]\n}\n");
}

std::string RobustnessRunsJsonText(const RobustnessStudy& b) {
  std::ostringstream out;
  WriteRobustnessRunsJson(out, b);
  return out.str();
}

std::vector<std::vector<RunResult>> LoadFinishedRuns(const std::string& runs_file,
                                                     const RobustnessStudy& study) {
  const std::string& source = runs_file;
  const json j = ParseJsonStrict(ReadTextFile(runs_file, "runs file"), source);
  if (!j.is_object() || j.value("schema", json()) != kRobustnessRunsSchema) {
    throw InputError(source + ": not a runs file of adrc robustness (expected \"schema\": \"" +
                     std::string(kRobustnessRunsSchema) + "\")");
  }
  RequireSameJob(j, RobustnessRunsHeaderJson(study), source);
  RunResult not_run;
  not_run.status = RunStatus::kInterrupted;
  std::vector<std::vector<RunResult>> results(
      study.controllers.size(), std::vector<RunResult>(study.samples.size(), not_run));
  const json& runs = j.value("runs", json::array());
  if (!runs.is_array()) throw InputError(source + ": $.runs: must be an array");
  std::vector<bool> seen(study.samples.size(), false);
  for (std::size_t k = 0; k < runs.size(); ++k) {
    try {
      ReadFinishedRun(runs[k], study, &results, &seen);
    } catch (const std::exception& e) {  // nlohmann type/out_of_range errors and ours
      throw InputError(source + ": $.runs[" + std::to_string(k) + "]: malformed run record (" +
                       e.what() + ")");
    }
  }
  return results;
}

ReplayRun LoadReplayRun(const std::string& argument, const std::optional<std::string>& controller) {
  ReplayRun run;
  const std::string index_text = ParseReplayArgument(argument, &run);
  const std::string& source = run.runs_file;
  RequireCompleteOutput(source, "runs file");
  const json j = ParseJsonStrict(ReadTextFile(source, "runs file"), source);
  const JsonNode root(j, "$", source);
  JsonObjectReader obj = root.Object();
  for (const char* key : {"program", "partial", "scenario_file", "model_file", "base_seed",
                          "sampling", "runs_requested", "nominal_values", "record_fields"}) {
    obj.Allow(key);
  }
  const JsonNode schema = obj.Required("schema");
  if (!schema.value().is_string() || schema.value().get<std::string>() != kRobustnessRunsSchema) {
    schema.Fail(std::string("not a runs file of adrc robustness (expected \"") +
                kRobustnessRunsSchema + "\")");
  }
  const JsonNode controllers = obj.Required("controllers");
  const std::size_t ci = ChooseController(controllers, controller, argument, source);
  run.controller = controllers.Element(ci).value().at("name").get<std::string>();

  // The base scenario with this controller's configuration.
  json scenario = obj.Required("scenario").value();
  scenario["controller"] = controllers.Element(ci).value().at("config");
  run.scenario = ScenarioFromJson(scenario, "", source + " ($.scenario)");

  const std::vector<int> param_index = ParameterIndices(obj.Required("parameters"));
  HardwareSweep sweep;  // the hardware dimensions the record's hardware_relative is for
  if (const std::optional<JsonNode> spec = obj.Get("perturbation")) {
    sweep = PerturbationSpecFromJson(*spec).hardware;
  }
  const JsonNode runs = obj.Required("runs");
  const std::size_t n_runs = runs.ArraySize();
  const std::optional<JsonNode> record = FindRunRecord(runs, n_runs, run.index);
  if (!record) {
    throw InputError("--replay " + argument + ": " + source + " has no run with index " +
                     index_text + " (" + std::to_string(n_runs) + " runs recorded)");
  }
  JsonObjectReader rec = record->Object();
  ReadReplayRecord(rec, param_index, sweep, argument, index_text, &run);
  obj.Finish();
  ValidateReplayRun(run, index_text);
  return run;
}

ReplayCheck CheckReplay(const ReplayRun& replay, const RunResult& result) {
  return {replay.runs_file, replay.index, replay.controller,
          RunRecordJson(result) == replay.record};
}

}  // namespace adrc
