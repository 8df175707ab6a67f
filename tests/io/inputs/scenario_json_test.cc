#include "src/io/inputs/scenario_json.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "src/io/inputs/trajectory_csv.h"
#include "src/io/json/json_reader.h"

namespace adrc {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path SourceDir() { return fs::path(ADRC_SOURCE_DIR); }
fs::path BadDir() { return SourceDir() / "tests/data/bad_scenarios"; }

// A scratch directory, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() / ("adrc_scenario_test_" + std::to_string(::getpid()) + "_" +
                                         info->test_suite_name() + "_" + info->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

std::string LoadError(const fs::path& path) {
  try {
    LoadScenarioFile(path.string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string FromJsonError(const json& j) {
  try {
    ScenarioFromJson(j, "");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// ---- field-by-field comparison ----

#define EXPECT_SAME_DOUBLE(a, b)                                \
  EXPECT_TRUE(((a) == (b)) || (std::isnan(a) && std::isnan(b))) \
      << #a << ": " << (a) << " vs " << (b)

void ExpectSameModel(const ModelParams& a, const ModelParams& b) {
  for (int i = 0; i < static_cast<int>(kModelParameterNames.size()); ++i) {
    ModelParams x = a, y = b;
    EXPECT_EQ(ParameterByIndex(x, i), ParameterByIndex(y, i)) << kModelParameterNames[i];
  }
}

void ExpectSameTrajectory(const TaskTrajectory& a, const TaskTrajectory& b) {
  ASSERT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.source, b.source);
  EXPECT_EQ(a.smooth_start, b.smooth_start);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(a.sine[i].offset, b.sine[i].offset) << i;
    EXPECT_EQ(a.sine[i].slope, b.sine[i].slope) << i;
    EXPECT_EQ(a.sine[i].amplitude, b.sine[i].amplitude) << i;
    EXPECT_EQ(a.sine[i].frequency, b.sine[i].frequency) << i;
    EXPECT_EQ(a.sine[i].phase, b.sine[i].phase) << i;
  }
  EXPECT_EQ(a.sampled.time, b.sampled.time);
  ASSERT_EQ(a.sampled.position.size(), b.sampled.position.size());
  for (std::size_t k = 0; k < a.sampled.position.size(); ++k) {
    EXPECT_EQ(a.sampled.position[k], b.sampled.position[k]) << k;
  }
  ASSERT_EQ(a.sampled.second_derivative.size(), b.sampled.second_derivative.size());
  for (std::size_t k = 0; k < a.sampled.second_derivative.size(); ++k) {
    EXPECT_EQ(a.sampled.second_derivative[k], b.sampled.second_derivative[k]) << k;
  }
}

void ExpectSameController(const ControllerConfig& a, const ControllerConfig& b) {
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.sample_time, b.sample_time);
  EXPECT_EQ(a.feedforward, b.feedforward);
  EXPECT_EQ(a.linearization.dls_threshold, b.linearization.dls_threshold);
  EXPECT_EQ(a.linearization.dls_max_damping, b.linearization.dls_max_damping);
  for (std::size_t i = 0; i < 4; ++i) {
    SCOPED_TRACE("channel " + std::to_string(i));
    const EsoGains &ea = a.adrc.eso[i], &eb = b.adrc.eso[i];
    EXPECT_EQ(ea.gamma1, eb.gamma1);
    EXPECT_EQ(ea.gamma2, eb.gamma2);
    EXPECT_EQ(ea.gamma3, eb.gamma3);
    EXPECT_EQ(ea.eta1, eb.eta1);
    EXPECT_EQ(ea.eta2, eb.eta2);
    const NonlinearFeedbackGains &fa = a.adrc.feedback[i], &fb = b.adrc.feedback[i];
    EXPECT_EQ(fa.b1, fb.b1);
    EXPECT_EQ(fa.b2, fb.b2);
    EXPECT_EQ(fa.theta1, fb.theta1);
    EXPECT_EQ(fa.delta1, fb.delta1);
    EXPECT_EQ(fa.theta2, fb.theta2);
    EXPECT_EQ(fa.delta2, fb.delta2);
    const FuzzyChannelParams &za = a.adrc.fuzzy[i], &zb = b.adrc.fuzzy[i];
    EXPECT_EQ(za.ke, zb.ke);
    EXPECT_EQ(za.kec, zb.kec);
    EXPECT_EQ(za.kb1, zb.kb1);
    EXPECT_EQ(za.kb2, zb.kb2);
    EXPECT_EQ(za.input_shape, zb.input_shape);
    EXPECT_EQ(za.output_shape, zb.output_shape);
    EXPECT_EQ(a.ladrc[i].omega_o, b.ladrc[i].omega_o);
    EXPECT_EQ(a.ladrc[i].omega_c, b.ladrc[i].omega_c);
    EXPECT_EQ(a.ladrc[i].b0, b.ladrc[i].b0);
    EXPECT_EQ(a.ctc_pd[i].kp, b.ctc_pd[i].kp);
    EXPECT_EQ(a.ctc_pd[i].kd, b.ctc_pd[i].kd);
  }
  EXPECT_EQ(a.adrc.rules.delta_b1, b.adrc.rules.delta_b1);
  EXPECT_EQ(a.adrc.rules.delta_b2, b.adrc.rules.delta_b2);
}

void ExpectSameScenario(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.seed, b.seed);
  {
    SCOPED_TRACE("plant");
    ExpectSameModel(a.plant, b.plant);
  }
  {
    SCOPED_TRACE("nominal");
    ExpectSameModel(a.nominal, b.nominal);
  }
  ExpectSameTrajectory(a.trajectory, b.trajectory);
  EXPECT_EQ(a.initial_state.from_reference, b.initial_state.from_reference);
  EXPECT_EQ(a.initial_state.q, b.initial_state.q);
  EXPECT_EQ(a.initial_state.v, b.initial_state.v);
  EXPECT_SAME_DOUBLE(a.initial_state.heading, b.initial_state.heading);
  EXPECT_EQ(a.disturbance.enabled, b.disturbance.enabled);
  EXPECT_EQ(a.disturbance.amplitude, b.disturbance.amplitude);
  EXPECT_EQ(a.disturbance.hold_interval, b.disturbance.hold_interval);
  const ActuatorConfig &aa = a.hardware.actuators, &ba = b.hardware.actuators;
  EXPECT_EQ(aa.torque_limit, ba.torque_limit);
  EXPECT_EQ(aa.rate_limit, ba.rate_limit);
  EXPECT_EQ(aa.lag, ba.lag);
  EXPECT_EQ(aa.known_to_controller, ba.known_to_controller);
  EXPECT_EQ(aa.computation_delay, ba.computation_delay);
  const SensorConfig &as = a.hardware.sensors, &bs = b.hardware.sensors;
  EXPECT_EQ(as.q_noise, bs.q_noise);
  EXPECT_EQ(as.q_bias, bs.q_bias);
  EXPECT_EQ(as.v_noise, bs.v_noise);
  EXPECT_EQ(as.v_bias, bs.v_bias);
  EXPECT_EQ(as.encoder_counts, bs.encoder_counts);
  EXPECT_EQ(as.velocity_source, bs.velocity_source);
  EXPECT_EQ(as.sample_time, bs.sample_time);
  EXPECT_EQ(as.latency, bs.latency);
  EXPECT_EQ(a.simulation.evaluation_start, b.simulation.evaluation_start);
  EXPECT_EQ(a.simulation.failure.tracking_error, b.simulation.failure.tracking_error);
  EXPECT_EQ(a.simulation.failure.saturation_time, b.simulation.failure.saturation_time);
  EXPECT_EQ(a.simulation.failure.heading_change, b.simulation.failure.heading_change);
  EXPECT_EQ(a.simulation.duration, b.simulation.duration);
  EXPECT_EQ(a.simulation.plant_step, b.simulation.plant_step);
  EXPECT_EQ(a.simulation.divergence_bound, b.simulation.divergence_bound);
  ExpectSameController(a.controller, b.controller);
}

// Through text, as a results file would store it.
Scenario RoundTrip(const Scenario& s) {
  const std::string text = ScenarioToJson(s).dump(2);
  return ScenarioFromJson(ParseJsonStrict(text, "round-trip"), "");
}

// A scenario with a non-default value in (nearly) every field.
Scenario Unusual() {
  Scenario s;
  s.name = "unusual \"name\" ü";
  s.description = "line 1\nline 2";
  s.seed = 18446744073709551615ULL;
  s.plant.m0 = 0.1 + 0.2;  // not exactly 0.3
  s.plant.J1 = 1.0 / 3.0;
  s.plant.viscous = {0.5, 0.25, 1e-9, 0};
  s.nominal = s.plant;
  s.nominal.m2 = 4.4;
  s.nominal.viscous = {0.1, 0.1, 0.1, 0.1};
  s.trajectory = PaperTrajectory();
  s.trajectory.sine[0].offset = 0.15;
  s.trajectory.sine[1].phase = -0.7;
  s.trajectory.smooth_start = 1.25;
  s.initial_state.from_reference = false;
  s.initial_state.q = {1, 2, 0.3, -0.4, 0.5};
  s.initial_state.v = {0.1, -0.2, 0.3, 1e-300};
  s.initial_state.heading = 0.25;
  s.disturbance.enabled = false;
  s.disturbance.amplitude = {3, 7.5};
  s.disturbance.hold_interval = 0.02;
  s.hardware.actuators.torque_limit = {20, 20, std::numeric_limits<double>::infinity(), 15};
  s.hardware.actuators.rate_limit = {1e4, 1e4, 5e3, 5e3};
  s.hardware.actuators.lag = {0.002, 0.002, 0.001, 0.003};
  s.hardware.actuators.known_to_controller = false;
  s.hardware.actuators.computation_delay = true;
  s.hardware.sensors.q_noise = {1e-3, 1e-3, 1e-4, 2e-4, 3e-4};
  s.hardware.sensors.q_bias = {0, 1e-3, 0, 0, -2e-4};
  s.hardware.sensors.v_noise = {0.01, 0.01, 0.01, 0.01};
  s.hardware.sensors.v_bias = {0.5, 0, 0, 0};
  s.hardware.sensors.encoder_counts = {4096, 4096, 1LL << 20, 0};
  s.hardware.sensors.velocity_source = VelocitySource::kEncoder;
  s.hardware.sensors.sample_time = 4e-3;
  s.hardware.sensors.latency = 6e-3;
  s.simulation.evaluation_start = 2.5;
  s.simulation.failure.tracking_error = 0.05;
  s.simulation.failure.saturation_time = std::numeric_limits<double>::infinity();
  s.simulation.failure.heading_change = 0.7;
  s.simulation.duration = 12.5;
  s.simulation.plant_step = 5e-4;
  s.simulation.divergence_bound = 2;
  ControllerConfig& c = s.controller;
  c.kind = ControllerKind::kLadrc;
  c.sample_time = 2e-3;
  c.feedforward = true;
  c.linearization.dls_threshold = 0.02;
  c.linearization.dls_max_damping = 0.005;
  for (std::size_t i = 0; i < 4; ++i) {
    const double k = 1.0 + 0.1 * static_cast<double>(i);
    c.adrc.eso[i].gamma1 *= k;
    c.adrc.eso[i].eta2 *= k;
    c.adrc.feedback[i].theta1 = 0.5 + 0.1 * static_cast<double>(i);
    c.adrc.feedback[i].delta2 *= k;
    c.adrc.fuzzy[i].kb2 = 0.0;
    c.adrc.fuzzy[i].output_shape = k;
    c.ladrc[i].omega_o = 40 * k;
    c.ctc_pd[i].kd = 15 * k;
  }
  c.adrc.rules.delta_b1[0][0] = -1;
  c.adrc.rules.delta_b2[6][3] = 3;
  return s;
}

// ---------------------------------------------------------------------------------------------

TEST(ScenarioJsonTest, PaperScenarioHasThePaperValues) {
  const Scenario s = LoadScenarioFile((SourceDir() / "scenarios/paper.json").string());
  EXPECT_EQ(s.name, "paper");
  EXPECT_NE(s.description.find("NOT in the paper"), std::string::npos);
  EXPECT_EQ(s.plant.m0, 22.0);
  EXPECT_EQ(s.plant.m1, 8.0);
  EXPECT_EQ(s.plant.m2, 4.0);
  EXPECT_EQ(s.plant.l1, 0.5);
  EXPECT_EQ(s.plant.l2, 0.35);
  EXPECT_EQ(s.plant.J0, 1.15);
  EXPECT_EQ(s.plant.J1, 0.04);
  EXPECT_EQ(s.plant.J2, 0.03);
  EXPECT_EQ(s.plant.r, 0.1);
  EXPECT_EQ(s.plant.b, 0.25);
  EXPECT_EQ(s.plant.d, 0.1);
  EXPECT_EQ(s.plant.g, 9.81);
  EXPECT_EQ(s.plant.viscous, (std::array<double, 4>{0, 0, 0, 0}));
  ExpectSameModel(s.nominal, s.plant);
  ExpectSameTrajectory(s.trajectory, PaperTrajectory());
  EXPECT_TRUE(s.initial_state.from_reference);
  EXPECT_TRUE(std::isnan(s.initial_state.heading));
  EXPECT_TRUE(s.disturbance.enabled);
  EXPECT_EQ(s.disturbance.amplitude, (std::array<double, 2>{5, 5}));
  EXPECT_EQ(s.disturbance.hold_interval, 0.01);
  EXPECT_TRUE(s.hardware.actuators.ideal());
  EXPECT_TRUE(s.hardware.sensors.ideal());
  EXPECT_EQ(s.simulation.duration, 60.0);
  EXPECT_EQ(s.simulation.plant_step, 0.001);
  EXPECT_EQ(s.controller.kind, ControllerKind::kFuzzyAdrc);
  EXPECT_EQ(s.controller.sample_time, 0.001);
  EXPECT_EQ(s.seed, 1u);
}

// The shipped files leave the gains to the struct defaults (see docs/scenario-format.md), so
// both the physical part and the controller part must equal the defaults exactly.
TEST(ScenarioJsonTest, ShippedScenariosUseTheStructDefaults) {
  for (const char* file : {"scenarios/paper.json", "scenarios/paper-ahead.json"}) {
    SCOPED_TRACE(file);
    const Scenario s = LoadScenarioFile((SourceDir() / file).string());
    ExpectSameModel(s.plant, ModelParams{});
    ExpectSameController(s.controller, ControllerConfig{});
    const Scenario defaults;
    EXPECT_EQ(s.simulation.duration, defaults.simulation.duration);
    EXPECT_EQ(s.simulation.plant_step, defaults.simulation.plant_step);
    EXPECT_EQ(s.simulation.divergence_bound, defaults.simulation.divergence_bound);
    EXPECT_EQ(s.disturbance.amplitude, defaults.disturbance.amplitude);
    EXPECT_EQ(s.disturbance.hold_interval, defaults.disturbance.hold_interval);
  }
}

// src/sim/scenario.h promises that PaperScenario() is scenarios/paper.json.
TEST(ScenarioJsonTest, PaperFileEqualsPaperScenario) {
  const Scenario file = LoadScenarioFile((SourceDir() / "scenarios/paper.json").string());
  Scenario code = PaperScenario();
  code.description = file.description;  // worded differently
  ExpectSameScenario(file, code);
}

TEST(ScenarioJsonTest, PaperAheadStaysAwayFromTheSingularity) {
  const Scenario ahead = LoadScenarioFile((SourceDir() / "scenarios/paper-ahead.json").string());
  const Scenario paper = LoadScenarioFile((SourceDir() / "scenarios/paper.json").string());
  EXPECT_EQ(ahead.name, "paper-ahead");
  EXPECT_EQ(ahead.trajectory.sine[0].offset, 0.15);
  Scenario expected = paper;  // the same except for the offset, name and description
  expected.name = ahead.name;
  expected.description = ahead.description;
  expected.trajectory.sine[0].offset = 0.15;
  ExpectSameScenario(ahead, expected);
  double lo = 1e9, hi = -1e9;
  for (double t = 0; t <= ahead.simulation.duration; t += 0.01) {
    const TaskSample r = ahead.trajectory.Evaluate(t);
    const double reach = std::hypot(r.position[0] - r.position[2], r.position[1] - r.position[3]);
    const double theta2 = std::acos(reach / ahead.plant.l2) * 180.0 / std::numbers::pi;
    lo = std::min(lo, theta2);
    hi = std::max(hi, theta2);
  }
  EXPECT_NEAR(lo, 16.6, 0.1);
  EXPECT_NEAR(hi, 64.6, 0.1);
}

TEST(ScenarioJsonTest, RoundTripShippedScenarios) {
  for (const char* file : {"scenarios/paper.json", "scenarios/paper-ahead.json"}) {
    SCOPED_TRACE(file);
    const Scenario s = LoadScenarioFile((SourceDir() / file).string());
    const Scenario back = RoundTrip(s);
    ExpectSameScenario(back, s);
    EXPECT_EQ(ScenarioToJson(back), ScenarioToJson(s));
    EXPECT_EQ(ScenarioHash(back), ScenarioHash(s));
  }
}

TEST(ScenarioJsonTest, RoundTripEveryField) {
  const Scenario s = Unusual();
  const Scenario back = RoundTrip(s);
  ExpectSameScenario(back, s);
  EXPECT_EQ(ScenarioToJson(back).dump(), ScenarioToJson(s).dump());
  // Infinite torque limits are written as null, finite ones as numbers.
  const json j = ScenarioToJson(s);
  EXPECT_EQ(j["plant"]["actuators"]["torque_limit"], json::parse("[20.0, 20.0, null, 15.0]"));
  EXPECT_FALSE(j["controller"]["linearization"].contains("torque_limit"));
  EXPECT_EQ(j["controller"]["name"], "ladrc");
  EXPECT_EQ(j["initial_state"]["heading"], 0.25);
  EXPECT_EQ(j["schema"], kScenarioSchema);
  EXPECT_EQ(j["trajectory"]["smooth_start"], 1.25);
  EXPECT_EQ(j["controller"]["feedforward"], true);
}

// The two options are written only when on: a scenario without them (the paper's) keeps its
// resolved form and hash, and the options, when on, change the hash.
TEST(ScenarioJsonTest, SmoothStartAndFeedforwardAreWrittenOnlyWhenOn) {
  const Scenario paper = LoadScenarioFile((SourceDir() / "scenarios/paper.json").string());
  const json j = ScenarioToJson(paper);
  EXPECT_FALSE(j["trajectory"].contains("smooth_start"));
  EXPECT_FALSE(j["controller"].contains("feedforward"));
  Scenario smooth = paper, forward = paper;
  smooth.trajectory.smooth_start = 0.5;
  forward.controller.feedforward = true;
  EXPECT_NE(ScenarioHash(smooth), ScenarioHash(paper));
  EXPECT_NE(ScenarioHash(forward), ScenarioHash(paper));
  EXPECT_NE(ScenarioHash(forward), ScenarioHash(smooth));
  // Given explicitly at their defaults they read as absent.
  json explicit_defaults = j;
  explicit_defaults["trajectory"]["smooth_start"] = 0;
  explicit_defaults["controller"]["feedforward"] = false;
  EXPECT_EQ(ScenarioHash(ScenarioFromJson(explicit_defaults, "")), ScenarioHash(paper));
}

TEST(ScenarioJsonTest, RoundTripSampledTrajectoryInline) {
  Scenario s;
  s.trajectory.kind = TaskTrajectory::Kind::kSampled;
  s.trajectory.source = "somewhere/traj.csv";
  for (int k = 0; k <= 20; ++k) {
    const double t = 0.1 * k;
    s.trajectory.sampled.time.push_back(t);
    s.trajectory.sampled.position.emplace_back(0.5 * t + 0.1 * std::sin(t), 0.1 * std::cos(t),
                                               0.5 * t, 0.0);
  }
  ASSERT_EQ(s.trajectory.sampled.Prepare(), "");
  s.trajectory.smooth_start = 0.75;
  s.simulation.duration = 2.0;
  const json j = ScenarioToJson(s);
  EXPECT_EQ(j["trajectory"]["type"], "sampled");
  EXPECT_EQ(j["trajectory"]["knots"].size(), 21u);
  ExpectSameScenario(RoundTrip(s), s);
}

TEST(ScenarioJsonTest, MinimalScenarioGivesTheStructDefaults) {
  const Scenario s = ScenarioFromJson(json::parse(R"({"schema": "adrc.scenario/1"})"), "");
  Scenario expected;
  expected.nominal = expected.plant;
  ExpectSameScenario(s, expected);
}

TEST(ScenarioJsonTest, LoadScenarioFileDefaultsTheNameToTheFileStem) {
  TempDir dir;
  WriteText(dir.path() / "tiny-one.json", R"({"schema": "adrc.scenario/1"})");
  EXPECT_EQ(LoadScenarioFile((dir.path() / "tiny-one.json").string()).name, "tiny-one");
}

TEST(ScenarioJsonTest, PerChannelScalarBroadcastsAndArraySetsEachChannel) {
  const Scenario s = ScenarioFromJson(json::parse(R"({
    "schema": "adrc.scenario/1",
    "controller": {"adrc": {"eso": {"gamma1": 30, "gamma2": [100, 110, 120, 130]},
                            "feedback": {"theta1": 0.5}},
                   "ctc_pd": {"kp": [1, 2, 3, 4]}},
    "plant": {"viscous": 0.5, "actuators": {"torque_limit": 50}}
  })"),
                                      "");
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(s.controller.adrc.eso[i].gamma1, 30.0);
    EXPECT_EQ(s.controller.adrc.eso[i].gamma2, 100.0 + 10.0 * static_cast<double>(i));
    EXPECT_EQ(s.controller.adrc.eso[i].gamma3, EsoGains{}.gamma3);
    EXPECT_EQ(s.controller.adrc.feedback[i].theta1, 0.5);
    EXPECT_EQ(s.controller.ctc_pd[i].kp, static_cast<double>(i + 1));
    EXPECT_EQ(s.controller.ctc_pd[i].kd, CtcPdChannelGains{}.kd);
    EXPECT_EQ(s.hardware.actuators.torque_limit[i], 50.0);
    EXPECT_EQ(s.plant.viscous[i], 0.5);
  }
  // The nominal model copies the plant, viscous friction included.
  EXPECT_EQ(s.nominal.viscous, s.plant.viscous);
}

TEST(ScenarioJsonTest, NominalModelOverridesOnlyTheKeysGiven) {
  const Scenario s = ScenarioFromJson(json::parse(R"({
    "schema": "adrc.scenario/1",
    "plant": {"m0": 25, "J0": 1.3},
    "nominal_model": {"m0": 20}
  })"),
                                      "");
  EXPECT_EQ(s.plant.m0, 25.0);
  EXPECT_EQ(s.nominal.m0, 20.0);
  EXPECT_EQ(s.nominal.J0, 1.3);  // from the plant, not the struct default
  EXPECT_EQ(s.nominal.m1, s.plant.m1);
}

TEST(ScenarioJsonTest, RuleTablesAcceptTermNamesAndIndices) {
  json j = ScenarioToJson(Scenario{});
  // Names (as written) and indices give the same table.
  json as_indices = json::array();
  for (const auto& row : DefaultFuzzyRules().delta_b1) as_indices.push_back(row);
  j["controller"]["adrc"]["rules"]["delta_b1"] = as_indices;
  const Scenario s = ScenarioFromJson(j, "");
  EXPECT_EQ(s.controller.adrc.rules.delta_b1, DefaultFuzzyRules().delta_b1);
  EXPECT_EQ(ScenarioToJson(Scenario{})["controller"]["adrc"]["rules"]["delta_b1"][0][0], "PB");
}

TEST(ScenarioJsonTest, InitialStateFromGivenQAndV) {
  const Scenario s = ScenarioFromJson(json::parse(R"({
    "schema": "adrc.scenario/1",
    "initial_state": {"from_reference": false, "q": [0, 0, 0.1, 0.2, 0.3], "v": [0, 0, 0, 0.5],
                      "heading": 0.4}
  })"),
                                      "");
  EXPECT_FALSE(s.initial_state.from_reference);
  EXPECT_EQ(s.initial_state.q, (std::array<double, 5>{0, 0, 0.1, 0.2, 0.3}));
  EXPECT_EQ(s.initial_state.v, (std::array<double, 4>{0, 0, 0, 0.5}));
  EXPECT_EQ(s.initial_state.heading, 0.4);
}

TEST(ScenarioJsonTest, HashIsStableHexAndSensitive) {
  const Scenario a = LoadScenarioFile((SourceDir() / "scenarios/paper.json").string());
  const std::string h = ScenarioHash(a);
  EXPECT_EQ(h.size(), 16u);
  EXPECT_EQ(h.find_first_not_of("0123456789abcdef"), std::string::npos);
  EXPECT_EQ(ScenarioHash(a), h);
  Scenario b = a;
  b.controller.adrc.feedback[2].b1 = std::nextafter(b.controller.adrc.feedback[2].b1, 1e9);
  EXPECT_NE(ScenarioHash(b), h);
}

TEST(ScenarioJsonTest, HashIsFnv1a64OfTheCompactDump) {
  const Scenario s;
  const std::string text = ScenarioToJson(s).dump();
  std::uint64_t h = 14695981039346656037ULL;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  EXPECT_EQ(ScenarioHash(s), hex);
}

TEST(ScenarioJsonTest, MissingFileNamesThePathAndReason) {
  const std::string msg = LoadError(BadDir() / "there_is_no_such_file.json");
  EXPECT_NE(msg.find("there_is_no_such_file.json"), std::string::npos) << msg;
  EXPECT_NE(msg.find("No such file or directory"), std::string::npos) << msg;
}

TEST(ScenarioJsonTest, ErrorsWithoutASourceStartWithThePath) {
  const std::string msg = FromJsonError(json::parse(R"({"schema": "adrc.scenario/1",
                                                        "plant": {"m0": -3}})"));
  EXPECT_EQ(msg, "$.plant.m0 = -3: must be > 0");
}

TEST(ScenarioJsonTest, SampledTrajectoryKnotErrorsNameTheKnot) {
  const std::string msg = FromJsonError(json::parse(R"({"schema": "adrc.scenario/1",
      "trajectory": {"type": "sampled", "knots": [[0, 0, 0, 0, 0], [1, 0, 0, 0, 0],
                                                  [1, 0, 0, 0, 0]]}})"));
  EXPECT_NE(msg.find("$.trajectory.knots[2][0] = 1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("strictly increasing"), std::string::npos) << msg;
  const std::string both = FromJsonError(json::parse(R"({"schema": "adrc.scenario/1",
      "trajectory": {"type": "sampled", "csv": "a.csv", "knots": []}})"));
  EXPECT_NE(both.find("not both"), std::string::npos) << both;
  const std::string short_row = FromJsonError(json::parse(R"({"schema": "adrc.scenario/1",
      "trajectory": {"type": "sampled", "knots": [[0, 0, 0, 0, 0], [1, 0, 0, 0]]}})"));
  EXPECT_NE(short_row.find("$.trajectory.knots[1] = [1,0,0,0]"), std::string::npos) << short_row;
}

// ---- the bad scenario files ----

struct BadCase {
  const char* file;
  std::vector<std::string> expected;  // substrings of the message
};

std::ostream& operator<<(std::ostream& os, const BadCase& c) { return os << c.file; }

class ScenarioBadFileTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(ScenarioBadFileTest, RejectedWithPathAndValue) {
  const BadCase& c = GetParam();
  const fs::path path = BadDir() / c.file;
  ASSERT_TRUE(fs::exists(path)) << path;
  const std::string msg = LoadError(path);
  // Every message starts with the file it is about.
  EXPECT_EQ(msg.rfind(path.string(), 0), 0u) << msg;
  for (const std::string& s : c.expected) EXPECT_NE(msg.find(s), std::string::npos) << msg;
}

const BadCase kBadCases[] = {
    {"unknown_top_level_key.json", {"$.extra = true", "unknown key", "allowed keys here:"}},
    {"unknown_nested_key_suggestion.json",
     {"$.simulation.plant_stpe = 0.001", "unknown key", "did you mean \"plant_step\"?"}},
    {"wrong_type_string_for_number.json", {"$.plant.m1 = \"8\"", "must be a number"}},
    {"negative_mass.json", {"$.plant.m0 = -3", "must be > 0"}},
    {"theta_out_of_range.json", {"$.controller.adrc.feedback.theta1[1] = 1.2", "(0, 1)"}},
    {"delta_zero.json", {"$.controller.adrc.feedback.delta2 = 0", "must be > 0"}},
    {"plant_step_zero.json", {"$.simulation.plant_step = 0", "must be > 0"}},
    {"sample_time_not_multiple.json",
     {"$.controller.sample_time = 0.0015", "whole multiple", "$.simulation.plant_step = 0.001"}},
    {"unknown_controller.json",
     {"$.controller.name = \"pid\"", "unknown controller", "\"fuzzy-adrc\"", "\"adrc\"",
      "\"ladrc\"", "\"ctc-pd\""}},
    {"controller_name_typo.json",
     {"$.controller.name = \"fuzzy_adrc\"", "did you mean \"fuzzy-adrc\"?"}},
    {"per_channel_wrong_length.json",
     {"$.controller.ctc_pd.kp = [100,100,100]", "array of 4 numbers", "got 3"}},
    {"syntax_error.json", {"syntax_error.json:5:13: JSON syntax error", "unexpected ','"}},
    {"missing_schema.json", {"$.schema", "missing required key", "adrc.scenario/1"}},
    {"wrong_schema_version.json",
     {"$.schema = \"adrc.scenario/2\"", "unsupported schema", "\"adrc.scenario/1\""}},
    {"torque_limit_negative.json", {"$.plant.actuators.torque_limit[2] = -1", "must be > 0"}},
    {"torque_limit_in_controller.json",
     {"$.controller.linearization.torque_limit = 20", "the torque limits are the robot's",
      "$.plant.actuators.torque_limit"}},
    {"noise_outside_plant.json", {"$.noise = {", "$.plant.sensors.q.noise"}},
    {"negative_encoder_counts.json", {"$.plant.sensors.encoder_counts[1] = -4096"}},
    {"latency_not_whole.json",
     {"$.plant.sensors.latency = 0.0015", "must be a whole number of control periods"}},
    {"negative_lag.json", {"$.plant.actuators.lag[3] = -0.001", "must be >= 0"}},
    {"zero_rate_limit.json", {"$.plant.actuators.rate_limit = 0", "must be > 0"}},
    {"unknown_velocity_source.json",
     {"$.plant.sensors.v.source = \"tacho\"", "allowed: \"measured\", \"encoder\""}},
    {"failure_bound_zero.json", {"$.simulation.failure.tracking_error = 0", "must be > 0"}},
    {"evaluation_start_negative.json", {"$.simulation.evaluation_start = -1", "must be >= 0"}},
    {"hold_interval_not_multiple.json",
     {"$.disturbance.hold_interval = 0.0025", "whole multiple", "$.simulation.plant_step"}},
    {"duration_not_multiple.json",
     {"$.simulation.duration = 1.0005", "whole multiple", "$.controller.sample_time = 0.001"}},
    {"negative_noise_sigma.json", {"$.plant.sensors.v.noise[3] = -0.1", "must be >= 0"}},
    {"negative_friction.json", {"$.plant.viscous[1] = -0.5", "must be >= 0"}},
    {"negative_disturbance_amplitude.json", {"$.disturbance.amplitude = -5", "must be >= 0"}},
    {"bad_rule_term.json",
     {"$.controller.adrc.rules.delta_b1[0][3] = \"XX\"", "NB, NM, NS, ZO, PS, PM, PB"}},
    {"duplicate_key.json", {"$.plant.m0", "duplicate key"}},
    {"unknown_trajectory_type.json",
     {"$.trajectory.type = \"spline\"", "\"linear_plus_sine\"", "\"sampled\""}},
    {"nominal_model_zero_length.json", {"$.nominal_model.l2 = 0", "must be > 0"}},
    {"out_of_reach.json", {"$.trajectory", "beyond the arm's reach"}},
    {"missing_csv.json",
     {"$.trajectory.csv = \"no_such_file.csv\"", "no_such_file.csv: cannot read",
      "No such file or directory"}},
    {"non_monotonic_time.json",
     {"$.trajectory.csv = \"non_monotonic_time.csv\"", "non_monotonic_time.csv:5: t = 0.9",
      "strictly increasing"}},
    {"bad_csv_value.json",
     {"$.trajectory.csv = \"bad_value.csv\"", "bad_value.csv:3: column x_a = \"abc\""}},
    {"heading_string.json", {"$.initial_state.heading = \"north\"", "number or null"}},
    {"initial_q_scalar.json", {"$.initial_state.q = 0", "must be an array of 5 numbers"}},
    {"seed_negative.json", {"$.seed = -1", "must be an integer"}},
    {"not_an_object.json", {"$ = [1,2,3]", "must be an object"}},
    {"section_not_object.json", {"$.plant = [22,8,4]", "must be an object"}},
    {"smooth_start_negative.json", {"$.trajectory.smooth_start = -0.5", "must be >= 0"}},
    {"smooth_start_not_shorter_than_run.json",
     {"$.trajectory.smooth_start = 2", "must be >= 0 and < $.simulation.duration = 2 [s]"}},
    {"feedforward_not_bool.json", {"$.controller.feedforward = 1", "must be"}},
};

INSTANTIATE_TEST_SUITE_P(ScenarioBadFiles, ScenarioBadFileTest, ::testing::ValuesIn(kBadCases),
                         [](const ::testing::TestParamInfo<BadCase>& info) {
                           std::string name = info.param.file;
                           name = name.substr(0, name.find('.'));
                           return name;
                         });

TEST(ScenarioJsonTest, EveryBadScenarioFileIsInTheTable) {
  std::set<std::string> listed;
  for (const BadCase& c : kBadCases) listed.insert(c.file);
  for (const auto& entry : fs::directory_iterator(BadDir())) {
    if (entry.path().extension() == ".json") {
      EXPECT_EQ(listed.count(entry.path().filename().string()), 1u) << entry.path();
    }
  }
}

// ---- sampled trajectories from CSV ----

TEST(ScenarioSampledTrajectoryTest, CsvKnotsOfASmoothFunctionInterpolate) {
  TempDir dir;
  // X_d(t) = [0.5 t + 0.1 sin t, 0.1 cos 2t, 0.5 t, 0.05 sin t], knots every 0.05 s on [0, 10].
  auto x = [](double t) {
    return Eigen::Vector4d(0.5 * t + 0.1 * std::sin(t), 0.1 * std::cos(2 * t), 0.5 * t,
                           0.05 * std::sin(t));
  };
  auto xdot = [](double t) {
    return Eigen::Vector4d(0.5 + 0.1 * std::cos(t), -0.2 * std::sin(2 * t), 0.5,
                           0.05 * std::cos(t));
  };
  std::ostringstream csv;
  csv.precision(17);
  csv << "t,x_a,y_a,x_c,y_c\r\n";  // CRLF line ends are fine
  for (int k = 0; k <= 200; ++k) {
    const double t = 0.05 * k;
    const Eigen::Vector4d p = x(t);
    csv << t << "," << p[0] << ", " << p[1] << "," << p[2] << "," << p[3] << "\r\n";
  }
  fs::create_directories(dir.path() / "data");
  WriteText(dir.path() / "data" / "smooth.csv", csv.str());
  WriteText(dir.path() / "sampled.json", R"({
    "schema": "adrc.scenario/1",
    "trajectory": {"type": "sampled", "csv": "data/smooth.csv"},
    "simulation": {"duration": 10}
  })");
  const Scenario s = LoadScenarioFile((dir.path() / "sampled.json").string());
  ASSERT_EQ(s.trajectory.kind, TaskTrajectory::Kind::kSampled);
  EXPECT_EQ(s.trajectory.sampled.time.size(), 201u);
  EXPECT_EQ(s.trajectory.source, (dir.path() / "data" / "smooth.csv").lexically_normal().string());
  double max_position_error = 0, max_velocity_error = 0;
  for (double t = 1.0; t <= 9.0; t += 0.0123) {  // away from the natural-spline ends
    const TaskSample r = s.trajectory.Evaluate(t);
    max_position_error = std::max(max_position_error, (r.position - x(t)).cwiseAbs().maxCoeff());
    max_velocity_error = std::max(max_velocity_error, (r.velocity - xdot(t)).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(max_position_error, 1e-6);
  EXPECT_LT(max_velocity_error, 1e-4);
  // At the knots the spline is exact.
  EXPECT_NEAR(s.trajectory.Evaluate(5.0).position[0], x(5.0)[0], 1e-12);
  // The embedded form round-trips.
  ExpectSameScenario(RoundTrip(s), s);
}

TEST(ScenarioSampledTrajectoryTest, CsvProblemsNameTheLine) {
  TempDir dir;
  auto error = [&](const std::string& text) {
    WriteText(dir.path() / "t.csv", text);
    try {
      SampledTrajectory out;
      LoadTrajectoryCsv((dir.path() / "t.csv").string(), &out);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(error("time,x_a,y_a,x_c,y_c\n0,0,0,0,0\n1,0,0,0,0\n").find("t.csv:1: header"),
            std::string::npos);
  EXPECT_NE(error("t,x_a,y_a,x_c,y_c\n0,0,0,0,0\n1,0,0,0\n").find("t.csv:3: expected 5"),
            std::string::npos);
  EXPECT_NE(error("t,x_a,y_a,x_c,y_c\n0,0,0,0,0\n").find("at least 2 data rows"),
            std::string::npos);
  EXPECT_NE(error("t,x_a,y_a,x_c,y_c\n0,0,0,0,0\n\n1,0,0,0,nan\n").find("t.csv:4: column y_c"),
            std::string::npos);
  EXPECT_NE(error("").find("empty file"), std::string::npos);
  EXPECT_EQ(error("t,x_a,y_a,x_c,y_c\n0,0,0,0,0\n1,1e-3,0,0,0\n\n"), "(no error)");
}

// ---- the strict reader's helpers ----

TEST(ScenarioJsonReaderTest, EditDistanceAndSuggestions) {
  EXPECT_EQ(EditDistance("plant_stpe", "plant_step"), 1u);  // transposition
  EXPECT_EQ(EditDistance("gama1", "gamma1"), 1u);
  EXPECT_EQ(EditDistance("abc", ""), 3u);
  EXPECT_EQ(ClosestMatch("gama1", {"gamma1", "gamma2", "eta1"}), "gamma1");
  EXPECT_EQ(ClosestMatch("Plant", {"plant", "noise"}), "plant");
  EXPECT_EQ(ClosestMatch("x", {"b", "r"}), "b");
  EXPECT_EQ(ClosestMatch("zzzz", {"plant", "noise"}), "");
}

TEST(ScenarioJsonReaderTest, LineColumnOfByte) {
  const std::string text = "{\n  \"a\": 1,\n  x\n}";
  EXPECT_EQ(LineColumnOfByte(text, 1), (std::pair<std::size_t, std::size_t>{1, 1}));
  EXPECT_EQ(LineColumnOfByte(text, 3), (std::pair<std::size_t, std::size_t>{2, 1}));
  EXPECT_EQ(LineColumnOfByte(text, 15), (std::pair<std::size_t, std::size_t>{3, 3}));
  try {
    ParseJsonStrict(text, "t.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("t.json:3:3: JSON syntax error", 0), 0u) << e.what();
  }
}

TEST(ScenarioJsonReaderTest, DuplicateKeysInNestedArraysAreFoundWithTheirPath) {
  try {
    ParseJsonStrict(R"({"a": [1, {"b": 2}, {"c": [0, {"d": 1, "d": 2}]}]})", "t.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "t.json: $.a[2].c[1].d: duplicate key (a key may appear only "
              "once in an object)");
  }
  EXPECT_NO_THROW(
      ParseJsonStrict(R"({"a": {"x": 1}, "b": {"x": 2}, "c": [{"x": 1}, {"x": 2}]})", "t.json"));
}

TEST(ScenarioJsonReaderTest, NumberOverflowIsAnInputErrorWithThePath) {
  for (const auto& [text, path] :
       {std::pair<std::string, std::string>{R"({"plant": {"m0": 1e999}})", "$.plant.m0 = 1e999"},
        {R"({"a": [1, 2, -1e400]})", "$.a[2] = -1e400"}}) {
    try {
      ParseJsonStrict(text, "t.json");
      FAIL() << "no error for " << text;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what,
                "t.json: " + path +
                    ": must be a finite number (the literal is beyond the range of a double)");
    }
  }
}

TEST(ScenarioJsonReaderTest, IntegerChecksTheLowerBoundOfNonNegativeLiterals) {
  // 0 and 3 are parsed as unsigned integers by nlohmann: the lower bound must still apply.
  const std::string source = "t.json";  // JsonNode keeps a reference to it
  const nlohmann::json j = ParseJsonStrict(R"({"runs": 0, "n": 3, "m": -2})", source);
  const JsonNode root(j, "$", source);
  JsonObjectReader obj = root.Object();
  EXPECT_THROW(obj.Required("runs").Integer(1, 10), InputError);
  EXPECT_EQ(obj.Required("n").Integer(1, 10), 3);
  EXPECT_THROW(obj.Required("n").Integer(4, 10), InputError);
  EXPECT_EQ(obj.Required("m").Integer(-5, 10), -2);
  EXPECT_THROW(obj.Required("m").Integer(0, 10), InputError);
  try {
    obj.Required("runs").Integer(1, 10);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("$.runs = 0: must be an integer in [1, 10]"),
              std::string::npos)
        << e.what();
  }
}

TEST(ScenarioJsonReaderTest, FormatNumberRoundTrips) {
  for (double x : {0.1, 1.0 / 3.0, 1e-300, 22.0, -3.0, 0.0015, 6.02214076e23}) {
    EXPECT_EQ(std::stod(FormatNumber(x)), x) << FormatNumber(x);
  }
  EXPECT_EQ(FormatNumber(22.0), "22");
  EXPECT_EQ(FormatNumber(0.1), "0.1");
}

}  // namespace
}  // namespace adrc

namespace adrc {
namespace {

// A run that could not finish is refused while loading, quickly (before the reach check walks
// the reference), naming the JSON path, the value and the limit.
std::string TimedFromJsonError(const std::string& simulation, const std::string& controller) {
  const auto start = std::chrono::steady_clock::now();
  const std::string msg =
      FromJsonError(json::parse(R"({"schema": "adrc.scenario/1", "simulation": )" + simulation +
                                R"(, "controller": )" + controller + "}"));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1)) << msg;
  return msg;
}

TEST(ScenarioJsonTest, RunsThatCannotFinishAreRefusedQuickly) {
  EXPECT_EQ(TimedFromJsonError(R"({"duration": 1e9})", R"({"sample_time": 0.001})"),
            "$.simulation.duration = 1e+09: must be <= 1e+05 [s] (the longest run allowed)");
  EXPECT_EQ(TimedFromJsonError(R"({"plant_step": 1e-12})", R"({"sample_time": 0.001})"),
            "$.simulation.plant_step = 1e-12: gives 1e+09 plant steps per control period "
            "($.controller.sample_time = 0.001); at most 10000 are allowed");
  EXPECT_EQ(
      TimedFromJsonError(R"({"duration": 1e5, "plant_step": 1e-5})", R"({"sample_time": 0.001})"),
      "$.simulation.duration = 1e+05: gives 1e+10 plant steps of "
      "$.simulation.plant_step = 1e-05 s; at most 1e+09 are allowed");
}

}  // namespace
}  // namespace adrc
