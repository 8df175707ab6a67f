// The gain exports (src/io/export/gain_export.h) as functions, for what the CLI tests do not
// assert:
//   * Ros2Parameters: every per-channel gain of every controller family is one double array
//     named "<section>.<field>" holding exactly the config's four values, and every row of the
//     model parameter table is there with the nominal model's value; names are unique;
//   * ExportRos2Yaml: each of those numbers is written in the shortest form that reads back as
//     the same double (one significant digit less does not), with a '.' or an exponent, and
//     quotes strings with escapes so that they read back unchanged;
//   * ExportCppHeader: one assignment "g.<key>[i].<field> = …;" per channel and per-channel gain,
//     and one "m.<key>[k] = …;  // [unit]" per row of the model parameter table, each value
//     reading back exactly;
//   * MissingControllerFields: the exact key list each controller kind asks for;
//   * the feed-forward flag: explicit in every format (json, cpp-header, ros2-yaml) whether on
//     or off, while the gains hash of a set with it off is that of the set without the key.

#include "src/io/export/gain_export.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "src/io/inputs/controller_json.h"
#include "src/io/inputs/scenario_json.h"
#include "src/model/model_parameter_table.h"

namespace adrc {
namespace {

using nlohmann::json;

// Every per-channel gain with its own value: 4 channels × 22 gains, none equal, most of them
// numbers with a long shortest form (thirds).
ControllerConfig DistinctGains() {
  ControllerConfig c;
  double x = 0.0;
  auto next = [&x] { return x += 1.0 / 3.0; };
  for (std::size_t i = 0; i < 4; ++i) {
    c.adrc.eso[i] = {100.0 + next(), 500.0 + next(), 40000.0 + next(), 25.0 + next(),
                     1.5 + next() / 100.0};
    c.adrc.feedback[i] = {130.0 + next(),  30.0 + next(),         0.7 + next() / 1000.0,
                          next() / 1000.0, 0.8 + next() / 1000.0, next() / 100.0};
    c.adrc.fuzzy[i] = {1000.0 + next(), 100.0 + next(), 60.0 + next(),
                       15.0 + next(),   next(),         next()};
    c.ladrc[i] = {180.0 + next(), 20.0 + next(), next()};
    c.ctc_pd[i] = {600.0 + next(), 50.0 + next()};
  }
  return c;
}

struct ChannelGain {
  std::string name;  // the ROS 2 parameter name
  std::string cpp;   // the C++ member after "g.", with "{}" for the channel index
  std::array<double, 4> values;
};

// The expected per-channel gains, spelled out independently of the exporter's table.
std::vector<ChannelGain> ExpectedChannelGains(const ControllerConfig& c) {
  std::vector<ChannelGain> out;
  auto add = [&out](const std::string& section, const std::string& cpp_group,
                    const std::string& field, auto get) {
    ChannelGain g{section + "." + field, cpp_group + "[{}]." + field, {}};
    for (std::size_t i = 0; i < 4; ++i) g.values[i] = get(i);
    out.push_back(g);
  };
#define ADRC_GAIN(section, group, member, field) \
  add(section, group, #field, [&](std::size_t i) { return member[i].field; })
  ADRC_GAIN("adrc.eso", "eso", c.adrc.eso, gamma1);
  ADRC_GAIN("adrc.eso", "eso", c.adrc.eso, gamma2);
  ADRC_GAIN("adrc.eso", "eso", c.adrc.eso, gamma3);
  ADRC_GAIN("adrc.eso", "eso", c.adrc.eso, eta1);
  ADRC_GAIN("adrc.eso", "eso", c.adrc.eso, eta2);
  ADRC_GAIN("adrc.feedback", "feedback", c.adrc.feedback, b1);
  ADRC_GAIN("adrc.feedback", "feedback", c.adrc.feedback, b2);
  ADRC_GAIN("adrc.feedback", "feedback", c.adrc.feedback, theta1);
  ADRC_GAIN("adrc.feedback", "feedback", c.adrc.feedback, delta1);
  ADRC_GAIN("adrc.feedback", "feedback", c.adrc.feedback, theta2);
  ADRC_GAIN("adrc.feedback", "feedback", c.adrc.feedback, delta2);
  ADRC_GAIN("adrc.fuzzy", "fuzzy", c.adrc.fuzzy, ke);
  ADRC_GAIN("adrc.fuzzy", "fuzzy", c.adrc.fuzzy, kec);
  ADRC_GAIN("adrc.fuzzy", "fuzzy", c.adrc.fuzzy, kb1);
  ADRC_GAIN("adrc.fuzzy", "fuzzy", c.adrc.fuzzy, kb2);
  ADRC_GAIN("adrc.fuzzy", "fuzzy", c.adrc.fuzzy, input_shape);
  ADRC_GAIN("adrc.fuzzy", "fuzzy", c.adrc.fuzzy, output_shape);
  ADRC_GAIN("ladrc", "ladrc", c.ladrc, omega_o);
  ADRC_GAIN("ladrc", "ladrc", c.ladrc, omega_c);
  ADRC_GAIN("ladrc", "ladrc", c.ladrc, b0);
  ADRC_GAIN("ctc_pd", "ctc_pd", c.ctc_pd, kp);
  ADRC_GAIN("ctc_pd", "ctc_pd", c.ctc_pd, kd);
#undef ADRC_GAIN
  return out;
}

// A nominal model unlike the defaults, every value distinct.
ModelParams DistinctModel() {
  ModelParams m;
  double x = 1.0;
  for (const auto& field : kModelParameters) field.Of(m) = (x += 0.1) / 7.0;
  return m;
}

GainExportOptions Options() {
  GainExportOptions options;
  options.source = "gains.json";
  options.nominal = DistinctModel();
  return options;
}

// True if `text` is the shortest decimal form of `value`: it reads back as `value`, and the
// nearest decimal with one significant digit less does not (so none does).
bool IsShortestForm(const std::string& text, double value) {
  if (std::strtod(text.c_str(), nullptr) != value) return false;
  std::string mantissa = text.substr(0, text.find_first_of("eE"));
  // "100.0", "1.0e-05": the ".0" is the decimal point the format insists on, not a digit.
  if (mantissa.ends_with(".0")) mantissa.resize(mantissa.size() - 2);
  std::string digits;
  for (const char ch : mantissa) {
    if (ch >= '0' && ch <= '9') digits += ch;
  }
  digits.erase(0, digits.find_first_not_of('0'));
  digits.erase(digits.find_last_not_of('0') + 1);
  if (digits.size() <= 1) return true;
  char shorter[400];
  std::snprintf(shorter, sizeof shorter, "%.*g", static_cast<int>(digits.size()) - 1, value);
  return std::strtod(shorter, nullptr) != value;
}

const Ros2Parameter* Find(const std::vector<Ros2Parameter>& params, const std::string& name) {
  for (const Ros2Parameter& p : params) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

TEST(GainExportTest, EveryPerChannelGainIsARos2ArrayWithTheConfigsValues) {
  const ControllerConfig c = DistinctGains();
  ASSERT_EQ(ValidateControllerConfig(c), "");
  const std::vector<Ros2Parameter> params = Ros2Parameters(GainSet{c, {}, ""}, Options());
  for (const ChannelGain& g : ExpectedChannelGains(c)) {
    const Ros2Parameter* p = Find(params, g.name);
    ASSERT_NE(p, nullptr) << g.name;
    EXPECT_EQ(p->type, Ros2Parameter::Type::kDoubleArray) << g.name;
    EXPECT_EQ(p->numbers, std::vector<double>(g.values.begin(), g.values.end())) << g.name;
    EXPECT_TRUE(p->doc.ends_with(", per channel [x_a, y_a, x_c, y_c]")) << p->doc;
  }
  std::set<std::string> names;
  for (const Ros2Parameter& p : params) EXPECT_TRUE(names.insert(p.name).second) << p.name;
}

TEST(GainExportTest, EveryModelParameterIsARos2ParameterWithTheNominalValue) {
  const GainExportOptions options = Options();
  const std::vector<Ros2Parameter> params = Ros2Parameters(GainSet{}, options);
  for (const auto& field : kModelParameters) {
    const ModelParameterInfo& info = field.info;
    const Ros2Parameter* p = Find(params, "model." + std::string(info.key));
    ASSERT_NE(p, nullptr) << info.key;
    const std::size_t k = info.IsComponent() ? static_cast<std::size_t>(info.component) : 0;
    ASSERT_LT(k, p->numbers.size()) << info.key;
    EXPECT_EQ(p->numbers[k], field.Of(options.nominal)) << info.name;
    EXPECT_EQ(p->type,
              info.IsComponent() ? Ros2Parameter::Type::kDoubleArray : Ros2Parameter::Type::kDouble)
        << info.name;
    EXPECT_TRUE(p->doc.starts_with("[")) << p->doc;
    EXPECT_TRUE(p->doc.ends_with("] " + std::string(info.description))) << p->doc;
  }
}

TEST(GainExportTest, Ros2YamlWritesEveryNumberInItsShortestRoundTripForm) {
  const ControllerConfig c = DistinctGains();
  const GainSet gains{c, {}, ""};
  const GainExportOptions options = Options();
  ASSERT_FALSE(IsShortestForm("0.33333333333333331", 1.0 / 3.0));  // the checker can fail
  ASSERT_TRUE(IsShortestForm("0.3333333333333333", 1.0 / 3.0));
  const YAML::Node root = YAML::Load(ExportRos2Yaml(gains, options));
  const YAML::Node yaml = root[options.node_name]["ros__parameters"];
  ASSERT_TRUE(yaml.IsMap());
  int checked = 0;
  for (const Ros2Parameter& p : Ros2Parameters(gains, options)) {
    const bool is_double = p.type == Ros2Parameter::Type::kDouble;
    if (!is_double && p.type != Ros2Parameter::Type::kDoubleArray) continue;
    const YAML::Node v = yaml[p.name];
    ASSERT_EQ(is_double ? 1u : v.size(), p.numbers.size()) << p.name;
    for (std::size_t i = 0; i < p.numbers.size(); ++i) {
      const std::string text = is_double ? v.Scalar() : v[i].Scalar();
      if (text == ".inf") continue;  // no torque limit
      EXPECT_TRUE(IsShortestForm(text, p.numbers[i])) << p.name << "[" << i << "] = " << text;
      EXPECT_NE(text.find_first_of(".e"), std::string::npos) << p.name << " = " << text;
      ++checked;
    }
  }
  EXPECT_GE(checked, 22 * 4 + static_cast<int>(kModelParameters.size()));
}

TEST(GainExportTest, Ros2YamlQuotesStringsSoTheyReadBackUnchanged) {
  GainExportOptions options = Options();
  options.source = "dir \"q\"\\gains\t1.json";
  const std::string text = ExportRos2Yaml(GainSet{}, options);
  EXPECT_NE(text.find("gain_set.source: \"dir \\\"q\\\"\\\\gains\\x091.json\"\n"),
            std::string::npos)
      << text;
  const YAML::Node yaml = YAML::Load(text)[options.node_name]["ros__parameters"];
  EXPECT_EQ(yaml["gain_set.source"].as<std::string>(), options.source);
}

// The number after "<lhs> = " in `text` (up to the ';'), or "" if the line is not there.
std::string CppValue(const std::string& text, const std::string& lhs) {
  const std::string key = "\n  " + lhs + " = ";
  const std::size_t at = text.find(key);
  if (at == std::string::npos) return {};
  const std::size_t start = at + key.size();
  return text.substr(start, text.find(';', start) - start);
}

TEST(GainExportTest, CppHeaderAssignsEveryPerChannelGainAndModelParameterOnce) {
  const ControllerConfig c = DistinctGains();
  const GainExportOptions options = Options();
  const std::string text = ExportCppHeader(GainSet{c, {}, ""}, options);
  for (const ChannelGain& g : ExpectedChannelGains(c)) {
    for (std::size_t i = 0; i < 4; ++i) {
      std::string lhs = "g." + g.cpp;
      lhs.replace(lhs.find("{}"), 2, std::to_string(i));
      const std::string value = CppValue(text, lhs);
      ASSERT_FALSE(value.empty()) << lhs;
      EXPECT_TRUE(IsShortestForm(value, g.values[i])) << lhs << " = " << value;
      EXPECT_EQ(text.find("\n  " + lhs + " = ", text.find("\n  " + lhs + " = ") + 1),
                std::string::npos)
          << lhs << " assigned twice";
    }
  }
  for (const auto& field : kModelParameters) {
    const ModelParameterInfo& info = field.info;
    std::string lhs = "m." + std::string(info.key);
    if (info.IsComponent()) lhs += "[" + std::to_string(info.component) + "]";
    const std::string value = CppValue(text, lhs);
    ASSERT_FALSE(value.empty()) << lhs;
    EXPECT_TRUE(IsShortestForm(value, field.Of(options.nominal))) << lhs << " = " << value;
  }
}

TEST(GainExportTest, FeedforwardIsExplicitInEveryFormatAndOffKeepsTheHash) {
  for (const bool on : {false, true}) {
    ControllerConfig c = DistinctGains();
    c.feedforward = on;
    const GainSet g{c, json::object(), ""};
    const json exported = json::parse(ExportJson(g, Options()));
    EXPECT_EQ(exported.at("controller").at("feedforward"), on);
    const std::string header = ExportCppHeader(g, Options());
    EXPECT_NE(header.find(std::string("\n  g.feedforward = ") + (on ? "true;" : "false;")),
              std::string::npos);
    const YAML::Node params =
        YAML::Load(ExportRos2Yaml(g, Options()))["adrc_controller"]["ros__parameters"];
    EXPECT_EQ(params["feedforward"].as<bool>(), on);
    // Read back, the export is the same gain set with the same hash.
    EXPECT_EQ(GainSetHash(GainSetFromJson(exported, "export").controller), GainSetHash(c));
  }
  // Off: the canonical controller JSON has no key, so gain sets from before the flag keep
  // their hash; on: the hash changes.
  ControllerConfig off = DistinctGains(), on = off;
  on.feedforward = true;
  EXPECT_FALSE(ControllerToJson(off).contains("feedforward"));
  EXPECT_NE(GainSetHash(on), GainSetHash(off));
}

TEST(GainExportTest, MissingControllerFieldsListsWhatEachKindNeeds) {
  const json empty = {{"controller", json::object()}};
  const std::vector<std::string> common = {"$.controller.name", "$.controller.sample_time",
                                           "$.controller.linearization"};
  auto with = [&common](std::vector<std::string> more) {
    std::vector<std::string> all = common;
    all.insert(all.end(), more.begin(), more.end());
    return all;
  };
  EXPECT_EQ(MissingControllerFields(empty, ControllerKind::kFuzzyAdrc),
            with({"$.controller.adrc"}));
  EXPECT_EQ(MissingControllerFields(empty, ControllerKind::kLadrc), with({"$.controller.ladrc"}));
  EXPECT_EQ(MissingControllerFields(empty, ControllerKind::kCtcPd), with({"$.controller.ctc_pd"}));
  EXPECT_EQ(MissingControllerFields(json::object(), ControllerKind::kAdrc),
            std::vector<std::string>{"$.controller"});

  // Inside present sections, every leaf, in the gain table's order.
  const json partial = {{"controller",
                         {{"name", "fuzzy-adrc"},
                          {"sample_time", 0.001},
                          {"linearization", {{"dls_threshold", 0.01}}},
                          {"adrc", {{"eso", json::object()}, {"fuzzy", {{"kb1", 1.0}}}}},
                          {"ladrc", json::object()}}}};
  EXPECT_EQ(
      MissingControllerFields(partial, ControllerKind::kFuzzyAdrc),
      (std::vector<std::string>{
          "$.controller.linearization.dls_max_damping", "$.controller.adrc.eso.gamma1",
          "$.controller.adrc.eso.gamma2", "$.controller.adrc.eso.gamma3",
          "$.controller.adrc.eso.eta1", "$.controller.adrc.eso.eta2", "$.controller.adrc.feedback",
          "$.controller.adrc.fuzzy.ke", "$.controller.adrc.fuzzy.kec",
          "$.controller.adrc.fuzzy.kb2", "$.controller.adrc.fuzzy.input_shape",
          "$.controller.adrc.fuzzy.output_shape", "$.controller.adrc.rules"}));
  EXPECT_EQ(MissingControllerFields(partial, ControllerKind::kLadrc),
            (std::vector<std::string>{"$.controller.linearization.dls_max_damping",
                                      "$.controller.ladrc.omega_o", "$.controller.ladrc.omega_c",
                                      "$.controller.ladrc.b0"}));
}

}  // namespace
}  // namespace adrc
