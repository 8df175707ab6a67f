// End-to-end tests of `adrc export` (docs/deployment.md), through the built binary
// (ADRC_BINARY):
//   * json: canonical, complete, same gains and hash when read back, idempotent;
//   * cpp-header: compiles alone in a separate translation unit with
//     `c++ -std=c++17 -Wall -Wextra -Werror -pedantic` (the compiler is $CXX or c++), and a
//     program built from it and the runtime library prints exactly the exported values
//     (hex floats) and the torques the workbench's runtime adapter computes;
//   * ros2-yaml: parsed back with yaml-cpp, every documented parameter is there with its type,
//     and the gains rebuilt from the flat parameters equal the originals bit for bit;
//   * fll/fis: one engine per channel; fuzzylite evaluates each on a grid like our scheduler;
//   * bad input (missing field in complete mode, wrong type, unknown schema version, non-finite
//     number, option values) → exit code 2 naming the field, nothing written; never overwrite
//     an existing file without --force.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "adrc_runtime/controller.h"
#include "src/control/fuzzy_gain_scheduler.h"
#include "src/control/runtime_controller_adapter.h"
#include "src/io/export/gain_export.h"
#include "src/io/inputs/controller_json.h"
#include "src/io/inputs/gain_set_json.h"
#include "src/io/inputs/scenario_json.h"
#include "src/model/mobile_manipulator.h"
#include "tests/cli/cli_test_util.h"

namespace adrc {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace cli_test;  // NOLINT(build/namespaces)

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A complete fuzzy-adrc gain set with values that differ per channel and from the defaults.
ControllerConfig TunedConfig(ControllerKind kind = ControllerKind::kFuzzyAdrc) {
  ControllerConfig c;
  c.kind = kind;
  c.sample_time = 0.001;
  c.feedforward = true;
  c.linearization.dls_threshold = 0.012;
  c.linearization.dls_max_damping = 0.0095;
  c.linearization.torque_limit = {20.0, 20.0, std::numeric_limits<double>::infinity(), 7.5};
  for (std::size_t i = 0; i < 4; ++i) {
    const double f = 1.0 + 0.125 * static_cast<double>(i);
    c.adrc.eso[i].gamma1 = 100.0 * f;
    c.adrc.eso[i].gamma3 = 40000.0 / f;
    c.adrc.feedback[i].b1 = 132.0 * f + 0.1;
    c.adrc.feedback[i].theta1 = 0.7 + 0.01 * static_cast<double>(i);
    c.adrc.feedback[i].delta2 = 0.02 * f;
    c.adrc.fuzzy[i].ke = 900.0 * f;
    c.adrc.fuzzy[i].kec = 90.0 / f;
    c.adrc.fuzzy[i].kb1 = 60.0 + static_cast<double>(i);
    c.adrc.fuzzy[i].kb2 = 15.0 - static_cast<double>(i);
    c.adrc.fuzzy[i].input_shape = 1.0 + 0.2 * static_cast<double>(i);
    c.adrc.fuzzy[i].output_shape = 0.8 + 0.1 * static_cast<double>(i);
    c.ladrc[i].omega_o = 180.0 + static_cast<double>(i);
    c.ladrc[i].b0 = 1.0 / 3.0 + static_cast<double>(i);
    c.ctc_pd[i].kp = 600.0 + static_cast<double>(i);
  }
  c.adrc.rules.delta_b1[0][6] = -3;
  c.adrc.rules.delta_b2[5][1] = 3;
  EXPECT_EQ(ValidateControllerConfig(c), "");
  return c;
}

fs::path WriteGainSet(const TempDir& dir, const std::string& name, const ControllerConfig& c) {
  GainSet g;
  g.controller = c;
  g.provenance = {{"tool", "adrc tune"}, {"note", "export test"}};
  const fs::path path = dir / name;
  WriteFile(path, GainSetToJson(g).dump(2));
  return path;
}

// ---- help, usage ----

TEST(ExportCliTest, HelpListsTheFormatsAndOptions) {
  const TempDir dir;
  const CommandResult r = RunAdrc(dir, "export --help");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, {"gains", "--format", "--out", "--force", "--node-name", "--scenario",
                               "--channel", "cpp-header", "ros2-yaml", "fll"}));
  const CommandResult top = RunAdrc(dir, "--help");
  EXPECT_TRUE(Contains(top.out, {"export"}));
}

TEST(ExportCliTest, UnknownFormatIsAUsageError) {
  const TempDir dir;
  const fs::path gains = WriteGainSet(dir, "g.json", TunedConfig());
  const CommandResult r = RunAdrc(dir, "export " + Quote(gains) + " --format xml");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const CommandResult r2 = RunAdrc(dir, "export " + Quote(gains) + " --format fll");
  EXPECT_EQ(r2.exit_code, 1) << "fll to stdout needs --channel: " << r2.err;
  EXPECT_TRUE(Contains(r2.err, {"--channel"}));
}

// ---- json ----

TEST(ExportCliTest, JsonIsCanonicalCompleteAndIdempotent) {
  const TempDir dir;
  const ControllerConfig config = TunedConfig();
  const fs::path gains = WriteGainSet(dir, "g.json", config);
  const fs::path out = dir / "canonical.json";
  const CommandResult r =
      RunAdrc(dir, "export " + Quote(gains) + " --format json --out " + Quote(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, {"wrote", out.string(), GainSetHash(config)}));
  const json j = json::parse(ReadFile(out));
  EXPECT_EQ(j.at("schema"), "adrc.gains/1");
  EXPECT_EQ(j.at("provenance").at("tool"), "adrc tune");  // the input's provenance is kept
  EXPECT_EQ(j.at("provenance").at("export").at("gains_hash"), GainSetHash(config));
  EXPECT_EQ(j.at("provenance").at("export").at("tool"), "adrc export");
  const GainSet back = GainSetFromJsonComplete(j, out.string());
  EXPECT_EQ(ControllerToJson(back.controller), ControllerToJson(config));
  EXPECT_EQ(GainSetHash(back.controller), GainSetHash(config));
  // Exporting the export gives the same controller bytes and hash.
  const CommandResult r2 = RunAdrc(dir, "export " + Quote(out) + " --format json");
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  const json j2 = json::parse(r2.out);
  EXPECT_EQ(j2.at("controller").dump(), j.at("controller").dump());
  EXPECT_EQ(j2.at("provenance").at("export").at("gains_hash"), GainSetHash(config));
}

// ---- cpp-header ----

std::string Compiler() {
  const char* cxx = std::getenv("CXX");
  return (cxx != nullptr && *cxx != '\0') ? cxx : "c++";
}

// The program that includes the generated header: prints every value as a hex float, then the
// runtime's torques for a few fixed states.
constexpr const char* kHeaderProgram = R"(#include <cstdio>

#include "adrc_runtime/controller.h"
#include "exported_gains.h"

static_assert(test_ns::kGains.sample_time > 0.0, "the gains are usable in constant expressions");
static_assert(test_ns::kRuntimeApiVersion == adrc_runtime::kApiVersion, "api");

int main() {
  const adrc_runtime::Gains& g = test_ns::kGains;
  const adrc_runtime::ModelParams& m = test_ns::kNominalModel;
  std::printf("schema %s\nhash %s\nname %s\nkind %d\n", test_ns::kGainSetSchema,
              test_ns::kGainSetHash, test_ns::kControllerName, static_cast<int>(g.kind));
  std::printf("sample_time %a\n", g.sample_time);
  std::printf("feedforward %d\n", g.feedforward ? 1 : 0);
  std::printf("dls_threshold %a\ndls_max_damping %a\n", g.linearization.dls_threshold,
              g.linearization.dls_max_damping);
  for (int i = 0; i < 4; ++i) {
    std::printf("torque_limit %d %a\n", i, g.linearization.torque_limit[i]);
    const adrc_runtime::EsoGains& e = g.eso[i];
    std::printf("eso %d %a %a %a %a %a\n", i, e.gamma1, e.gamma2, e.gamma3, e.eta1, e.eta2);
    const adrc_runtime::FeedbackGains& f = g.feedback[i];
    std::printf("feedback %d %a %a %a %a %a %a\n", i, f.b1, f.b2, f.theta1, f.delta1, f.theta2,
                f.delta2);
    const adrc_runtime::FuzzyParams& z = g.fuzzy[i];
    std::printf("fuzzy %d %a %a %a %a %a %a\n", i, z.ke, z.kec, z.kb1, z.kb2, z.input_shape,
                z.output_shape);
    std::printf("ladrc %d %a %a %a\n", i, g.ladrc[i].omega_o, g.ladrc[i].omega_c, g.ladrc[i].b0);
    std::printf("ctc_pd %d %a %a\n", i, g.ctc_pd[i].kp, g.ctc_pd[i].kd);
  }
  for (int i = 0; i < 7; ++i) {
    for (int k = 0; k < 7; ++k) {
      std::printf("rule %d %d %d %d\n", i, k, g.rules_delta_b1[i][k], g.rules_delta_b2[i][k]);
    }
  }
  std::printf("model %a %a %a %a %a %a %a %a %a %a %a %a\n", m.m0, m.m1, m.m2, m.l1, m.l2, m.J0,
              m.J1, m.J2, m.r, m.b, m.d, m.g);
  for (int i = 0; i < 4; ++i) std::printf("viscous %d %a\n", i, m.viscous[i]);
  adrc_runtime::Controller controller;
  const adrc_runtime::Status status = controller.Configure(g, m);
  std::printf("status %d %s\n", static_cast<int>(status), adrc_runtime::StatusMessage(status));
  adrc_runtime::Measurement x;
  x.q = {0.01, -0.02, 0.1, 0.4, 0.6};
  x.v = {0.5, 0.6, -0.1, 0.05};
  controller.Reset(x);
  adrc_runtime::Reference ref;
  for (int n = 0; n < 5; ++n) {
    ref.position = {0.3 + 0.001 * n, 0.1, 0.01 * n, -0.002};
    ref.velocity = {0.5, 0.0, 0.5, 0.0};
    const auto tau = controller.Step(x, ref);
    std::printf("torque %d %a %a %a %a\n", n, tau[0], tau[1], tau[2], tau[3]);
    x.q[3] += 0.001;
  }
  return 0;
}
)";

double Hex(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

TEST(ExportCliTest, CppHeaderCompilesStandaloneAndCarriesTheSameValues) {
  const TempDir dir;
  const ControllerConfig config = TunedConfig();
  const fs::path gains = WriteGainSet(dir, "g.json", config);
  const fs::path header = dir / "exported_gains.h";
  // The robot's torque limits come from its scenario (a gain set has none).
  json robot = json::parse(ReadFile(SourceDir() / "scenarios/paper.json"));
  robot["plant"]["actuators"] = {{"torque_limit", {20.0, 20.0, nullptr, 7.5}}};
  WriteFile(dir / "robot.json", robot.dump());
  const CommandResult r =
      RunAdrc(dir, "export " + Quote(gains) + " --format cpp-header --namespace test_ns --out " +
                       Quote(header) + " --scenario " + Quote(dir / "robot.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = ReadFile(header);
  EXPECT_TRUE(Contains(
      text, {"kGainSetHash = \"" + GainSetHash(config) + "\"", "kGainSetSchema = \"adrc.gains/1\"",
             "kExporterVersion", "static_assert(adrc_runtime::kApiVersion == 1",
             "inline constexpr adrc_runtime::Gains kGains"}));
  const std::string include =
      " -I" + Quote(SourceDir() / "runtime/include") + " -I" + Quote(dir.path());
  const std::string strict = " -std=c++17 -Wall -Wextra -Werror -pedantic";
  // 1. The header alone, as its own translation unit.
  WriteFile(dir / "only_header.cc", "#include \"exported_gains.h\"\n");
  const CommandResult syntax = RunShell(
      dir, Compiler() + strict + include + " -fsyntax-only " + Quote(dir / "only_header.cc"));
  ASSERT_EQ(syntax.exit_code, 0) << syntax.err;
  // 2. A program using it with the runtime library.
  WriteFile(dir / "main.cc", kHeaderProgram);
  const fs::path exe = dir / "print_gains";
  const CommandResult build = RunShell(
      dir, Compiler() + strict + " -O2" + include + " " + Quote(dir / "main.cc") + " " +
               Quote(SourceDir() / "runtime/src/controller_configure.cc") + " " +
               Quote(SourceDir() / "runtime/src/controller_step.cc") + " -o " + Quote(exe));
  ASSERT_EQ(build.exit_code, 0) << build.err;
  const CommandResult run = RunShell(dir, Quote(exe));
  ASSERT_EQ(run.exit_code, 0) << run.err;

  // Expected values from the same gain set through the workbench's conversion.
  const adrc_runtime::Gains g = ToRuntimeGains(config);
  const adrc_runtime::ModelParams m{};
  std::vector<std::string> lines;
  {
    std::istringstream in(run.out);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
  }
  std::size_t n = 0;
  auto next = [&](const std::string& key) -> std::vector<std::string> {
    EXPECT_LT(n, lines.size());
    if (n >= lines.size()) return {};
    std::istringstream ls(lines[n++]);
    std::vector<std::string> words;
    for (std::string w; ls >> w;) words.push_back(w);
    EXPECT_FALSE(words.empty());
    EXPECT_EQ(words.empty() ? "" : words[0], key);
    return words;
  };
  auto expect = [](const std::string& hex, double value, const std::string& what) {
    EXPECT_TRUE(SameBits(Hex(hex), value)) << what << ": header " << hex << " expected " << value;
  };
  EXPECT_EQ(next("schema").at(1), "adrc.gains/1");
  EXPECT_EQ(next("hash").at(1), GainSetHash(config));
  EXPECT_EQ(next("name").at(1), "fuzzy-adrc");
  EXPECT_EQ(next("kind").at(1), "0");
  expect(next("sample_time").at(1), g.sample_time, "sample_time");
  EXPECT_EQ(next("feedforward").at(1), g.feedforward ? "1" : "0");
  EXPECT_TRUE(g.feedforward);
  expect(next("dls_threshold").at(1), g.linearization.dls_threshold, "dls_threshold");
  expect(next("dls_max_damping").at(1), g.linearization.dls_max_damping, "dls_max_damping");
  for (std::size_t i = 0; i < 4; ++i) {
    expect(next("torque_limit").at(2), g.linearization.torque_limit[i], "torque_limit");
    auto e = next("eso");
    const double eso[] = {g.eso[i].gamma1, g.eso[i].gamma2, g.eso[i].gamma3, g.eso[i].eta1,
                          g.eso[i].eta2};
    for (std::size_t k = 0; k < 5; ++k) expect(e.at(2 + k), eso[k], "eso");
    auto f = next("feedback");
    const double fb[] = {g.feedback[i].b1,     g.feedback[i].b2,     g.feedback[i].theta1,
                         g.feedback[i].delta1, g.feedback[i].theta2, g.feedback[i].delta2};
    for (std::size_t k = 0; k < 6; ++k) expect(f.at(2 + k), fb[k], "feedback");
    auto z = next("fuzzy");
    const double fz[] = {g.fuzzy[i].ke,  g.fuzzy[i].kec,         g.fuzzy[i].kb1,
                         g.fuzzy[i].kb2, g.fuzzy[i].input_shape, g.fuzzy[i].output_shape};
    for (std::size_t k = 0; k < 6; ++k) expect(z.at(2 + k), fz[k], "fuzzy");
    auto l = next("ladrc");
    expect(l.at(2), g.ladrc[i].omega_o, "omega_o");
    expect(l.at(3), g.ladrc[i].omega_c, "omega_c");
    expect(l.at(4), g.ladrc[i].b0, "b0");
    auto p = next("ctc_pd");
    expect(p.at(2), g.ctc_pd[i].kp, "kp");
    expect(p.at(3), g.ctc_pd[i].kd, "kd");
  }
  for (std::size_t i = 0; i < 7; ++i) {
    for (std::size_t k = 0; k < 7; ++k) {
      auto rule = next("rule");
      EXPECT_EQ(std::stoi(rule.at(3)), g.rules_delta_b1[i][k]);
      EXPECT_EQ(std::stoi(rule.at(4)), g.rules_delta_b2[i][k]);
    }
  }
  auto model = next("model");
  const double mv[] = {m.m0, m.m1, m.m2, m.l1, m.l2, m.J0, m.J1, m.J2, m.r, m.b, m.d, m.g};
  for (std::size_t k = 0; k < 12; ++k) expect(model.at(1 + k), mv[k], "model");
  for (std::size_t i = 0; i < 4; ++i) expect(next("viscous").at(2), m.viscous[i], "viscous");
  EXPECT_EQ(next("status").at(1), "0");
  // The same torques as the runtime inside the workbench (same code, separate build).
  adrc_runtime::Controller controller;
  ASSERT_EQ(controller.Configure(g, m), adrc_runtime::Status::kOk);
  adrc_runtime::Measurement x;
  x.q = {0.01, -0.02, 0.1, 0.4, 0.6};
  x.v = {0.5, 0.6, -0.1, 0.05};
  controller.Reset(x);
  adrc_runtime::Reference ref;
  for (int step = 0; step < 5; ++step) {
    ref.position = {0.3 + 0.001 * step, 0.1, 0.01 * step, -0.002};
    ref.velocity = {0.5, 0.0, 0.5, 0.0};
    const auto tau = controller.Step(x, ref);
    auto t = next("torque");
    for (std::size_t k = 0; k < 4; ++k) {
      const double got = Hex(t.at(2 + k));
      EXPECT_NEAR(got, tau[k], 1e-12 * std::max(1.0, std::abs(tau[k]))) << step << " " << k;
    }
    x.q[3] += 0.001;
  }
  EXPECT_EQ(n, lines.size());
}

TEST(ExportCliTest, CppHeaderTakesTheNominalModelFromAScenario) {
  const TempDir dir;
  const fs::path gains = WriteGainSet(dir, "g.json", TunedConfig(ControllerKind::kLadrc));
  json scenario = json::parse(ReadFile(SourceDir() / "scenarios/paper.json"));
  scenario["nominal_model"] = {{"m0", 25.5}, {"viscous", {0.1, 0.1, 0.02, 0.03}}};
  WriteFile(dir / "s.json", scenario.dump());
  const CommandResult r = RunAdrc(
      dir, "export " + Quote(gains) + " --format cpp-header --scenario " + Quote(dir / "s.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(
      r.out, {"m.m0 = 25.5;", "m.viscous[3] = 0.03;", "m.m1 = 8.0;", "nominal_model of", "kLadrc",
              "torque_limit[2] = "
              "std::numeric_limits<double>::infinity();"}));
  for (const char* bad : {"1ns", "a::", "my-ns", "__x"}) {
    const CommandResult b =
        RunAdrc(dir, "export " + Quote(gains) + " --format cpp-header --namespace " +
                         Quote(std::string(bad)));
    EXPECT_EQ(b.exit_code, 2) << bad;
    EXPECT_TRUE(Contains(b.err, {"--namespace"})) << bad;
  }
  const CommandResult nested =
      RunAdrc(dir, "export " + Quote(gains) + " --format cpp-header --namespace robot::gains");
  EXPECT_EQ(nested.exit_code, 0) << nested.err;
  EXPECT_TRUE(Contains(nested.out, {"namespace robot::gains {"}));
}

TEST(ExportCliTest, CppHeaderDefaultsToTheModelTheGainsWereTunedWith) {
  const TempDir dir;
  GainSet g;
  g.controller = TunedConfig(ControllerKind::kAdrc);
  json model = json::parse(ReadFile(SourceDir() / "scenarios/paper.json"))["plant"];
  model["m2"] = 5.25;
  model["viscous"] = {0.1, 0.1, 0.02, 0.03};
  g.provenance = {{"tool", "adrc tune"},
                  {"nominal_model", {{"schema", "adrc.model/1"}, {"model", model}}}};
  const fs::path gains = dir / "g.json";
  WriteFile(gains, GainSetToJson(g).dump(2));
  const CommandResult r = RunAdrc(dir, "export " + Quote(gains) + " --format cpp-header");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, {"m.m2 = 5.25;", "m.viscous[0] = 0.1;", "provenance.nominal_model"}));
  // --model wins over the provenance.
  const CommandResult paper =
      RunAdrc(dir, "export " + Quote(gains) + " --format cpp-header --scenario " +
                       Quote(SourceDir() / "scenarios/paper.json"));
  ASSERT_EQ(paper.exit_code, 0) << paper.err;
  EXPECT_TRUE(Contains(paper.out, {"m.m2 = 4.0;"}));
  // A broken model in the provenance is refused with its path.
  g.provenance["nominal_model"]["model"].erase("J1");
  WriteFile(gains, GainSetToJson(g).dump(2));
  const CommandResult bad = RunAdrc(dir, "export " + Quote(gains) + " --format cpp-header");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(Contains(bad.err, {"$.provenance.nominal_model", "J1"})) << bad.err;
}

// ---- ros2-yaml ----

std::vector<double> Doubles(const YAML::Node& node) {
  std::vector<double> v;
  for (const YAML::Node& x : node) v.push_back(x.as<double>());
  return v;
}

template <typename S>
void ReadChannels(const YAML::Node& params, const char* name, PerChannel<S>* group,
                  double S::*field) {
  const std::vector<double> v = Doubles(params[name]);
  ASSERT_EQ(v.size(), 4u) << name;
  for (std::size_t i = 0; i < 4; ++i) (*group)[i].*field = v[i];
}

TEST(ExportCliTest, Ros2YamlRoundTripsThroughYamlCpp) {
  const TempDir dir;
  const ControllerConfig config = TunedConfig();
  const fs::path gains = WriteGainSet(dir, "g.json", config);
  const fs::path out = dir / "params.yaml";
  const CommandResult r =
      RunAdrc(dir, "export " + Quote(gains) + " --format ros2-yaml --node-name /robot/adrc_node" +
                       " --out " + Quote(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = ReadFile(out);
  const YAML::Node root = YAML::Load(text);
  ASSERT_TRUE(root.IsMap());
  ASSERT_EQ(root.size(), 1u);
  const YAML::Node params = root["/robot/adrc_node"]["ros__parameters"];
  ASSERT_TRUE(params.IsMap()) << text;

  // Every documented parameter, nothing else, with its YAML type; doubles are written with a
  // '.' or an exponent (so that ROS 2 types them as doubles, not integers).
  GainExportOptions options;
  options.source = gains.string();
  const std::vector<Ros2Parameter> documented = Ros2Parameters(GainSet{config, {}, ""}, options);
  EXPECT_EQ(params.size(), documented.size());
  for (const Ros2Parameter& p : documented) {
    const YAML::Node v = params[p.name];
    ASSERT_TRUE(v.IsDefined()) << p.name;
    using T = Ros2Parameter::Type;
    const bool is_array =
        p.type == T::kDoubleArray || p.type == T::kIntegerArray || p.type == T::kStringArray;
    EXPECT_EQ(v.IsSequence(), is_array) << p.name;
    if (p.type == T::kDouble) {
      EXPECT_NE(v.Scalar().find_first_of(".e"), std::string::npos) << p.name << " " << v.Scalar();
    }
    if (p.type == T::kDoubleArray) {
      for (const YAML::Node& x : v) {
        EXPECT_NE(x.Scalar().find_first_of(".e"), std::string::npos) << p.name << " " << x.Scalar();
      }
    }
    EXPECT_NE(text.find("    # " + p.doc + "\n    " + p.name + ": "), std::string::npos)
        << p.name << " lacks its comment";
  }

  // Rebuild the controller configuration from the flat parameters.
  ControllerConfig back;
  ASSERT_TRUE(ParseControllerKind(params["controller"].as<std::string>(), &back.kind));
  back.sample_time = params["sample_time"].as<double>();
  back.feedforward = params["feedforward"].as<bool>();
  back.linearization.dls_threshold = params["linearization.dls_threshold"].as<double>();
  back.linearization.dls_max_damping = params["linearization.dls_max_damping"].as<double>();
  const std::vector<double> limits = Doubles(params["linearization.torque_limit"]);
  ASSERT_EQ(limits.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) back.linearization.torque_limit[i] = limits[i];
  ReadChannels(params, "adrc.eso.gamma1", &back.adrc.eso, &EsoGains::gamma1);
  ReadChannels(params, "adrc.eso.gamma2", &back.adrc.eso, &EsoGains::gamma2);
  ReadChannels(params, "adrc.eso.gamma3", &back.adrc.eso, &EsoGains::gamma3);
  ReadChannels(params, "adrc.eso.eta1", &back.adrc.eso, &EsoGains::eta1);
  ReadChannels(params, "adrc.eso.eta2", &back.adrc.eso, &EsoGains::eta2);
  using F = NonlinearFeedbackGains;
  ReadChannels(params, "adrc.feedback.b1", &back.adrc.feedback, &F::b1);
  ReadChannels(params, "adrc.feedback.b2", &back.adrc.feedback, &F::b2);
  ReadChannels(params, "adrc.feedback.theta1", &back.adrc.feedback, &F::theta1);
  ReadChannels(params, "adrc.feedback.delta1", &back.adrc.feedback, &F::delta1);
  ReadChannels(params, "adrc.feedback.theta2", &back.adrc.feedback, &F::theta2);
  ReadChannels(params, "adrc.feedback.delta2", &back.adrc.feedback, &F::delta2);
  using Z = FuzzyChannelParams;
  ReadChannels(params, "adrc.fuzzy.ke", &back.adrc.fuzzy, &Z::ke);
  ReadChannels(params, "adrc.fuzzy.kec", &back.adrc.fuzzy, &Z::kec);
  ReadChannels(params, "adrc.fuzzy.kb1", &back.adrc.fuzzy, &Z::kb1);
  ReadChannels(params, "adrc.fuzzy.kb2", &back.adrc.fuzzy, &Z::kb2);
  ReadChannels(params, "adrc.fuzzy.input_shape", &back.adrc.fuzzy, &Z::input_shape);
  ReadChannels(params, "adrc.fuzzy.output_shape", &back.adrc.fuzzy, &Z::output_shape);
  ReadChannels(params, "ladrc.omega_o", &back.ladrc, &LadrcChannelGains::omega_o);
  ReadChannels(params, "ladrc.omega_c", &back.ladrc, &LadrcChannelGains::omega_c);
  ReadChannels(params, "ladrc.b0", &back.ladrc, &LadrcChannelGains::b0);
  ReadChannels(params, "ctc_pd.kp", &back.ctc_pd, &CtcPdChannelGains::kp);
  ReadChannels(params, "ctc_pd.kd", &back.ctc_pd, &CtcPdChannelGains::kd);
  for (const char* table : {"adrc.rules.delta_b1", "adrc.rules.delta_b2"}) {
    const YAML::Node t = params[table];
    ASSERT_EQ(t.size(), 49u) << table;
    FuzzyRuleTable& dst =
        std::string(table).back() == '1' ? back.adrc.rules.delta_b1 : back.adrc.rules.delta_b2;
    for (std::size_t n = 0; n < 49; ++n) dst[n / 7][n % 7] = t[n].as<int>();
  }
  // Bit for bit: the canonical JSON of both is the same string.
  EXPECT_EQ(ControllerToJson(back).dump(), ControllerToJson(config).dump());
  EXPECT_TRUE(std::isinf(back.linearization.torque_limit[2]));
  EXPECT_EQ(params["gain_set.hash"].as<std::string>(), GainSetHash(config));
  EXPECT_EQ(params["gain_set.schema"].as<std::string>(), "adrc.gains/1");
  EXPECT_EQ(params["runtime.api_version"].as<int>(), adrc_runtime::kApiVersion);
  const ModelParams model;
  EXPECT_TRUE(SameBits(params["model.J2"].as<double>(), model.J2));
  EXPECT_EQ(Doubles(params["model.viscous"]).size(), 4u);
  std::vector<std::string> names;
  for (const YAML::Node& x : params["channels"]) names.push_back(x.as<std::string>());
  EXPECT_EQ(names, (std::vector<std::string>{"x_a", "y_a", "x_c", "y_c"}));
}

TEST(ExportCliTest, Ros2YamlDefaultNodeNameAndBadNodeName) {
  const TempDir dir;
  const fs::path gains = WriteGainSet(dir, "g.json", TunedConfig(ControllerKind::kCtcPd));
  const CommandResult r = RunAdrc(dir, "export " + Quote(gains) + " --format ros2-yaml");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const YAML::Node root = YAML::Load(r.out);
  EXPECT_EQ(root["adrc_controller"]["ros__parameters"]["controller"].as<std::string>(), "ctc-pd");
  const CommandResult all =
      RunAdrc(dir, "export " + Quote(gains) + " --format ros2-yaml --node-name '/**'");
  ASSERT_EQ(all.exit_code, 0) << all.err;
  EXPECT_TRUE(YAML::Load(all.out)["/**"]["ros__parameters"].IsMap());
  // The wildcards of ROS 2 parameter files, keys a YAML reader takes as they are.
  for (const char* wild : {"/**/adrc", "/robot/*", "/*/adrc_controller", "/**/arm/*"}) {
    const CommandResult w =
        RunAdrc(dir, "export " + Quote(gains) + " --format ros2-yaml --node-name " +
                         Quote(std::string(wild)));
    ASSERT_EQ(w.exit_code, 0) << wild << ": " << w.err;
    EXPECT_TRUE(YAML::Load(w.out)[wild]["ros__parameters"].IsMap()) << wild;
  }
  for (const char* bad : {"1node", "a//b", "node-name", "ns/", "**/adrc", "/ro*bot/adrc"}) {
    const CommandResult b =
        RunAdrc(dir, "export " + Quote(gains) + " --format ros2-yaml --node-name " +
                         Quote(std::string(bad)));
    EXPECT_EQ(b.exit_code, 2) << bad;
    EXPECT_TRUE(Contains(b.err, {"--node-name", bad})) << bad;
    EXPECT_TRUE(b.out.empty());
  }
}

// ---- fll / fis through fuzzylite ----

std::string FindFuzzylite() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "/usr/bin:/usr/local/bin");
  for (std::string d; std::getline(dirs, d, ':');) {
    if (d.empty()) continue;
    std::error_code ec;
    if (fs::is_regular_file(fs::path(d) / "fuzzylite", ec))
      return (fs::path(d) / "fuzzylite").string();
  }
  return {};
}

// Evaluates `engine_file` with fuzzylite on a grid and compares with the scheduler; the test
// points avoid the 1e-6 neighbourhood of term vertices (fuzzylite's comparison tolerance).
void CompareWithFuzzylite(const TempDir& dir, const fs::path& engine_file,
                          const std::string& format, const FuzzyChannelParams& params,
                          const FuzzyRules& rules) {
  const std::string fuzzylite = FindFuzzylite();
  ASSERT_FALSE(fuzzylite.empty()) << "fuzzylite not on PATH (Debian package `fuzzylite`)";
  const FuzzyGainScheduler scheduler(params, rules);
  auto usable = [&](double value, double scale) {
    for (const double c : scheduler.centres()) {
      const double d = std::abs(value - c / scale);
      if (d > 1e-13 && d < 1e-5) return false;
    }
    return true;
  };
  std::vector<std::pair<double, double>> points;
  for (int a = 0; a <= 24; ++a) {
    for (int b = 0; b <= 24; ++b) {
      const double e = (-1.4 + 0.117 * a) / params.ke, edot = (-1.4 + 0.117 * b) / params.kec;
      if (usable(e, params.ke) && usable(edot, params.kec)) points.emplace_back(e, edot);
    }
  }
  ASSERT_GT(points.size(), 500u);
  const fs::path inputs = dir / (engine_file.stem().string() + ".in.fld");
  const fs::path outputs = dir / (engine_file.stem().string() + ".out.fld");
  {
    std::ofstream in(inputs);
    in << "e edot\n";
    char line[96];
    for (const auto& [e, edot] : points) {
      std::snprintf(line, sizeof line, "%.17g %.17g\n", e, edot);
      in << line;
    }
  }
  const CommandResult r =
      RunShell(dir, Quote(fuzzylite) + " -i " + Quote(engine_file) + " -if " + format +
                        " -of fld -d " + Quote(inputs) + " -o " + Quote(outputs) +
                        " -decimals 15 -dheader true -dinputs true");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  std::ifstream result(outputs);
  std::string header;
  ASSERT_TRUE(std::getline(result, header));
  EXPECT_EQ(header, "e edot delta_b1 delta_b2");
  std::size_t row = 0;
  double max_error = 0.0;
  for (std::string line; std::getline(result, line);) {
    if (line.empty()) continue;
    ASSERT_LT(row, points.size());
    double v[4];
    const char* cursor = line.c_str();
    for (double& x : v) {
      char* end = nullptr;
      x = std::strtod(cursor, &end);
      ASSERT_NE(end, cursor) << line;
      cursor = end;
    }
    double d1, d2;
    scheduler.Evaluate(points[row].first, points[row].second, &d1, &d2);
    max_error = std::max({max_error, std::abs(v[2] - d1), std::abs(v[3] - d2)});
    if (!(std::abs(v[2] - d1) <= 1e-9 && std::abs(v[3] - d2) <= 1e-9)) {
      ADD_FAILURE() << engine_file << " row " << row << ": fuzzylite (" << v[2] << ", " << v[3]
                    << ") vs scheduler (" << d1 << ", " << d2 << ")";
      return;
    }
    ++row;
  }
  EXPECT_EQ(row, points.size());
  EXPECT_LE(max_error, 1e-9);
}

TEST(ExportCliTest, FllPerChannelEvaluatesLikeTheSchedulerInFuzzylite) {
  const TempDir dir;
  const ControllerConfig config = TunedConfig();
  const fs::path gains = WriteGainSet(dir, "g.json", config);
  const CommandResult r =
      RunAdrc(dir, "export " + Quote(gains) + " --format fll --out " + Quote(dir / "sched.fll"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (int i = 0; i < 4; ++i) {
    const fs::path file = dir / ("sched_" + std::string(kChannelNames[i]) + ".fll");
    ASSERT_TRUE(fs::exists(file)) << file;
    EXPECT_TRUE(Contains(ReadFile(file), {"Engine: fuzzy_adrc_" + std::string(kChannelNames[i])}));
    CompareWithFuzzylite(dir, file, "fll", config.adrc.fuzzy[static_cast<std::size_t>(i)],
                         config.adrc.rules);
  }
  EXPECT_FALSE(fs::exists(dir / "sched.fll"));
}

TEST(ExportCliTest, FisOfOneChannelToStdoutEvaluatesLikeTheScheduler) {
  const TempDir dir;
  const ControllerConfig config = TunedConfig();
  const fs::path gains = WriteGainSet(dir, "g.json", config);
  const CommandResult r = RunAdrc(dir, "export " + Quote(gains) + " --format fis --channel y_c");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, {"[System]", "Name='fuzzy_adrc_y_c'"}));
  WriteFile(dir / "y_c.fis", r.out);
  CompareWithFuzzylite(dir, dir / "y_c.fis", "fis", config.adrc.fuzzy[3], config.adrc.rules);
  const CommandResult bad = RunAdrc(dir, "export " + Quote(gains) + " --format fis --channel z");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(Contains(bad.err, {"--channel", "x_a"}));
}

TEST(ExportCliTest, FuzzyFormatsNeedAFuzzyController) {
  const TempDir dir;
  const fs::path gains = WriteGainSet(dir, "g.json", TunedConfig(ControllerKind::kAdrc));
  const CommandResult r =
      RunAdrc(dir, "export " + Quote(gains) + " --format fll --out " + Quote(dir / "x.fll"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, {"$.controller.name", "adrc", "only fuzzy-adrc"}));
  EXPECT_FALSE(fs::exists(dir / "x_x_a.fll"));
}

// ---- bad input ----

struct BadGainCase {
  const char* what;
  void (*edit)(json*);
  std::vector<std::string> expected;  // substrings of the error message
};

TEST(ExportCliTest, BadGainFilesAreRefusedNamingTheField) {
  const TempDir dir;
  GainSet g;
  g.controller = TunedConfig();
  const json good = GainSetToJson(g);
  const std::vector<BadGainCase> cases = {
      {"missing field (complete mode)",
       [](json* j) { (*j)["controller"]["adrc"]["fuzzy"].erase("kb2"); },
       {"$.controller.adrc.fuzzy.kb2", "missing required key", "fuzzy-adrc", "1 missing"}},
      {"missing section",
       [](json* j) { (*j)["controller"]["adrc"].erase("rules"); },
       {"$.controller.adrc.rules", "missing required key"}},
      {"missing sample_time",
       [](json* j) { (*j)["controller"].erase("sample_time"); },
       {"$.controller.sample_time", "missing required key"}},
      {"wrong type",
       [](json* j) { (*j)["controller"]["adrc"]["eso"]["gamma2"] = "500"; },
       {"$.controller.adrc.eso.gamma2", "\"500\""}},
      {"wrong type in array",
       [](json* j) {
         (*j)["controller"]["ctc_pd"]["kp"] = json::array({1, 2, true, 4});
       },
       {"$.controller.ctc_pd.kp[2]"}},
      {"unknown schema version",
       [](json* j) { (*j)["schema"] = "adrc.gains/2"; },
       {"$.schema", "adrc.gains/2", "adrc.gains/1"}},
      {"no schema", [](json* j) { j->erase("schema"); }, {"$.schema", "missing required key"}},
      {"unknown key",
       [](json* j) { (*j)["controller"]["adrc"]["feedback"]["b3"] = 1; },
       {"$.controller.adrc.feedback.b3", "unknown key"}},
      {"out of range",
       [](json* j) { (*j)["controller"]["adrc"]["feedback"]["theta2"] = 1.5; },
       {"$.controller.adrc.feedback.theta2", "1.5", "(0, 1)"}},
  };
  int k = 0;
  for (const BadGainCase& c : cases) {
    json j = good;
    c.edit(&j);
    const fs::path file = dir / ("bad" + std::to_string(k++) + ".json");
    WriteFile(file, j.dump(2));
    for (const char* format : {"json", "cpp-header", "ros2-yaml"}) {
      const fs::path out = dir / "out.txt";
      const CommandResult r =
          RunAdrc(dir, "export " + Quote(file) + " --format " + format + " --out " + Quote(out));
      EXPECT_EQ(r.exit_code, 2) << c.what << " " << format << ": " << r.err;
      std::vector<std::string> parts = c.expected;
      parts.push_back(file.string());
      for (const std::string& p : parts) {
        EXPECT_NE(r.err.find(p), std::string::npos)
            << c.what << ": \"" << p << "\" not in " << r.err;
      }
      EXPECT_FALSE(fs::exists(out)) << c.what;
      EXPECT_TRUE(r.out.empty()) << c.what;
    }
  }
  // Non-finite numbers: JSON has no literal for them; an overflowing literal reads as ±inf.
  for (const char* literal : {"1e999", "-1e999"}) {
    json j = good;
    j["controller"]["adrc"]["eso"]["gamma3"][2] = 12345.678;  // placeholder, replaced below
    std::string text = j.dump(2);
    const std::size_t at = text.find("12345.678");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 9, literal);
    WriteFile(dir / "inf.json", text);
    const CommandResult r = RunAdrc(dir, "export " + Quote(dir / "inf.json") + " --format json");
    EXPECT_EQ(r.exit_code, 2) << literal << " " << r.err;
    EXPECT_TRUE(Contains(r.err, {"inf.json: $.controller.adrc.eso.gamma3[2] = " +
                                 std::string(literal) + ": must be a finite number"}))
        << literal;
    EXPECT_TRUE(r.out.empty());
  }
  // A bare NaN literal is not JSON: a syntax error with line and column.
  {
    json j = good;
    j["controller"]["ctc_pd"]["kd"] = 12345.678;
    std::string text = j.dump(2);
    text.replace(text.find("12345.678"), 9, "NaN");
    WriteFile(dir / "nan.json", text);
    const CommandResult r = RunAdrc(dir, "export " + Quote(dir / "nan.json") + " --format json");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(Contains(r.err, {"nan.json:", "JSON syntax error"}));
  }
  // A missing file.
  const CommandResult missing =
      RunAdrc(dir, "export " + Quote(dir / "nope.json") + " --format json");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_TRUE(Contains(missing.err, {"nope.json"}));
}

TEST(ExportCliTest, CompleteModeOnlyAsksForTheChosenLawsFields) {
  const TempDir dir;
  // A ctc-pd set needs name, sample_time, linearization and ctc_pd only.
  const json j = json::parse(R"({"schema": "adrc.gains/1",
      "controller": {"name": "ctc-pd", "sample_time": 0.002,
        "linearization": {"dls_threshold": 0.01, "dls_max_damping": 0.01},
        "ctc_pd": {"kp": [600, 600, 500, 500], "kd": 49}}})");
  WriteFile(dir / "ctc.json", j.dump());
  const CommandResult r = RunAdrc(dir, "export " + Quote(dir / "ctc.json") + " --format json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // The same as ladrc lacks the ladrc section.
  json l = j;
  l["controller"]["name"] = "ladrc";
  WriteFile(dir / "ladrc.json", l.dump());
  const CommandResult rl = RunAdrc(dir, "export " + Quote(dir / "ladrc.json") + " --format json");
  EXPECT_EQ(rl.exit_code, 2);
  EXPECT_TRUE(Contains(rl.err, {"$.controller.ladrc: missing required key", "\"ladrc\""}));
  // MissingControllerFields lists sections once and leaves once.
  json f = GainSetToJson(GainSet{TunedConfig(), json::object(), ""});
  f["controller"]["adrc"].erase("fuzzy");
  f["controller"]["linearization"].erase("dls_threshold");
  EXPECT_EQ(MissingControllerFields(f, ControllerKind::kFuzzyAdrc),
            (std::vector<std::string>{"$.controller.linearization.dls_threshold",
                                      "$.controller.adrc.fuzzy"}));
  EXPECT_TRUE(MissingControllerFields(f, ControllerKind::kAdrc).size() == 1u);
}

// ---- overwrite protection ----

TEST(ExportCliTest, NeverOverwritesWithoutForce) {
  const TempDir dir;
  const fs::path gains = WriteGainSet(dir, "g.json", TunedConfig());
  const fs::path out = dir / "gains.h";
  WriteFile(out, "precious\n");
  const CommandResult r =
      RunAdrc(dir, "export " + Quote(gains) + " --format cpp-header --out " + Quote(out));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, {out.string(), "exists", "--force"}));
  EXPECT_EQ(ReadFile(out), "precious\n");
  const CommandResult forced =
      RunAdrc(dir, "export " + Quote(gains) + " --format cpp-header --force --out " + Quote(out));
  EXPECT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_TRUE(Contains(ReadFile(out), {"kGainSetHash"}));
  // Multi-file output: one existing channel file blocks all four.
  WriteFile(dir / "s_y_c.fll", "precious\n");
  const CommandResult multi =
      RunAdrc(dir, "export " + Quote(gains) + " --format fll --out " + Quote(dir / "s.fll"));
  EXPECT_EQ(multi.exit_code, 2);
  EXPECT_TRUE(Contains(multi.err, {"s_y_c.fll", "exists"}));
  EXPECT_FALSE(fs::exists(dir / "s_x_a.fll"));
  EXPECT_EQ(ReadFile(dir / "s_y_c.fll"), "precious\n");
  // No temporary files left behind anywhere.
  for (const auto& entry : fs::directory_iterator(dir.path())) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp."), std::string::npos) << entry.path();
  }
  // A directory as --out.
  fs::create_directories(dir / "adir");
  const CommandResult d = RunAdrc(
      dir, "export " + Quote(gains) + " --format json --force --out " + Quote(dir / "adir"));
  EXPECT_EQ(d.exit_code, 2);
  EXPECT_TRUE(Contains(d.err, {"directory"}));
}

// A symlink or a special file (here a FIFO, as a device node would be) is never replaced by a
// regular file, with or without --force.
TEST(ExportCliTest, RefusesTargetsThatAreNotRegularFiles) {
  const TempDir dir;
  const fs::path gains = WriteGainSet(dir, "g.json", TunedConfig());
  WriteFile(dir / "target.h", "precious\n");
  const fs::path link = dir / "link.h";
  fs::create_symlink(dir / "target.h", link);
  const fs::path fifo = dir / "fifo.h";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::pair<fs::path, std::string> cases[] = {{link, "a symbolic link"},
                                                    {fifo, "a device, FIFO or socket"}};
  for (const auto& [target, kind] : cases) {
    for (const std::string force : {"", " --force"}) {
      const CommandResult r = RunAdrc(dir, "export " + Quote(gains) + " --format cpp-header" +
                                               force + " --out " + Quote(target));
      EXPECT_EQ(r.exit_code, 2) << target << force << r.err;
      EXPECT_TRUE(
          Contains(r.err, {target.string(), "not a regular file", kind, "even with --force"}))
          << r.err;
      EXPECT_TRUE(r.out.empty()) << r.out;
    }
  }
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  EXPECT_EQ(fs::read_symlink(link), dir / "target.h");
  EXPECT_EQ(ReadFile(dir / "target.h"), "precious\n");
  EXPECT_EQ(fs::symlink_status(fifo).type(), fs::file_type::fifo);
  for (const auto& entry : fs::directory_iterator(dir.path())) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp."), std::string::npos) << entry.path();
  }
}

}  // namespace
}  // namespace adrc
