#include "src/io/scenario_json.h"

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
#include "src/io/json_reader.h"
#include "src/io/json_writing.h"
#include "src/io/model_parameters_json.h"
#include "src/io/plant_hardware_json.h"

namespace adrc {

namespace {

using nlohmann::json;

constexpr std::array<const char*, kChannels> kChannelKeys = {"x_a", "y_a", "x_c", "y_c"};
constexpr std::array<const char*, 7> kTermNames = {"NB", "NM", "NS", "ZO", "PS", "PM", "PB"};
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

// One per-channel leaf: a scalar (all channels) or 4 values, in channel order.
template <typename S>
void ReadChannelField(JsonObjectReader& obj, std::string_view key, PerChannel<S>* channels,
                      double S::*field, const NumberRange& range) {
  std::array<double, kChannels> values;
  for (std::size_t i = 0; i < kChannels; ++i) values[i] = (*channels)[i].*field;
  if (obj.Read(key, &values, range, ArrayForm::kScalarOrArray)) {
    for (std::size_t i = 0; i < kChannels; ++i) (*channels)[i].*field = values[i];
  }
}

void ReadRuleTable(const JsonNode& node, FuzzyRuleTable* table) {
  node.ArraySize(7, 7);
  for (std::size_t i = 0; i < 7; ++i) {
    const JsonNode row = node.Element(i);
    row.ArraySize(7, 7);
    for (std::size_t j = 0; j < 7; ++j) {
      const JsonNode cell = row.Element(j);
      const json& v = cell.value();
      int term = 99;
      if (v.is_string()) {
        const std::string name = v.get<std::string>();
        for (std::size_t m = 0; m < kTermNames.size(); ++m) {
          if (name == kTermNames[m]) term = static_cast<int>(m) - 3;
        }
      } else if (v.is_number_integer()) {
        const long long k =
            v.is_number_unsigned()
                ? static_cast<long long>(std::min<std::uint64_t>(v.get<std::uint64_t>(), 99))
                : v.get<long long>();
        if (k >= -3 && k <= 3) term = static_cast<int>(k);
      }
      if (term == 99) {
        cell.Fail("must be a term name NB, NM, NS, ZO, PS, PM, PB or its index -3 ... 3");
      }
      (*table)[i][j] = term;
    }
  }
}

}  // namespace

namespace {

const NumberRange kPositive = NumberRange::Positive();
const NumberRange kNonNegative = NumberRange::NonNegative();

// $.controller.name: one of kControllerNames (with a did-you-mean).
void ReadControllerKind(JsonObjectReader& obj, ControllerKind* kind) {
  const auto name_node = obj.Get("name");
  if (!name_node) return;
  const std::string name = name_node->String();
  if (ParseControllerKind(name, kind)) return;
  std::vector<std::string> names(kControllerNames.begin(), kControllerNames.end());
  std::string what = "unknown controller";
  if (const std::string s = ClosestMatch(name, names); !s.empty()) {
    what += " (did you mean \"" + s + "\"?)";
  }
  what += "; allowed:";
  for (std::size_t i = 0; i < names.size(); ++i) what += (i ? ", \"" : " \"") + names[i] + "\"";
  name_node->Fail(what);
}

bool AllNull(const json& value) {
  if (value.is_null()) return true;
  return value.is_array() &&
         std::all_of(value.begin(), value.end(), [](const json& v) { return v.is_null(); });
}

void ReadLinearization(JsonObjectReader lin, FeedbackLinearizationOptions* l) {
  lin.Read("dls_threshold", &l->dls_threshold, kNonNegative);
  lin.Read("dls_max_damping", &l->dls_max_damping, kNonNegative);
  // The torque limits are the plant's. Gain sets and scenarios written before they moved carry
  // `"torque_limit": null` (no limit), which claims nothing and is accepted; any limit is refused.
  if (const auto node = lin.Get("torque_limit"); node && !AllNull(node->value())) {
    node->Fail(
        "the torque limits are the robot's, not the controller's: set them in the "
        "scenario's $.plant.actuators.torque_limit (a gain set holds controller "
        "parameters only; docs/scenario-format.md#actuators)");
  }
  lin.Finish();
}

void ReadEso(JsonObjectReader eso, PerChannel<EsoGains>* g) {
  ReadChannelField(eso, "gamma1", g, &EsoGains::gamma1, kPositive);
  ReadChannelField(eso, "gamma2", g, &EsoGains::gamma2, kPositive);
  ReadChannelField(eso, "gamma3", g, &EsoGains::gamma3, kPositive);
  ReadChannelField(eso, "eta1", g, &EsoGains::eta1, kNonNegative);
  ReadChannelField(eso, "eta2", g, &EsoGains::eta2, kNonNegative);
  eso.Finish();
  for (std::size_t i = 0; i < kChannels; ++i) {
    if (!((*g)[i].eta1 > 0.0 || (*g)[i].eta2 > 0.0)) {
      throw InputError(MessagePrefix(eso.node().source()) + eso.path() + ": channel " +
                       kChannelKeys[i] +
                       ": eta1 = 0 and eta2 = 0: at least one must be > 0 (otherwise z3 is "
                       "never corrected)");
    }
  }
}

void ReadFeedback(JsonObjectReader fb, PerChannel<NonlinearFeedbackGains>* g) {
  using F = NonlinearFeedbackGains;
  ReadChannelField(fb, "b1", g, &F::b1, kNonNegative);
  ReadChannelField(fb, "b2", g, &F::b2, kNonNegative);
  ReadChannelField(fb, "theta1", g, &F::theta1, NumberRange::Open(0.0, 1.0));
  ReadChannelField(fb, "delta1", g, &F::delta1, kPositive);
  ReadChannelField(fb, "theta2", g, &F::theta2, NumberRange::Open(0.0, 1.0));
  ReadChannelField(fb, "delta2", g, &F::delta2, kPositive);
  fb.Finish();
}

void ReadFuzzy(JsonObjectReader fz, PerChannel<FuzzyChannelParams>* g) {
  using F = FuzzyChannelParams;
  ReadChannelField(fz, "ke", g, &F::ke, kPositive);
  ReadChannelField(fz, "kec", g, &F::kec, kPositive);
  ReadChannelField(fz, "kb1", g, &F::kb1, kNonNegative);
  ReadChannelField(fz, "kb2", g, &F::kb2, kNonNegative);
  ReadChannelField(fz, "input_shape", g, &F::input_shape, kPositive);
  ReadChannelField(fz, "output_shape", g, &F::output_shape, kPositive);
  fz.Finish();
}

// $.controller.adrc: eso, feedback, fuzzy and rules (shared by fuzzy-adrc and adrc).
void ReadAdrc(JsonObjectReader adrc, AdrcGains* c) {
  ReadEso(adrc.Object("eso"), &c->eso);
  ReadFeedback(adrc.Object("feedback"), &c->feedback);
  ReadFuzzy(adrc.Object("fuzzy"), &c->fuzzy);
  JsonObjectReader rules = adrc.Object("rules");
  if (const auto t = rules.Get("delta_b1")) ReadRuleTable(*t, &c->rules.delta_b1);
  if (const auto t = rules.Get("delta_b2")) ReadRuleTable(*t, &c->rules.delta_b2);
  rules.Finish();
  adrc.Finish();
}

void ReadLadrc(JsonObjectReader l, PerChannel<LadrcChannelGains>* g) {
  ReadChannelField(l, "omega_o", g, &LadrcChannelGains::omega_o, kPositive);
  ReadChannelField(l, "omega_c", g, &LadrcChannelGains::omega_c, kPositive);
  ReadChannelField(l, "b0", g, &LadrcChannelGains::b0, kPositive);
  l.Finish();
}

void ReadCtcPd(JsonObjectReader p, PerChannel<CtcPdChannelGains>* g) {
  ReadChannelField(p, "kp", g, &CtcPdChannelGains::kp, kNonNegative);
  ReadChannelField(p, "kd", g, &CtcPdChannelGains::kd, kNonNegative);
  p.Finish();
}

}  // namespace

ControllerConfig ReadController(JsonObjectReader& obj) {
  ControllerConfig c;
  ReadControllerKind(obj, &c.kind);
  obj.Read("sample_time", &c.sample_time, kPositive);
  obj.Read("feedforward", &c.feedforward);
  ReadLinearization(obj.Object("linearization"), &c.linearization);
  ReadAdrc(obj.Object("adrc"), &c.adrc);
  ReadLadrc(obj.Object("ladrc"), &c.ladrc);
  ReadCtcPd(obj.Object("ctc_pd"), &c.ctc_pd);
  obj.Finish();
  // Backstop: the controller's own validation (paths relative to the controller object).
  if (const std::string err = ValidateControllerConfig(c); !err.empty()) {
    throw InputError(MessagePrefix(obj.node().source()) + obj.path() + "." + err);
  }
  return c;
}

namespace {

// ---------------------------------------------------------------------------------------------
// Writing

template <std::size_t N>
json Array(const std::array<double, N>& a) {
  json out = json::array();
  for (double x : a) out.push_back(x);
  return out;
}

template <typename S>
json ChannelField(const PerChannel<S>& channels, double S::*field) {
  std::array<double, kChannels> values;
  for (std::size_t i = 0; i < kChannels; ++i) values[i] = channels[i].*field;
  return ScalarOrArray(values);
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

json RuleTableToJson(const FuzzyRuleTable& table) {
  json out = json::array();
  for (const auto& row : table) {
    json r = json::array();
    for (int term : row) {
      if (term >= -3 && term <= 3) {
        r.push_back(kTermNames[static_cast<std::size_t>(term + 3)]);
      } else {
        r.push_back(term);  // invalid; written as is so that the reader reports it
      }
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace

json ControllerToJson(const ControllerConfig& c) {
  json out;
  out["name"] = std::string(kControllerNames[static_cast<std::size_t>(c.kind)]);
  out["sample_time"] = c.sample_time;
  // Only when on, so that a gain set or scenario without it keeps its form and hash.
  if (c.feedforward) out["feedforward"] = true;
  out["linearization"] = {{"dls_threshold", c.linearization.dls_threshold},
                          {"dls_max_damping", c.linearization.dls_max_damping}};
  const auto& e = c.adrc.eso;
  const auto& f = c.adrc.feedback;
  const auto& z = c.adrc.fuzzy;
  out["adrc"] = {{"eso",
                  {{"gamma1", ChannelField(e, &EsoGains::gamma1)},
                   {"gamma2", ChannelField(e, &EsoGains::gamma2)},
                   {"gamma3", ChannelField(e, &EsoGains::gamma3)},
                   {"eta1", ChannelField(e, &EsoGains::eta1)},
                   {"eta2", ChannelField(e, &EsoGains::eta2)}}},
                 {"feedback",
                  {{"b1", ChannelField(f, &NonlinearFeedbackGains::b1)},
                   {"b2", ChannelField(f, &NonlinearFeedbackGains::b2)},
                   {"theta1", ChannelField(f, &NonlinearFeedbackGains::theta1)},
                   {"delta1", ChannelField(f, &NonlinearFeedbackGains::delta1)},
                   {"theta2", ChannelField(f, &NonlinearFeedbackGains::theta2)},
                   {"delta2", ChannelField(f, &NonlinearFeedbackGains::delta2)}}},
                 {"fuzzy",
                  {{"ke", ChannelField(z, &FuzzyChannelParams::ke)},
                   {"kec", ChannelField(z, &FuzzyChannelParams::kec)},
                   {"kb1", ChannelField(z, &FuzzyChannelParams::kb1)},
                   {"kb2", ChannelField(z, &FuzzyChannelParams::kb2)},
                   {"input_shape", ChannelField(z, &FuzzyChannelParams::input_shape)},
                   {"output_shape", ChannelField(z, &FuzzyChannelParams::output_shape)}}},
                 {"rules",
                  {{"delta_b1", RuleTableToJson(c.adrc.rules.delta_b1)},
                   {"delta_b2", RuleTableToJson(c.adrc.rules.delta_b2)}}}};
  out["ladrc"] = {{"omega_o", ChannelField(c.ladrc, &LadrcChannelGains::omega_o)},
                  {"omega_c", ChannelField(c.ladrc, &LadrcChannelGains::omega_c)},
                  {"b0", ChannelField(c.ladrc, &LadrcChannelGains::b0)}};
  out["ctc_pd"] = {{"kp", ChannelField(c.ctc_pd, &CtcPdChannelGains::kp)},
                   {"kd", ChannelField(c.ctc_pd, &CtcPdChannelGains::kd)}};
  return out;
}

namespace {

// CSV helpers.
std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

std::vector<std::string_view> SplitCommas(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(
        Trim(line.substr(start, comma == std::string_view::npos ? line.npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

}  // namespace

// -----------------------------------------------------------------------------------------------

void LoadTrajectoryCsv(const std::string& path, SampledTrajectory* out) {
  static constexpr std::array<std::string_view, 5> kColumns = {"t", "x_a", "y_a", "x_c", "y_c"};
  std::string text = ReadTextFile(path, "trajectory CSV", kMaxCsvFileBytes);
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // UTF-8 byte-order mark
  auto fail = [&](std::size_t line, const std::string& what) {
    throw InputError(path + ":" + std::to_string(line) + ": " + what);
  };
  out->time.clear();
  out->position.clear();
  out->second_derivative.clear();
  bool have_header = false;
  std::size_t line_number = 0, start = 0;
  while (start <= text.size()) {
    const std::size_t newline = text.find('\n', start);
    const std::string_view raw = std::string_view(text).substr(
        start, newline == std::string::npos ? std::string::npos : newline - start);
    start = newline == std::string::npos ? text.size() + 1 : newline + 1;
    ++line_number;
    const std::string_view line = Trim(raw);
    if (line.empty()) continue;
    const std::vector<std::string_view> fields = SplitCommas(line);
    if (!have_header) {
      bool ok = fields.size() == kColumns.size();
      for (std::size_t i = 0; ok && i < kColumns.size(); ++i) ok = fields[i] == kColumns[i];
      if (!ok) {
        fail(line_number,
             "header must be \"t,x_a,y_a,x_c,y_c\", got \"" + std::string(line) + "\"");
      }
      have_header = true;
      continue;
    }
    if (fields.size() != kColumns.size()) {
      fail(line_number, "expected 5 comma-separated values (t,x_a,y_a,x_c,y_c), got " +
                            std::to_string(fields.size()));
    }
    std::array<double, 5> v{};
    for (std::size_t i = 0; i < kColumns.size(); ++i) {
      const std::string_view f = fields[i];
      const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v[i]);
      if (f.empty() || ec != std::errc() || end != f.data() + f.size() || !std::isfinite(v[i])) {
        fail(line_number, "column " + std::string(kColumns[i]) + " = \"" + std::string(f) +
                              "\": must be a finite number");
      }
    }
    if (!out->time.empty() && !(v[0] > out->time.back())) {
      fail(line_number, "t = " + FormatNumber(v[0]) + ": must be greater than the previous t = " +
                            FormatNumber(out->time.back()) + " (time must be strictly increasing)");
    }
    out->time.push_back(v[0]);
    out->position.emplace_back(v[1], v[2], v[3], v[4]);
  }
  if (!have_header) fail(1, "empty file: expected the header \"t,x_a,y_a,x_c,y_c\"");
  if (out->time.size() < 2) {
    throw InputError(path + ": a sampled trajectory needs at least 2 data rows, got " +
                     std::to_string(out->time.size()));
  }
  if (const std::string err = out->Prepare(); !err.empty()) throw InputError(path + ": " + err);
}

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
  // and checked by src/io/perturbation_json.h, not here.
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
