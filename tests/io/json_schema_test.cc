// The JSON Schemas in schema/ (docs/deployment.md#json-schemas) against the files adrc reads and
// writes: every shipped scenario, the fully resolved scenarios adrc writes, the gain sets adrc
// writes (GainSetToJson, `adrc export --format json`) validate; files adrc rejects for
// structural reasons (tests/data/bad_scenarios, broken gain sets) fail the schema too.
//
// Debian 12 has no C++ JSON-Schema validator, so this file has a small one for exactly the
// draft-07 keywords the schemas use: type, properties, required, additionalProperties, items,
// minItems, maxItems, uniqueItems, minimum, maximum, exclusiveMinimum, exclusiveMaximum, enum,
// oneOf, anyOf, allOf and $ref (same document "#/…" or a sibling file "file.json#/…"); the
// annotations $schema, $id, title, description and definitions are skipped. Any other keyword
// makes validation fail, so the schemas cannot silently rely on something untested here.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "src/io/export/gain_export.h"
#include "src/io/inputs/gain_set_json.h"
#include "src/io/inputs/scenario_json.h"
#include "src/io/json/json_reader.h"
#include "src/sim/scenario.h"

namespace adrc {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path SourceDir() { return fs::path(ADRC_SOURCE_DIR); }

json ReadJsonFile(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return json::parse(ss.str());
}

class SchemaValidator {
 public:
  explicit SchemaValidator(fs::path dir) : dir_(std::move(dir)) {}

  /// Errors ("<instance path>: <what>"), empty if `instance` is valid against `file`.
  std::vector<std::string> Validate(const json& instance, const std::string& file) {
    std::vector<std::string> errors;
    Check(instance, Load(file), file, "$", &errors);
    return errors;
  }

  /// Keywords used anywhere in `file` (including unused definitions) that this validator does
  /// not implement.
  std::vector<std::string> UnsupportedKeywords(const std::string& file) {
    std::vector<std::string> out;
    ScanKeywords(Load(file), file + "#", &out);
    return out;
  }

 private:
  const json& Load(const std::string& file) {
    auto it = documents_.find(file);
    if (it == documents_.end()) it = documents_.emplace(file, ReadJsonFile(dir_ / file)).first;
    return it->second;
  }

  static bool IsSchemaMap(const std::string& key) {
    return key == "properties" || key == "definitions";
  }

  void ScanKeywords(const json& schema, const std::string& where, std::vector<std::string>* out) {
    static const std::set<std::string> kKnown = {"$schema",
                                                 "$id",
                                                 "title",
                                                 "description",
                                                 "definitions",
                                                 "$ref",
                                                 "type",
                                                 "properties",
                                                 "required",
                                                 "additionalProperties",
                                                 "items",
                                                 "minItems",
                                                 "maxItems",
                                                 "uniqueItems",
                                                 "minimum",
                                                 "maximum",
                                                 "exclusiveMinimum",
                                                 "exclusiveMaximum",
                                                 "enum",
                                                 "oneOf",
                                                 "anyOf",
                                                 "allOf"};
    if (!schema.is_object()) return;
    for (const auto& [key, value] : schema.items()) {
      if (!kKnown.count(key)) out->push_back(where + "/" + key);
      if (IsSchemaMap(key)) {
        for (const auto& [name, sub] : value.items())
          ScanKeywords(sub, where + "/" + key + "/" + name, out);
      } else if (key == "items" || key == "additionalProperties") {
        ScanKeywords(value, where + "/" + key, out);
      } else if (key == "oneOf" || key == "anyOf" || key == "allOf") {
        for (std::size_t i = 0; i < value.size(); ++i) {
          ScanKeywords(value[i], where + "/" + key + "/" + std::to_string(i), out);
        }
      }
    }
  }

  // Resolves "#/a/b" in `file` or "other.json#/a/b"; updates *file to the target document.
  const json& Resolve(const std::string& ref, std::string* file) {
    const std::size_t hash = ref.find('#');
    if (hash != 0) *file = ref.substr(0, hash == std::string::npos ? ref.size() : hash);
    const std::string pointer = hash == std::string::npos ? "" : ref.substr(hash + 1);
    const json& doc = Load(*file);
    return pointer.empty() ? doc : doc.at(json::json_pointer(pointer));
  }

  static bool HasType(const json& v, const std::string& type) {
    if (type == "object") return v.is_object();
    if (type == "array") return v.is_array();
    if (type == "string") return v.is_string();
    if (type == "boolean") return v.is_boolean();
    if (type == "null") return v.is_null();
    if (type == "number") return v.is_number();
    if (type == "integer") {
      return v.is_number_integer() ||
             (v.is_number_float() && std::floor(v.get<double>()) == v.get<double>());
    }
    return false;
  }

  void Check(const json& v, const json& s, const std::string& file, const std::string& path,
             std::vector<std::string>* errors) {
    if (s.is_boolean()) {
      if (!s.get<bool>()) errors->push_back(path + ": not allowed");
      return;
    }
    if (s.contains("$ref")) {
      std::string target_file = file;
      const json& target = Resolve(s.at("$ref").get<std::string>(), &target_file);
      Check(v, target, target_file, path, errors);
      return;  // draft-07: siblings of $ref are ignored
    }
    for (const auto& [key, value] : s.items()) {
      if (key == "type") {
        bool ok = false;
        if (value.is_string()) {
          ok = HasType(v, value.get<std::string>());
        } else {
          for (const json& t : value) ok = ok || HasType(v, t.get<std::string>());
        }
        if (!ok) errors->push_back(path + ": must be of type " + value.dump());
      } else if (key == "enum") {
        bool ok = false;
        for (const json& e : value) ok = ok || e == v;
        if (!ok) errors->push_back(path + ": must be one of " + value.dump());
      } else if (key == "minimum" || key == "maximum" || key == "exclusiveMinimum" ||
                 key == "exclusiveMaximum") {
        if (!v.is_number()) continue;
        const double x = v.get<double>(), b = value.get<double>();
        const bool ok = key == "minimum"            ? x >= b
                        : key == "maximum"          ? x <= b
                        : key == "exclusiveMinimum" ? x > b
                                                    : x < b;
        if (!ok)
          errors->push_back(path + ": " + v.dump() + " violates " + key + " " + value.dump());
      } else if (key == "properties") {
        if (!v.is_object()) continue;
        for (const auto& [name, sub] : value.items()) {
          if (v.contains(name)) Check(v.at(name), sub, file, JsonKeyPath(path, name), errors);
        }
      } else if (key == "required") {
        if (!v.is_object()) continue;
        for (const json& name : value) {
          if (!v.contains(name.get<std::string>())) {
            errors->push_back(path + ": missing required property " + name.dump());
          }
        }
      } else if (key == "additionalProperties") {
        if (!v.is_object()) continue;
        const json empty = json::object();
        const json& props = s.contains("properties") ? s.at("properties") : empty;
        for (const auto& [name, sub] : v.items()) {
          if (props.contains(name)) continue;
          Check(sub, value, file, JsonKeyPath(path, name), errors);
        }
      } else if (key == "items") {
        if (!v.is_array()) continue;
        for (std::size_t i = 0; i < v.size(); ++i) {
          Check(v[i], value, file, path + "[" + std::to_string(i) + "]", errors);
        }
      } else if (key == "minItems" || key == "maxItems") {
        if (!v.is_array()) continue;
        const std::size_t n = value.get<std::size_t>();
        if (key == "minItems" ? v.size() < n : v.size() > n) {
          errors->push_back(path + ": " + std::to_string(v.size()) + " items violates " + key +
                            " " + value.dump());
        }
      } else if (key == "uniqueItems") {
        if (!v.is_array() || !value.get<bool>()) continue;
        for (std::size_t i = 0; i < v.size(); ++i) {
          for (std::size_t j = i + 1; j < v.size(); ++j) {
            if (v[i] == v[j])
              errors->push_back(path + ": items " + std::to_string(i) + " and " +
                                std::to_string(j) + " are equal");
          }
        }
      } else if (key == "oneOf" || key == "anyOf" || key == "allOf") {
        int passed = 0;
        std::vector<std::string> branch_errors;
        for (const json& sub : value) {
          std::vector<std::string> e;
          Check(v, sub, file, path, &e);
          if (e.empty()) ++passed;
          branch_errors.insert(branch_errors.end(), e.begin(), e.end());
        }
        const int n = static_cast<int>(value.size());
        const bool ok = key == "oneOf" ? passed == 1 : key == "anyOf" ? passed >= 1 : passed == n;
        if (!ok) {
          std::string what = path + ": " + key + " failed (" + std::to_string(passed) + " of " +
                             std::to_string(n) + " branches match)";
          if (key == "allOf" || passed == 0) {
            for (const std::string& e : branch_errors) what += "; " + e;
          }
          errors->push_back(what);
        }
      }
      // Annotations ($schema, $id, title, description, definitions) need no check.
    }
  }

  fs::path dir_;
  std::map<std::string, json> documents_;
};

constexpr const char* kScenarioSchema = "adrc.scenario-1.schema.json";
constexpr const char* kGainsSchema = "adrc.gains-1.schema.json";
constexpr const char* kControllerSchema = "adrc.controller-1.schema.json";

std::string Join(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

SchemaValidator MakeValidator() { return SchemaValidator(SourceDir() / "schema"); }

TEST(JsonSchemaTest, SchemasUseOnlyTheImplementedKeywords) {
  SchemaValidator v = MakeValidator();
  for (const char* file : {kScenarioSchema, kGainsSchema, kControllerSchema}) {
    EXPECT_EQ(Join(v.UnsupportedKeywords(file)), "") << file;
    const json schema = ReadJsonFile(SourceDir() / "schema" / file);
    EXPECT_EQ(schema.at("$schema"), "http://json-schema.org/draft-07/schema#") << file;
    EXPECT_EQ(schema.at("$id"), file);
  }
}

TEST(JsonSchemaTest, ShippedScenariosValidate) {
  SchemaValidator v = MakeValidator();
  int n = 0;
  for (const auto& entry : fs::directory_iterator(SourceDir() / "scenarios")) {
    if (entry.path().extension() != ".json") continue;
    ++n;
    const json j = ReadJsonFile(entry.path());
    EXPECT_EQ(Join(v.Validate(j, kScenarioSchema)), "") << entry.path();
    EXPECT_NO_THROW(LoadScenarioFile(entry.path().string())) << entry.path();
  }
  EXPECT_GE(n, 2);
}

TEST(JsonSchemaTest, ResolvedScenariosAdrcWritesValidate) {
  SchemaValidator v = MakeValidator();
  Scenario paper = PaperScenario();
  EXPECT_EQ(Join(v.Validate(ScenarioToJson(paper), kScenarioSchema)), "");
  // Per-channel arrays, torque limits with a null, every law.
  for (std::size_t k = 0; k < kControllerNames.size(); ++k) {
    Scenario s = paper;
    s.controller.kind = static_cast<ControllerKind>(k);
    s.hardware.actuators.torque_limit = {10.0, 10.0, std::numeric_limits<double>::infinity(), 5.0};
    s.hardware.actuators.lag = {0.002, 0.002, 0.001, 0.001};
    s.hardware.sensors.encoder_counts = {4096, 4096, 16384, 16384};
    s.hardware.sensors.velocity_source = VelocitySource::kEncoder;
    s.hardware.sensors.latency = 0.002;
    s.simulation.failure.heading_change = 1.0;
    s.controller.adrc.feedback[2].b1 = 99.0;
    s.controller.ladrc[1].omega_o = 150.0;
    s.hardware.sensors.q_noise = {1e-4, 1e-4, 0.0, 1e-3, 1e-3};
    EXPECT_EQ(Join(v.Validate(ScenarioToJson(s), kScenarioSchema)), "") << k;
  }
  // A sampled trajectory with inline knots.
  const json sampled = json::parse(R"({"schema": "adrc.scenario/1",
      "trajectory": {"type": "sampled", "knots": [[0, 0.2, 0, 0, 0], [1, 0.3, 0.1, 0.1, 0]]}})");
  EXPECT_EQ(Join(v.Validate(sampled, kScenarioSchema)), "");
  const Scenario loaded = ScenarioFromJson(sampled, "");
  EXPECT_EQ(Join(v.Validate(ScenarioToJson(loaded), kScenarioSchema)), "");
}

ControllerConfig NonDefaultConfig(ControllerKind kind) {
  ControllerConfig c;
  c.kind = kind;
  for (std::size_t i = 0; i < 4; ++i) {
    c.adrc.fuzzy[i].ke = 800.0 + 10.0 * static_cast<double>(i);
    c.ctc_pd[i].kd = 40.0 + static_cast<double>(i);
  }
  c.adrc.rules.delta_b1[1][2] = -3;
  return c;
}

TEST(JsonSchemaTest, GainSetsAdrcWritesValidate) {
  SchemaValidator v = MakeValidator();
  for (std::size_t k = 0; k < kControllerNames.size(); ++k) {
    GainSet g;
    g.controller = NonDefaultConfig(static_cast<ControllerKind>(k));
    g.provenance = {{"tool", "test"}};
    const json written = GainSetToJson(g);
    EXPECT_EQ(Join(v.Validate(written, kGainsSchema)), "") << kControllerNames[k];
    // The export's canonical form (with provenance.export) too, and it reads back complete.
    const json exported = json::parse(ExportJson(g, GainExportOptions{}));
    EXPECT_EQ(Join(v.Validate(exported, kGainsSchema)), "") << kControllerNames[k];
    EXPECT_NO_THROW(GainSetFromJsonComplete(exported, "exported"));
    // A bare controller object against the controller schema.
    EXPECT_EQ(Join(v.Validate(written.at("controller"), kControllerSchema)), "");
  }
  // The minimal hand-written form of docs/output-format.md.
  const json minimal = json::parse(R"({"schema": "adrc.gains/1",
      "controller": {"name": "fuzzy-adrc", "sample_time": 0.001,
                     "adrc": {"feedback": {"b1": 150, "b2": 36}, "fuzzy": {"kb1": 75}}},
      "provenance": {"scenario": "scenarios/paper.json", "note": "hand-tuned"}})");
  EXPECT_EQ(Join(v.Validate(minimal, kGainsSchema)), "");
}

TEST(JsonSchemaTest, BrokenGainSetsFailTheSchemaAsAdrcRefusesThem) {
  SchemaValidator v = MakeValidator();
  GainSet g;
  g.controller = NonDefaultConfig(ControllerKind::kFuzzyAdrc);
  const json good = GainSetToJson(g);
  struct Bad {
    const char* what;
    void (*edit)(json*);
  };
  const Bad cases[] = {
      {"unknown schema version", [](json* j) { (*j)["schema"] = "adrc.gains/2"; }},
      {"missing schema", [](json* j) { j->erase("schema"); }},
      {"missing controller name", [](json* j) { (*j)["controller"].erase("name"); }},
      {"unknown controller", [](json* j) { (*j)["controller"]["name"] = "pid"; }},
      {"string for a number", [](json* j) { (*j)["controller"]["adrc"]["eso"]["gamma1"] = "100"; }},
      {"theta out of range",
       [](json* j) { (*j)["controller"]["adrc"]["feedback"]["theta1"] = 1.0; }},
      {"per-channel array of 3",
       [](json* j) {
         (*j)["controller"]["ladrc"]["b0"] = json::array({1, 1, 1});
       }},
      {"unknown key", [](json* j) { (*j)["controller"]["adrc"]["fuzzy"]["kb3"] = 1; }},
      {"bad rule term",
       [](json* j) { (*j)["controller"]["adrc"]["rules"]["delta_b2"][3][3] = "XX"; }},
      {"rule index out of range",
       [](json* j) { (*j)["controller"]["adrc"]["rules"]["delta_b1"][0][0] = 4; }},
      {"negative torque limit",
       [](json* j) { (*j)["controller"]["linearization"]["torque_limit"] = -1; }},
      {"provenance not an object", [](json* j) { (*j)["provenance"] = "x"; }},
      {"unknown top-level key", [](json* j) { (*j)["gains"] = json::object(); }},
  };
  for (const Bad& bad : cases) {
    json j = good;
    bad.edit(&j);
    EXPECT_FALSE(v.Validate(j, kGainsSchema).empty()) << bad.what;
    EXPECT_THROW(GainSetFromJson(j, "bad"), InputError) << bad.what;
  }
}

TEST(JsonSchemaTest, StructurallyBadScenariosFailTheSchema) {
  // The files of tests/data/bad_scenarios whose fault is structural (type, range, unknown key,
  // length, schema version). The others there are consistency errors only adrc checks (a
  // duration not a multiple of the sample time, a reference out of reach, a missing CSV, …),
  // a duplicate key or a syntax error.
  const char* structural[] = {"bad_rule_term.json",
                              "controller_name_typo.json",
                              "delta_zero.json",
                              "feedforward_not_bool.json",
                              "heading_string.json",
                              "initial_q_scalar.json",
                              "missing_schema.json",
                              "negative_disturbance_amplitude.json",
                              "negative_friction.json",
                              "negative_mass.json",
                              "negative_noise_sigma.json",
                              "nominal_model_zero_length.json",
                              "not_an_object.json",
                              "per_channel_wrong_length.json",
                              "plant_step_zero.json",
                              "section_not_object.json",
                              "smooth_start_negative.json",
                              "seed_negative.json",
                              "theta_out_of_range.json",
                              "torque_limit_negative.json",
                              "unknown_controller.json",
                              "unknown_nested_key_suggestion.json",
                              "unknown_top_level_key.json",
                              "unknown_trajectory_type.json",
                              "wrong_schema_version.json",
                              "wrong_type_string_for_number.json"};
  SchemaValidator v = MakeValidator();
  for (const char* name : structural) {
    const fs::path path = SourceDir() / "tests/data/bad_scenarios" / name;
    ASSERT_TRUE(fs::exists(path)) << path;
    EXPECT_THROW(LoadScenarioFile(path.string()), InputError) << name;
    EXPECT_FALSE(v.Validate(ReadJsonFile(path), kScenarioSchema).empty())
        << name << " passes the schema";
  }
}

}  // namespace
}  // namespace adrc
