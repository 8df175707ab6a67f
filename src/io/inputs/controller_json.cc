#include "src/io/inputs/controller_json.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "src/common/closest_match.h"
#include "src/common/message_prefix.h"
#include "src/io/json/json_reader.h"
#include "src/io/json/json_writing.h"

namespace adrc {

namespace {

using nlohmann::json;

constexpr std::array<const char*, kChannels> kChannelKeys = {"x_a", "y_a", "x_c", "y_c"};
constexpr std::array<const char*, 7> kTermNames = {"NB", "NM", "NS", "ZO", "PS", "PM", "PB"};

// ---------------------------------------------------------------------------------------------
// Reading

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

template <typename S>
json ChannelField(const PerChannel<S>& channels, double S::*field) {
  std::array<double, kChannels> values;
  for (std::size_t i = 0; i < kChannels; ++i) values[i] = channels[i].*field;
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

}  // namespace adrc
