#include "src/io/inputs/perturbation_json.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <sstream>

#include "src/control/controller_gains.h"
#include "src/io/inputs/identified_distribution_json.h"

namespace adrc {

namespace {

using nlohmann::json;

std::string UnknownNameMessage(const std::string& name) {
  std::string msg;
  if (name == "g") {
    msg = "gravity is not a plant parameter to perturb";
  } else {
    msg = "unknown plant parameter";
    const std::string best = ClosestMatch(name, PerturbableParameterNames());
    if (!best.empty()) msg += " (did you mean \"" + best + "\"?)";
  }
  msg += "; allowed:";
  const std::vector<std::string> allowed = PerturbableParameterNames();
  for (std::size_t i = 0; i < allowed.size(); ++i) msg += (i ? ", " : " ") + allowed[i];
  return msg;
}

bool KnownName(const std::string& name) {
  const std::vector<std::string> allowed = PerturbableParameterNames();
  return std::find(allowed.begin(), allowed.end(), name) != allowed.end();
}

// Empty for a hardware quantity, else "unknown hardware quantity (did you mean …?); allowed: …".
std::string UnknownHardwareMessage(const std::string& name) {
  if (IsHardwareScaleName(name)) return {};
  const std::vector<std::string> allowed = HardwareScaleNames();
  std::string msg = "unknown hardware quantity";
  if (const std::string best = ClosestMatch(name, allowed); !best.empty())
    msg += " (did you mean \"" + best + "\"?)";
  msg += "; allowed:";
  for (std::size_t i = 0; i < allowed.size(); ++i) msg += (i ? ", " : " ") + allowed[i];
  return msg;
}

// Empty unless `name` scales a value an entry of `sweep` scales already.
std::string OverlapMessage(const std::string& name, const HardwareSweep& sweep) {
  for (const ParameterPerturbation& existing : sweep.scaled) {
    if (HardwareScalesOverlap(existing.name, name)) {
      return "\"" + name + "\" scales a value that \"" + existing.name + "\" scales too";
    }
  }
  return {};
}

// Checks one entry (after group expansion; a hardware quantity's if `hardware`) on its own;
// returns the message for `percent`.
std::string CheckPercent(const ParameterPerturbation& p, bool hardware = false) {
  PerturbationSpec one;
  (hardware ? one.hardware.scaled : one.parameters).push_back(p);
  const std::string err = ValidatePerturbationSpec(one);
  // "parameters[0].percent = 95: must be in …" → "must be in …".
  const std::size_t colon = err.find(": ");
  return colon == std::string::npos ? err : err.substr(colon + 2);
}

// Appends the parameters `name` stands for, refusing duplicates. `fail` reports an error.
template <typename Fail>
void AddParameters(const std::string& name, PerturbationKind kind, double percent,
                   PerturbationSpec* spec, Fail fail) {
  for (const std::string& n : ExpandParameterGroup(name)) {
    for (const ParameterPerturbation& existing : spec->parameters) {
      if (existing.name == n) fail("\"" + n + "\" is perturbed twice");
    }
    spec->parameters.push_back({n, kind, percent});
  }
}

std::string Trim(std::string s) {
  const auto not_space = [](unsigned char c) { return !std::isspace(c); };
  while (!s.empty() && !not_space(static_cast<unsigned char>(s.back()))) s.pop_back();
  std::size_t i = 0;
  while (i < s.size() && !not_space(static_cast<unsigned char>(s[i]))) ++i;
  return s.substr(i);
}

// A finite number (the whole string); nullopt otherwise.
std::optional<double> ParseNumber(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

namespace {

// One {"name", "kind", "percent"} entry, its name checked by `check_name` (which fails the
// node) and its percent against the rule of every name it stands for.
struct JsonEntry {
  JsonNode name_node;
  ParameterPerturbation p;
};

template <typename CheckName>
JsonEntry ReadJsonEntry(const JsonNode& entry_node, const char* name_hint, bool hardware,
                        CheckName check_name) {
  JsonObjectReader entry = entry_node.Object();
  JsonEntry e{entry.Required("name", name_hint), {}};
  ParameterPerturbation& p = e.p;
  p.name = e.name_node.String();
  check_name(e.name_node, p.name);
  if (const std::optional<JsonNode> kind_node = entry.Get("kind")) {
    const std::string k_name = kind_node->String();
    if (k_name == "normal") {
      p.kind = PerturbationKind::kNormal;
    } else if (k_name != "uniform") {
      kind_node->Fail("must be \"uniform\" (±percent) or \"normal\" (σ = percent)");
    }
  }
  const JsonNode percent_node =
      entry.Required("percent", "the half-width (uniform) or σ (normal) in %");
  p.percent = percent_node.Number();
  const std::vector<std::string> names =
      hardware ? std::vector<std::string>{p.name} : ExpandParameterGroup(p.name);
  for (const std::string& n1 : names) {
    if (const std::string err = CheckPercent({n1, p.kind, p.percent}, hardware); !err.empty()) {
      percent_node.Fail(err);
    }
  }
  entry.Finish();
  return e;
}

// "parameters": [{"name", "kind", "percent"}, …]
void ReadParameters(const JsonNode& params, PerturbationSpec* spec) {
  const auto check = [](const JsonNode& n, const std::string& name) {
    if (!KnownName(name)) {
      n.Fail(UnknownNameMessage(name) +
             (IsHardwareScaleName(name) ? " (a hardware quantity: list it under hardware.scaled)"
                                        : ""));
    }
  };
  for (std::size_t k = 0; k < params.ArraySize(); ++k) {
    const JsonEntry e =
        ReadJsonEntry(params.Element(k), "a plant parameter such as \"m0\"", false, check);
    AddParameters(e.p.name, e.p.kind, e.p.percent, spec,
                  [&](const std::string& what) { e.name_node.Fail(what); });
  }
}

// "hardware": {"scaled": [{"name", "kind", "percent"}, …], "latency": [s, …]}
void ReadHardware(JsonObjectReader& hw, HardwareSweep* sweep) {
  const auto check = [](const JsonNode& n, const std::string& name) {
    if (const std::string err = UnknownHardwareMessage(name); !err.empty()) n.Fail(err);
  };
  if (const std::optional<JsonNode> scaled = hw.Get("scaled")) {
    for (std::size_t k = 0; k < scaled->ArraySize(); ++k) {
      const JsonEntry e = ReadJsonEntry(
          scaled->Element(k), "a hardware quantity such as \"torque_limit\"", true, check);
      if (const std::string err = OverlapMessage(e.p.name, *sweep); !err.empty()) {
        e.name_node.Fail(err);
      }
      sweep->scaled.push_back(e.p);
    }
  }
  if (const std::optional<JsonNode> latency = hw.Get("latency")) {
    const std::size_t n = latency->ArraySize(1);
    for (std::size_t k = 0; k < n; ++k) {
      sweep->latencies.push_back(latency->Element(k).Number(NumberRange::NonNegative()));
    }
  }
  hw.Finish();
}

}  // namespace

PerturbationSpec PerturbationSpecFromJson(const JsonNode& node) {
  PerturbationSpec spec;
  JsonObjectReader obj = node.Object();
  if (const std::optional<JsonNode> params = obj.Get("parameters")) ReadParameters(*params, &spec);
  if (const std::optional<JsonNode> identified = obj.Get("identified")) {
    spec.identified = std::make_shared<const IdentifiedPlantDistribution>(
        IdentifiedDistributionFromJson(*identified));
  }
  JsonObjectReader hw = obj.Object("hardware");
  ReadHardware(hw, &spec.hardware);
  JsonObjectReader dist = obj.Object("disturbance");
  if (const std::optional<JsonNode> amp = dist.Get("amplitude")) {
    JsonObjectReader a = amp->Object();
    UniformRange range;
    const JsonNode lo = a.Required("min", "[N]");
    const JsonNode hi = a.Required("max", "[N]");
    range.min = lo.Number(NumberRange::NonNegative());
    range.max = hi.Number(NumberRange::NonNegative());
    if (range.max < range.min) hi.Fail("must be >= min = " + FormatNumber(range.min));
    a.Finish();
    spec.disturbance.amplitude = range;
  }
  if (const std::optional<JsonNode> hold = dist.Get("hold_interval")) {
    const std::size_t n = hold->ArraySize(1);
    for (std::size_t k = 0; k < n; ++k) {
      spec.disturbance.hold_intervals.push_back(hold->Element(k).Number(NumberRange::Positive()));
    }
  }
  dist.Finish();
  obj.Finish();
  if (const std::string err = ValidatePerturbationSpec(spec); !err.empty()) {
    node.Fail(err);  // backstop; the checks above name the exact path
  }
  return spec;
}

namespace {

json EntriesJson(const std::vector<ParameterPerturbation>& entries) {
  json out = json::array();
  for (const ParameterPerturbation& p : entries) {
    out.push_back(
        {{"name", p.name}, {"kind", PerturbationKindName(p.kind)}, {"percent", p.percent}});
  }
  return out;
}

}  // namespace

json PerturbationSpecToJson(const PerturbationSpec& spec) {
  json out = {{"parameters", EntriesJson(spec.parameters)}};
  if (!spec.hardware.empty()) {  // absent without hardware: older files keep their form
    json hw = json::object();
    if (!spec.hardware.scaled.empty()) hw["scaled"] = EntriesJson(spec.hardware.scaled);
    if (!spec.hardware.latencies.empty()) hw["latency"] = spec.hardware.latencies;
    out["hardware"] = hw;
  }
  json dist = json::object();
  if (const auto& a = spec.disturbance.amplitude)
    dist["amplitude"] = {{"min", a->min}, {"max", a->max}};
  if (!spec.disturbance.hold_intervals.empty())
    dist["hold_interval"] = spec.disturbance.hold_intervals;
  out["disturbance"] = dist;
  if (spec.identified) out["identified"] = IdentifiedDistributionToJson(*spec.identified);
  return out;
}

namespace {

// Throws InputError "<what> "<item>": <why>" for one item of a perturbation list.
using ItemFail = std::function<void(const std::string&)>;

// amplitude=MIN..MAX (or amplitude=A): the disturbance amplitude range [N].
void ParseAmplitudeItem(const std::string& value, const ItemFail& fail, PerturbationSpec* spec) {
  if (spec->disturbance.amplitude) fail("the amplitude is given twice");
  const std::size_t dots = value.find("..");
  const std::optional<double> lo =
      dots == std::string::npos ? ParseNumber(value) : ParseNumber(Trim(value.substr(0, dots)));
  const std::optional<double> hi =
      dots == std::string::npos ? lo : ParseNumber(Trim(value.substr(dots + 2)));
  if (!lo || !hi) fail("expected amplitude=MIN..MAX in N, e.g. amplitude=2..8");
  if (*lo < 0) fail("the amplitude must be >= 0 N");
  if (*hi < *lo) fail("MAX must be >= MIN");
  spec->disturbance.amplitude = UniformRange{*lo, *hi};
}

// V1/V2/…: a list of values [s], each > 0 (>= 0 if `zero_allowed`), into *list (empty before).
void ParseListItem(const std::string& value, const ItemFail& fail, const std::string& what,
                   bool zero_allowed, const std::string& usage, std::vector<double>* list) {
  if (!list->empty()) fail("the " + what + " is given twice");
  std::stringstream hs(value);
  std::string h;
  while (std::getline(hs, h, '/')) {
    const std::optional<double> v = ParseNumber(Trim(h));
    if (!v || *v < 0 || (*v == 0 && !zero_allowed)) fail(usage);
    list->push_back(*v);
  }
  if (list->empty()) fail("no " + what + " given");
}

// hold=H1/H2/…: the disturbance hold intervals drawn from [s].
void ParseHoldItem(const std::string& value, const ItemFail& fail, PerturbationSpec* spec) {
  ParseListItem(value, fail, "hold interval", false,
                "expected hold=H1/H2/… with each H > 0 in s, e.g. hold=0.005/0.01",
                &spec->disturbance.hold_intervals);
}

// latency=L1/L2/…: the sensor latencies drawn from [s], whole control periods.
void ParseLatencyItem(const std::string& value, const ItemFail& fail, PerturbationSpec* spec) {
  ParseListItem(value, fail, "latency", true,
                "expected latency=L1/L2/… with each L >= 0 in s (whole control periods), e.g. "
                "latency=0/0.001/0.002",
                &spec->hardware.latencies);
}

// "\"NAME\": unknown plant parameter (did you mean …?); allowed: …".
std::string UnknownParameterMessage(const std::string& name) {
  std::string msg = "\"" + name + "\": ";
  if (name == "g") return msg + UnknownNameMessage(name);
  std::vector<std::string> allowed = PerturbableParameterNames();
  allowed.emplace_back("amplitude");
  allowed.emplace_back("hold");
  for (std::string& n : HardwareScaleNames()) allowed.push_back(std::move(n));
  allowed.emplace_back(kLatencyDimension);
  const std::string best = ClosestMatch(name, allowed);
  msg += "unknown plant parameter";
  if (!best.empty()) msg += " (did you mean \"" + best + "\"?)";
  msg += "; allowed:";
  for (std::size_t i = 0; i < allowed.size(); ++i) msg += (i ? ", " : " ") + allowed[i];
  return msg;
}

// [uniform:|normal:]PERCENT[%] → kind and percent (not yet checked against the limits).
ParameterPerturbation ParseKindAndPercent(const std::string& name, std::string value,
                                          const ItemFail& fail) {
  ParameterPerturbation p{name, PerturbationKind::kUniform, 0.0};
  if (const std::size_t colon = value.find(':'); colon != std::string::npos) {
    const std::string k = Trim(value.substr(0, colon));
    if (k == "normal") {
      p.kind = PerturbationKind::kNormal;
    } else if (k != "uniform") {
      fail("unknown distribution \"" + k + "\"; allowed: uniform, normal");
    }
    value = Trim(value.substr(colon + 1));
  }
  if (!value.empty() && value.back() == '%') value = Trim(value.substr(0, value.size() - 1));
  const std::optional<double> percent = ParseNumber(value);
  if (!percent) fail("expected a percentage, e.g. " + name + "=20%");
  p.percent = *percent;
  return p;
}

// NAME=[uniform:|normal:]PERCENT[%]: a plant parameter (or group) perturbed by PERCENT.
void ParseParameterItem(const std::string& name, const std::string& value, const ItemFail& fail,
                        PerturbationSpec* spec) {
  if (!KnownName(name)) fail(UnknownParameterMessage(name));
  const ParameterPerturbation p = ParseKindAndPercent(name, value, fail);
  for (const std::string& n1 : ExpandParameterGroup(name)) {
    if (const std::string err = CheckPercent({n1, p.kind, p.percent}); !err.empty()) {
      fail("percentage " + FormatNumber(p.percent) + " " + err);
    }
  }
  AddParameters(name, p.kind, p.percent, spec, fail);
}

// QUANTITY=[uniform:|normal:]PERCENT[%]: a hardware quantity scaled by 1 ± PERCENT.
void ParseHardwareItem(const std::string& name, const std::string& value, const ItemFail& fail,
                       PerturbationSpec* spec) {
  const ParameterPerturbation p = ParseKindAndPercent(name, value, fail);
  if (const std::string err = CheckPercent(p, true); !err.empty()) {
    fail("percentage " + FormatNumber(p.percent) + " " + err);
  }
  if (const std::string err = OverlapMessage(name, spec->hardware); !err.empty()) fail(err);
  spec->hardware.scaled.push_back(p);
}

}  // namespace

PerturbationSpec ParsePerturbationText(const std::string& text, const std::string& what) {
  PerturbationSpec spec;
  std::stringstream ss(text);
  std::string raw;
  bool any = false;
  while (std::getline(ss, raw, ',')) {
    const std::string item = Trim(raw);
    if (item.empty()) continue;
    any = true;
    const ItemFail fail = [&](const std::string& why) {
      throw InputError(what + " \"" + item + "\": " + why);
    };
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) {
      fail(
          "expected NAME=PERCENT%, NAME=normal:SIGMA%, amplitude=MIN..MAX, hold=H1/H2/… or "
          "latency=L1/L2/…");
    }
    const std::string name = Trim(item.substr(0, eq));
    const std::string value = Trim(item.substr(eq + 1));
    if (name == "amplitude" || name == "disturbance.amplitude") {
      ParseAmplitudeItem(value, fail, &spec);
    } else if (name == "hold" || name == "hold_interval" || name == "disturbance.hold_interval") {
      ParseHoldItem(value, fail, &spec);
    } else if (name == kLatencyDimension) {
      ParseLatencyItem(value, fail, &spec);
    } else if (IsHardwareScaleName(name)) {
      ParseHardwareItem(name, value, fail, &spec);
    } else {
      ParseParameterItem(name, value, fail, &spec);
    }
  }
  if (!any) throw InputError(what + " \"" + text + "\": empty perturbation list");
  if (const std::string err = ValidatePerturbationSpec(spec); !err.empty()) {
    throw InputError(what + ": " + err);
  }
  return spec;
}

std::string PerturbationSpecToText(const PerturbationSpec& spec) {
  std::string out;
  const auto sep = [&] {
    if (!out.empty()) out += ',';
  };
  const auto entry = [&](const ParameterPerturbation& p) {
    sep();
    out += p.name + "=" + (p.kind == PerturbationKind::kNormal ? "normal:" : "") +
           FormatNumber(p.percent) + "%";
  };
  const auto list = [&](const char* name, const std::vector<double>& values) {
    sep();
    out += std::string(name) + "=";
    for (std::size_t k = 0; k < values.size(); ++k) {
      if (k > 0) out += '/';
      out += FormatNumber(values[k]);
    }
  };
  for (const ParameterPerturbation& p : spec.parameters) entry(p);
  if (const auto& a = spec.disturbance.amplitude) {
    sep();
    out += "amplitude=" + FormatNumber(a->min) + ".." + FormatNumber(a->max);
  }
  if (!spec.disturbance.hold_intervals.empty()) list("hold", spec.disturbance.hold_intervals);
  for (const ParameterPerturbation& p : spec.hardware.scaled) entry(p);
  if (!spec.hardware.latencies.empty()) list(kLatencyDimension, spec.hardware.latencies);
  return out;
}

RobustnessSettings RobustnessSettingsFromJson(const json& scenario_json,
                                              const std::string& source) {
  RobustnessSettings settings;
  if (!scenario_json.is_object() || !scenario_json.contains("robustness")) return settings;
  const JsonNode node(scenario_json.at("robustness"), "$.robustness", source);
  JsonObjectReader obj = node.Object();
  if (const std::optional<JsonNode> runs = obj.Get("runs")) {
    settings.runs = static_cast<int>(runs->Integer(1, kMaxStudyRuns));
  }
  if (const std::optional<JsonNode> sampling = obj.Get("sampling")) {
    SamplingMethod m;
    if (!ParseSamplingMethod(sampling->String(), &m))
      sampling->Fail("must be \"lhs\" or \"random\"");
    settings.sampling = m;
  }
  if (const std::optional<JsonNode> seed = obj.Get("seed")) settings.seed = seed->Uint64();
  if (const std::optional<JsonNode> list = obj.Get("controllers")) {
    const std::size_t n = list->ArraySize(1, kControllerNames.size());
    std::vector<std::string> names;
    for (std::size_t k = 0; k < n; ++k) {
      const JsonNode e = list->Element(k);
      const std::string name = e.String();
      ControllerKind kind;
      if (!ParseControllerKind(name, &kind)) {
        std::string msg = "unknown controller; allowed:";
        for (std::size_t i = 0; i < kControllerNames.size(); ++i) {
          msg += (i ? ", " : " ") + std::string(kControllerNames[i]);
        }
        e.Fail(msg);
      }
      for (const std::string& existing : names) {
        if (existing == name) e.Fail("listed twice");
      }
      names.push_back(name);
    }
    settings.controllers = names;
  }
  if (const std::optional<JsonNode> p = obj.Get("perturbation")) {
    settings.perturbation = PerturbationSpecFromJson(*p);
  }
  obj.Finish();
  return settings;
}

std::string PerturbationSummary(const PerturbationSpec& spec) {
  if (spec.empty()) return "none";
  const std::string text = PerturbationSpecToText(spec);
  if (!spec.identified) return text;
  const std::string from = "plants from " + spec.identified->source + " (identified)";
  return text.empty() ? from : from + " + " + text;
}

RobustnessSettings LoadRobustnessSettings(const std::string& scenario_path) {
  const std::string text = ReadTextFile(scenario_path, "scenario file");
  return RobustnessSettingsFromJson(ParseJsonStrict(text, scenario_path), scenario_path);
}

}  // namespace adrc
