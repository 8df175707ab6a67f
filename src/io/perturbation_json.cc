#include "src/io/perturbation_json.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <sstream>

#include "src/control/controller_gains.h"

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

// Checks one entry (after group expansion) on its own; returns the message for `percent`.
std::string CheckPercent(const ParameterPerturbation& p) {
  PerturbationSpec one;
  one.parameters.push_back(p);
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

PerturbationSpec PerturbationSpecFromJson(const JsonNode& node) {
  PerturbationSpec spec;
  JsonObjectReader obj = node.Object();
  if (const std::optional<JsonNode> params = obj.Get("parameters")) {
    const std::size_t n = params->ArraySize();
    for (std::size_t k = 0; k < n; ++k) {
      const JsonNode entry_node = params->Element(k);
      JsonObjectReader entry = entry_node.Object();
      const JsonNode name_node = entry.Required("name", "a plant parameter such as \"m0\"");
      const std::string name = name_node.String();
      if (!KnownName(name)) name_node.Fail(UnknownNameMessage(name));
      PerturbationKind kind = PerturbationKind::kUniform;
      if (const std::optional<JsonNode> kind_node = entry.Get("kind")) {
        const std::string k_name = kind_node->String();
        if (k_name == "normal") {
          kind = PerturbationKind::kNormal;
        } else if (k_name != "uniform") {
          kind_node->Fail("must be \"uniform\" (±percent) or \"normal\" (σ = percent)");
        }
      }
      const JsonNode percent_node =
          entry.Required("percent", "the half-width (uniform) or σ (normal) in %");
      const double percent = percent_node.Number();
      for (const std::string& n1 : ExpandParameterGroup(name)) {
        if (const std::string err = CheckPercent({n1, kind, percent}); !err.empty()) {
          percent_node.Fail(err);
        }
      }
      entry.Finish();
      AddParameters(name, kind, percent, &spec,
                    [&](const std::string& what) { name_node.Fail(what); });
    }
  }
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

json PerturbationSpecToJson(const PerturbationSpec& spec) {
  json params = json::array();
  for (const ParameterPerturbation& p : spec.parameters) {
    params.push_back(
        {{"name", p.name}, {"kind", PerturbationKindName(p.kind)}, {"percent", p.percent}});
  }
  json out = {{"parameters", params}};
  json dist = json::object();
  if (const auto& a = spec.disturbance.amplitude)
    dist["amplitude"] = {{"min", a->min}, {"max", a->max}};
  if (!spec.disturbance.hold_intervals.empty())
    dist["hold_interval"] = spec.disturbance.hold_intervals;
  out["disturbance"] = dist;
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

// hold=H1/H2/…: the disturbance hold intervals drawn from [s].
void ParseHoldItem(const std::string& value, const ItemFail& fail, PerturbationSpec* spec) {
  if (!spec->disturbance.hold_intervals.empty()) fail("the hold interval is given twice");
  std::stringstream hs(value);
  std::string h;
  while (std::getline(hs, h, '/')) {
    const std::optional<double> v = ParseNumber(Trim(h));
    if (!v || *v <= 0) fail("expected hold=H1/H2/… with each H > 0 in s, e.g. hold=0.005/0.01");
    spec->disturbance.hold_intervals.push_back(*v);
  }
  if (spec->disturbance.hold_intervals.empty()) fail("no hold interval given");
}

// "\"NAME\": unknown plant parameter (did you mean …?); allowed: …".
std::string UnknownParameterMessage(const std::string& name) {
  std::string msg = "\"" + name + "\": ";
  if (name == "g") return msg + UnknownNameMessage(name);
  std::vector<std::string> allowed = PerturbableParameterNames();
  allowed.emplace_back("amplitude");
  allowed.emplace_back("hold");
  const std::string best = ClosestMatch(name, allowed);
  msg += "unknown plant parameter";
  if (!best.empty()) msg += " (did you mean \"" + best + "\"?)";
  msg += "; allowed:";
  for (std::size_t i = 0; i < allowed.size(); ++i) msg += (i ? ", " : " ") + allowed[i];
  return msg;
}

// NAME=[uniform:|normal:]PERCENT[%]: a plant parameter (or group) perturbed by PERCENT.
void ParseParameterItem(const std::string& name, std::string value, const ItemFail& fail,
                        PerturbationSpec* spec) {
  if (!KnownName(name)) fail(UnknownParameterMessage(name));
  PerturbationKind kind = PerturbationKind::kUniform;
  if (const std::size_t colon = value.find(':'); colon != std::string::npos) {
    const std::string k = Trim(value.substr(0, colon));
    if (k == "normal") {
      kind = PerturbationKind::kNormal;
    } else if (k != "uniform") {
      fail("unknown distribution \"" + k + "\"; allowed: uniform, normal");
    }
    value = Trim(value.substr(colon + 1));
  }
  if (!value.empty() && value.back() == '%') value = Trim(value.substr(0, value.size() - 1));
  const std::optional<double> percent = ParseNumber(value);
  if (!percent) fail("expected a percentage, e.g. " + name + "=20%");
  for (const std::string& n1 : ExpandParameterGroup(name)) {
    if (const std::string err = CheckPercent({n1, kind, *percent}); !err.empty()) {
      fail("percentage " + FormatNumber(*percent) + " " + err);
    }
  }
  AddParameters(name, kind, *percent, spec, fail);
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
      fail("expected NAME=PERCENT%, NAME=normal:SIGMA%, amplitude=MIN..MAX or hold=H1/H2/…");
    }
    const std::string name = Trim(item.substr(0, eq));
    const std::string value = Trim(item.substr(eq + 1));
    if (name == "amplitude" || name == "disturbance.amplitude") {
      ParseAmplitudeItem(value, fail, &spec);
    } else if (name == "hold" || name == "hold_interval" || name == "disturbance.hold_interval") {
      ParseHoldItem(value, fail, &spec);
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
  for (const ParameterPerturbation& p : spec.parameters) {
    sep();
    out += p.name + "=" + (p.kind == PerturbationKind::kNormal ? "normal:" : "") +
           FormatNumber(p.percent) + "%";
  }
  if (const auto& a = spec.disturbance.amplitude) {
    sep();
    out += "amplitude=" + FormatNumber(a->min) + ".." + FormatNumber(a->max);
  }
  if (!spec.disturbance.hold_intervals.empty()) {
    sep();
    out += "hold=";
    for (std::size_t k = 0; k < spec.disturbance.hold_intervals.size(); ++k) {
      if (k > 0) out += '/';
      out += FormatNumber(spec.disturbance.hold_intervals[k]);
    }
  }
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

RobustnessSettings LoadRobustnessSettings(const std::string& scenario_path) {
  const std::string text = ReadTextFile(scenario_path, "scenario file");
  return RobustnessSettingsFromJson(ParseJsonStrict(text, scenario_path), scenario_path);
}

}  // namespace adrc
