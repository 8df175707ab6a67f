#include "src/io/inputs/scenario_json.h"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string_view>
#include <vector>

#include "src/common/fnv1a.h"
#include "src/common/message_prefix.h"
#include "src/io/inputs/controller_json.h"
#include "src/io/inputs/model_parameters_json.h"
#include "src/io/inputs/plant_hardware_json.h"
#include "src/io/inputs/trajectory_csv.h"
#include "src/io/json/json_reader.h"
#include "src/io/json/json_writing.h"

namespace adrc {

namespace {

using nlohmann::json;

constexpr std::array<const char*, kChannels> kChannelKeys = {"x_a", "y_a", "x_c", "y_c"};
constexpr const char* kLinearPlusSine = "linear_plus_sine";
constexpr const char* kSampled = "sampled";
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------------------------
// Reading

void ReadModel(JsonObjectReader& obj, ModelParams* p) {
  ReadModelParameterKeys(obj, ModelKeys::kOptional, p);
  obj.Finish();
  // Backstop for any rule of the model beyond the per-field ranges above.
  if (const std::string err = ValidateModelParameters(*p); !err.empty()) {
    throw InputError(MessagePrefix(obj.node().source()) + obj.path() + "." + err);
  }
}

void ReadSineChannel(JsonObjectReader& obj, SineChannel* c) {
  obj.Read("offset", &c->offset);
  obj.Read("slope", &c->slope);
  obj.Read("amplitude", &c->amplitude);
  obj.Read("frequency", &c->frequency);
  obj.Read("phase", &c->phase);
  obj.Finish();
}

void ReadInlineKnots(const JsonNode& knots, SampledTrajectory* out) {
  const std::size_t n = knots.ArraySize(2);
  out->time.clear();
  out->position.clear();
  for (std::size_t k = 0; k < n; ++k) {
    const JsonNode row = knots.Element(k);
    row.ArraySize(5, 5);
    const JsonNode time = row.Element(0);
    const double t = time.Number();
    if (k > 0 && !(t > out->time.back())) {
      time.Fail("must be greater than the previous knot's time " + FormatNumber(out->time.back()) +
                " (time must be strictly increasing)");
    }
    Eigen::Vector4d x;
    for (int i = 0; i < kChannels; ++i)
      x[i] = row.Element(static_cast<std::size_t>(i) + 1).Number();
    out->time.push_back(t);
    out->position.push_back(x);
  }
  if (const std::string err = out->Prepare(); !err.empty()) knots.Fail(err);
}

TaskTrajectory ReadTrajectory(JsonObjectReader& obj, const std::string& base_dir) {
  TaskTrajectory t;
  std::string type = kLinearPlusSine;
  if (const auto node = obj.Get("type")) {
    type = node->String();
    if (type != kLinearPlusSine && type != kSampled) {
      node->Fail(std::string("unknown trajectory type; allowed: \"") + kLinearPlusSine + "\", \"" +
                 kSampled + "\"");
    }
  }
  // The smooth start's upper bound (< $.simulation.duration) is checked by ValidateScenario.
  obj.Read("smooth_start", &t.smooth_start, NumberRange::NonNegative());
  if (type == kLinearPlusSine) {
    t.kind = TaskTrajectory::Kind::kLinearPlusSine;
    for (std::size_t i = 0; i < kChannels; ++i) {
      JsonObjectReader channel = obj.Object(kChannelKeys[i]);
      ReadSineChannel(channel, &t.sine[i]);
    }
    obj.Finish();
    return t;
  }
  t.kind = TaskTrajectory::Kind::kSampled;
  const std::optional<JsonNode> csv = obj.Get("csv");
  const std::optional<JsonNode> knots = obj.Get("knots");
  if (csv && knots) knots->Fail("give either \"csv\" (a file) or \"knots\" (inline), not both");
  if (!csv && !knots) {
    throw InputError(MessagePrefix(obj.node().source()) + obj.path() +
                     ": a sampled trajectory needs \"csv\" (a file) or \"knots\" (inline)");
  }
  if (csv) {
    const std::string relative = csv->String();
    if (relative.empty()) csv->Fail("must be a file path");
    std::filesystem::path path(relative);
    if (path.is_relative() && !base_dir.empty()) path = std::filesystem::path(base_dir) / path;
    path = path.lexically_normal();
    try {
      LoadTrajectoryCsv(path.string(), &t.sampled);
    } catch (const InputError& e) {
      csv->Fail(e.what());
    }
    t.source = path.string();
  } else {
    obj.Read("source", &t.source);
    ReadInlineKnots(*knots, &t.sampled);
  }
  obj.Finish();
  return t;
}

InitialStateConfig ReadInitialState(JsonObjectReader& obj) {
  InitialStateConfig s;
  obj.Read("from_reference", &s.from_reference);
  if (const auto heading = obj.Get("heading")) {
    s.heading =
        heading->NullableNumber(NumberRange::Finite(), std::numeric_limits<double>::quiet_NaN());
  }
  obj.Read("q", &s.q, NumberRange::Finite(), ArrayForm::kArrayOnly);
  obj.Read("v", &s.v, NumberRange::Finite(), ArrayForm::kArrayOnly);
  obj.Finish();
  return s;
}

DisturbanceConfig ReadDisturbance(JsonObjectReader& obj) {
  DisturbanceConfig d;
  obj.Read("enabled", &d.enabled);
  obj.Read("amplitude", &d.amplitude, NumberRange::NonNegative(), ArrayForm::kScalarOrArray);
  obj.Read("hold_interval", &d.hold_interval, NumberRange::Positive());
  obj.Finish();
  return d;
}

SimulationConfig ReadSimulation(JsonObjectReader& obj) {
  SimulationConfig s;
  obj.Read("duration", &s.duration, NumberRange::Positive());
  obj.Read("plant_step", &s.plant_step, NumberRange::Positive());
  obj.Read("divergence_bound", &s.divergence_bound, NumberRange::Positive());
  obj.Read("evaluation_start", &s.evaluation_start, NumberRange::NonNegative());
  s.failure = ReadFailureCriteria(obj.Object("failure"));
  obj.Finish();
  return s;
}

}  // namespace

namespace {

// ---------------------------------------------------------------------------------------------
// Writing

template <std::size_t N>
json Array(const std::array<double, N>& a) {
  json out = json::array();
  for (double x : a) out.push_back(x);
  return out;
}

json ModelToJson(const ModelParams& p) {
  return ModelParametersJson(p, [](const std::array<double, 4>& a) { return ScalarOrArray(a); });
}

json TrajectoryShapeToJson(const TaskTrajectory& t) {
  json out;
  if (t.kind == TaskTrajectory::Kind::kLinearPlusSine) {
    out["type"] = kLinearPlusSine;
    for (std::size_t i = 0; i < kChannels; ++i) {
      const SineChannel& c = t.sine[i];
      out[kChannelKeys[i]] = json{{"offset", c.offset},
                                  {"slope", c.slope},
                                  {"amplitude", c.amplitude},
                                  {"frequency", c.frequency},
                                  {"phase", c.phase}};
    }
    return out;
  }
  out["type"] = kSampled;
  out["source"] = t.source;
  json knots = json::array();
  for (std::size_t k = 0; k < t.sampled.time.size(); ++k) {
    const Eigen::Vector4d& x = t.sampled.position[k];
    knots.push_back(json::array({t.sampled.time[k], x[0], x[1], x[2], x[3]}));
  }
  out["knots"] = std::move(knots);
  return out;
}

// The trajectory section; smooth_start only when on, so that a scenario without it (the
// paper's) keeps its resolved form and its hash.
json TrajectoryToJson(const TaskTrajectory& t) {
  json out = TrajectoryShapeToJson(t);
  if (t.smooth_start != 0.0) out["smooth_start"] = t.smooth_start;
  return out;
}

}  // namespace

Scenario ScenarioFromJson(const json& j, const std::string& base_dir) {
  return ScenarioFromJson(j, base_dir, std::string());
}

Scenario ScenarioFromJson(const json& j, const std::string& base_dir, const std::string& source) {
  const std::string prefix = MessagePrefix(source);
  JsonObjectReader root(JsonNode(j, "$", source));

  // The schema first: a file of another format or version is not worth reading further.
  const JsonNode schema =
      root.Required("schema", std::string("must be \"") + kScenarioSchema + "\"");
  if (!schema.value().is_string() || schema.value().get<std::string>() != kScenarioSchema) {
    schema.Fail(std::string("unsupported schema; this build reads \"") + kScenarioSchema + "\"");
  }
  // Unknown top-level keys next (a misspelt section would otherwise be silently defaulted).
  // "robustness" (the Monte Carlo settings of `adrc robustness`, docs/robustness.md) is read
  // and checked by src/io/inputs/perturbation_json.h, not here.
  for (const char* key :
       {"name", "description", "seed", "plant", "nominal_model", "trajectory", "initial_state",
        "disturbance", "simulation", "controller", "robustness"}) {
    root.Allow(key);
  }
  if (const auto noise = root.Get("noise")) {
    noise->Fail(
        "measurement noise is part of the robot's sensors now: use $.plant.sensors.q.noise "
        "and $.plant.sensors.v.noise (docs/scenario-format.md#sensors)");
  }
  root.Finish();

  Scenario s;
  root.Read("name", &s.name);
  root.Read("description", &s.description);
  root.Read("seed", &s.seed);
  {
    JsonObjectReader plant = root.Object("plant");
    s.hardware = ReadPlantHardware(plant);
    ReadModel(plant, &s.plant);
  }
  s.nominal = s.plant;  // the keys given in nominal_model override the plant's values
  {
    JsonObjectReader nominal = root.Object("nominal_model");
    ReadModel(nominal, &s.nominal);
  }
  {
    JsonObjectReader trajectory = root.Object("trajectory");
    s.trajectory = ReadTrajectory(trajectory, base_dir);
  }
  {
    JsonObjectReader initial = root.Object("initial_state");
    s.initial_state = ReadInitialState(initial);
  }
  {
    JsonObjectReader disturbance = root.Object("disturbance");
    s.disturbance = ReadDisturbance(disturbance);
  }
  {
    JsonObjectReader simulation = root.Object("simulation");
    s.simulation = ReadSimulation(simulation);
  }
  {
    JsonObjectReader controller = root.Object("controller");
    s.controller = ReadController(controller);
  }

  // Consistency between sections (whole multiples of the time steps, the reference within the
  // arm's reach, …): the simulator's own rules.
  if (const std::string err = ValidateScenario(s); !err.empty()) throw InputError(prefix + err);
  return s;
}

Scenario LoadScenarioFile(const std::string& path) {
  const std::string text = ReadTextFile(path, "scenario file");
  const json j = ParseJsonStrict(text, path);
  const std::filesystem::path p(path);
  Scenario s = ScenarioFromJson(j, p.parent_path().string(), path);
  if (s.name.empty()) s.name = p.stem().string();
  return s;
}

json ScenarioToJson(const Scenario& s) {
  json out;
  out["schema"] = kScenarioSchema;
  out["name"] = s.name;
  out["description"] = s.description;
  out["seed"] = s.seed;
  out["plant"] = ModelToJson(s.plant);
  out["plant"]["actuators"] = ActuatorsToJson(s.hardware.actuators);
  out["plant"]["sensors"] = SensorsToJson(s.hardware.sensors);
  out["nominal_model"] = ModelToJson(s.nominal);
  out["trajectory"] = TrajectoryToJson(s.trajectory);
  const InitialStateConfig& is = s.initial_state;
  out["initial_state"] = {{"from_reference", is.from_reference},
                          {"heading", std::isnan(is.heading) ? json(nullptr) : json(is.heading)},
                          {"q", Array(is.q)},
                          {"v", Array(is.v)}};
  out["disturbance"] = {{"enabled", s.disturbance.enabled},
                        {"amplitude", ScalarOrArray(s.disturbance.amplitude)},
                        {"hold_interval", s.disturbance.hold_interval}};
  out["simulation"] = {{"duration", s.simulation.duration},
                       {"plant_step", s.simulation.plant_step},
                       {"divergence_bound", s.simulation.divergence_bound},
                       {"evaluation_start", s.simulation.evaluation_start},
                       {"failure", FailureCriteriaToJson(s.simulation.failure)}};
  out["controller"] = ControllerToJson(s.controller);
  return out;
}

std::string ScenarioHash(const Scenario& scenario) {
  return Fnv1a64Hex(ScenarioToJson(scenario).dump());
}

}  // namespace adrc
