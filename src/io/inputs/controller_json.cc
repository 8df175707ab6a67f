#include "src/io/inputs/controller_json.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "src/common/closest_match.h"
#include "src/common/message_prefix.h"
#include "src/control/gain_field_table.h"
#include "src/io/json/json_reader.h"
#include "src/io/json/json_writing.h"

namespace adrc {

namespace {

using nlohmann::json;

constexpr std::array<const char*, kChannels> kChannelKeys = {"x_a", "y_a", "x_c", "y_c"};
constexpr std::array<const char*, 7> kTermNames = {"NB", "NM", "NS", "ZO", "PS", "PM", "PB"};

// ---------------------------------------------------------------------------------------------
// Reading

// The table's range as the JSON reader's (the same interval, the same words).
NumberRange JsonRange(const GainRange& range) {
  return {range.lo, range.hi, range.lo_closed, range.hi_closed};
}

// The per-channel fields of `section` (gain_field_table.h) in `obj`: each a scalar (all
// channels) or 4 values, in channel order.
void ReadChannelFields(JsonObjectReader& obj, GainSection section, ControllerConfig* c) {
  for (const GainField& f : kGainFields) {
    if (f.section != section) continue;
    std::array<double, kChannels> values;
    for (std::size_t i = 0; i < kChannels; ++i) values[i] = FieldOf(f, *c, i);
    if (obj.Read(f.name, &values, JsonRange(f.range), ArrayForm::kScalarOrArray)) {
      for (std::size_t i = 0; i < kChannels; ++i) FieldOf(f, *c, i) = values[i];
    }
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

// The global fields of `section` (sample_time; dls_threshold, dls_max_damping) in `obj`.
void ReadGlobalFields(JsonObjectReader& obj, GainSection section, ControllerConfig* c) {
  for (const GainField& f : kGainFields) {
    if (f.section == section && f.layout() == GainLayout::kGlobal) {
      obj.Read(f.name, &FieldOf(f, *c, 0), JsonRange(f.range));
    }
  }
}

void ReadLinearization(JsonObjectReader lin, ControllerConfig* c) {
  ReadGlobalFields(lin, GainSection::kLinearization, c);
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

void ReadEso(JsonObjectReader eso, ControllerConfig* c) {
  ReadChannelFields(eso, GainSection::kEso, c);
  eso.Finish();
  for (std::size_t i = 0; i < kChannels; ++i) {
    const EsoGains& g = c->adrc.eso[i];
    if (!(g.eta1 > 0.0 || g.eta2 > 0.0)) {
      throw InputError(MessagePrefix(eso.node().source()) + eso.path() + ": channel " +
                       kChannelKeys[i] +
                       ": eta1 = 0 and eta2 = 0: at least one must be > 0 (otherwise z3 is "
                       "never corrected)");
    }
  }
}

// A section of per-channel fields and nothing else (feedback, fuzzy, ladrc, ctc_pd).
void ReadChannelSection(JsonObjectReader obj, GainSection section, ControllerConfig* c) {
  ReadChannelFields(obj, section, c);
  obj.Finish();
}

// $.controller.adrc: eso, feedback, fuzzy and rules (shared by fuzzy-adrc and adrc).
void ReadAdrc(JsonObjectReader adrc, ControllerConfig* c) {
  ReadEso(adrc.Object("eso"), c);
  ReadChannelSection(adrc.Object("feedback"), GainSection::kFeedback, c);
  ReadChannelSection(adrc.Object("fuzzy"), GainSection::kFuzzy, c);
  JsonObjectReader rules = adrc.Object("rules");
  if (const auto t = rules.Get("delta_b1")) ReadRuleTable(*t, &c->adrc.rules.delta_b1);
  if (const auto t = rules.Get("delta_b2")) ReadRuleTable(*t, &c->adrc.rules.delta_b2);
  rules.Finish();
  adrc.Finish();
}

}  // namespace

ControllerConfig ReadController(JsonObjectReader& obj) {
  ControllerConfig c;
  ReadControllerKind(obj, &c.kind);
  ReadGlobalFields(obj, GainSection::kTop, &c);  // sample_time
  obj.Read("feedforward", &c.feedforward);
  ReadLinearization(obj.Object("linearization"), &c);
  ReadAdrc(obj.Object("adrc"), &c);
  ReadChannelSection(obj.Object("ladrc"), GainSection::kLadrc, &c);
  ReadChannelSection(obj.Object("ctc_pd"), GainSection::kCtcPd, &c);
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

// A field's values: one number for a global field, else a scalar (all the same) or 4 values.
json FieldJson(const GainField& f, const ControllerConfig& c) {
  if (f.layout() == GainLayout::kGlobal) return FieldOf(f, c, 0);
  std::array<double, kChannels> values;
  for (std::size_t i = 0; i < kChannels; ++i) values[i] = FieldOf(f, c, i);
  return ScalarOrArray(values);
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
  // Only when on, so that a gain set or scenario without it keeps its form and hash.
  if (c.feedforward) out["feedforward"] = true;
  // Every field of the gain table at its JSON path, except the torque limits (the plant's).
  for (const GainField& f : kGainFields) {
    if (f.layout() == GainLayout::kPerActuator) continue;
    const GainSectionJson section = SectionJson(f.section);
    json& parent = section.parent.empty() ? out : out[std::string(section.parent)];
    json& object = section.key.empty() ? parent : parent[std::string(section.key)];
    object[std::string(f.name)] = FieldJson(f, c);
  }
  out["adrc"]["rules"] = {{"delta_b1", RuleTableToJson(c.adrc.rules.delta_b1)},
                          {"delta_b2", RuleTableToJson(c.adrc.rules.delta_b2)}};
  return out;
}

}  // namespace adrc
