// End-to-end tests of the `adrc` command line: the built binary (ADRC_BINARY) is run through
// std::system with stdout and stderr captured in files of a per-test scratch directory.
//
// Properties: --help on the program and both subcommands; same seed, same bytes (result.json,
// trace.csv, compare.json whatever the thread count); result.json and trace.csv contents;
// bad input rejected with exit code 2, a message naming the JSON path and the value, and no
// output at all; an unstable gain set ends with exit code 3 and status "diverged".
//
// To keep the suite fast the runs use scenarios/paper-ahead.json shortened to 5 s (5,000
// control steps) and --no-figures (the figures are tested in tests/plot).

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "adrc/version.h"
#include "src/io/inputs/scenario_json.h"
#include "src/io/reports/trace_csv.h"
#include "tests/cli/cli_test_util.h"

namespace adrc {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace cli_test;  // NOLINT(build/namespaces)

// scenarios/paper-ahead.json with `edit` applied, written to dir/name.
template <typename Edit>
fs::path WriteScenario(const TempDir& dir, const std::string& name, Edit edit) {
  return WriteEditedScenario(dir, "scenarios/paper-ahead.json", name, edit);
}

// paper-ahead shortened to 5 s: 5,000 control steps.
fs::path ShortScenario(const TempDir& dir) {
  return WriteScenario(dir, "short.json", [](json& j) { j["simulation"]["duration"] = 5; });
}

constexpr long kShortSteps = 5000;

std::vector<std::string> SplitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  std::string f;
  while (std::getline(in, f, ',')) fields.push_back(f);
  return fields;
}

// ---- help and usage ----

TEST(CliHelpTest, ProgramHelpListsTheSubcommands) {
  const TempDir dir;
  const CommandResult r = RunAdrc(dir, "--help");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, {"Usage:", "simulate", "compare", "--version"}));
}

TEST(CliHelpTest, SimulateHelpListsItsOptions) {
  const TempDir dir;
  const CommandResult r = RunAdrc(dir, "simulate --help");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, {"Usage:", "scenario", "--controller", "--gains", "--seed", "--out",
                               "--no-trace", "--no-figures"}));
}

TEST(CliHelpTest, CompareHelpListsItsOptions) {
  const TempDir dir;
  const CommandResult r = RunAdrc(dir, "compare --help");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, {"Usage:", "scenario", "--seeds", "--seed", "--controllers",
                               "--gains", "--threads", "--out", "--no-figures"}));
}

TEST(CliHelpTest, VersionNamesTheVersionAndCommit) {
  const TempDir dir;
  const CommandResult r = RunAdrc(dir, "--version");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, {kVersion, kGitCommit}));
}

// Exit code 1 = usage error (src/cli/main.cc).
TEST(CliUsageTest, NoSubcommandPrintsTheUsageAndFails) {
  const TempDir dir;
  const CommandResult r = RunAdrc(dir, "");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(Contains(r.err, {"Usage:", "simulate", "compare"}));
}

TEST(CliUsageTest, UnknownFlagIsAUsageError) {
  const TempDir dir;
  const CommandResult r = RunAdrc(dir, "simulate " + Quote(ShortScenario(dir)) + " --bogus");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(Contains(r.err, {"--bogus"}));
}

TEST(CliUsageTest, MissingScenarioArgumentIsAUsageError) {
  const TempDir dir;
  const CommandResult r = RunAdrc(dir, "compare");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(Contains(r.err, {"scenario"}));
}

// ---- simulate ----

std::string SimulateArgs(const fs::path& scenario, int seed, const fs::path& out) {
  return "simulate " + Quote(scenario) + " --seed " + std::to_string(seed) + " --out " +
         Quote(out) + " --no-figures";
}

TEST(CliSimulateTest, SameSeedGivesTheSameBytes) {
  const TempDir dir;
  const fs::path scenario = ShortScenario(dir);
  for (const char* d : {"D1", "D2"}) {
    const CommandResult r = RunAdrc(dir, SimulateArgs(scenario, 3, dir / d));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(Contains(r.out, {"completed after 5000 steps"}));
  }
  for (const char* file : {"result.json", "trace.csv"}) {
    const std::string a = ReadFile(dir / "D1" / file), b = ReadFile(dir / "D2" / file);
    EXPECT_FALSE(a.empty()) << file;
    EXPECT_TRUE(a == b) << file << " differs between two runs with the same seed";
  }
}

TEST(CliSimulateTest, DifferentSeedGivesADifferentTrace) {
  const TempDir dir;
  const fs::path scenario = ShortScenario(dir);
  ASSERT_EQ(RunAdrc(dir, SimulateArgs(scenario, 3, dir / "D1")).exit_code, 0);
  ASSERT_EQ(RunAdrc(dir, SimulateArgs(scenario, 4, dir / "D3")).exit_code, 0);
  EXPECT_FALSE(ReadFile(dir / "D1/trace.csv") == ReadFile(dir / "D3/trace.csv"));
  const json a = ReadJson(dir / "D1/result.json"), b = ReadJson(dir / "D3/result.json");
  EXPECT_EQ(a["run"]["seed"], 3);
  EXPECT_EQ(b["run"]["seed"], 4);
  EXPECT_NE(a["run"]["metrics"]["sum"]["itae"], b["run"]["metrics"]["sum"]["itae"]);
}

TEST(CliSimulateTest, ResultJsonHasStatusResolvedScenarioAndProgram) {
  const TempDir dir;
  const fs::path scenario = ShortScenario(dir);
  const CommandResult r = RunAdrc(dir, SimulateArgs(scenario, 3, dir / "D1"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = ReadJson(dir / "D1/result.json");
  EXPECT_EQ(j["schema"], "adrc.result/1");
  EXPECT_EQ(j["controller"], "fuzzy-adrc");
  EXPECT_EQ(j["scenario_file"], scenario.string());
  EXPECT_TRUE(j["gains_file"].is_null());
  EXPECT_EQ(j["program"]["version"], kVersion);
  EXPECT_EQ(j["program"]["git_commit"], kGitCommit);
  EXPECT_EQ(j["run"]["status"], "completed");
  EXPECT_FALSE(j["run"].contains("divergence_reason"));
  EXPECT_EQ(j["run"]["seed"], 3);
  EXPECT_EQ(j["run"]["steps"], kShortSteps);
  const json& m = j["run"]["metrics"];
  for (const char* ch : {"x_a", "y_a", "x_c", "y_c"}) {
    for (const char* k : {"itae", "iae", "ise", "rms", "max_abs"}) {
      ASSERT_TRUE(m["channels"][ch][k].is_number()) << ch << "." << k;
      EXPECT_GE(m["channels"][ch][k].get<double>(), 0.0) << ch << "." << k;
    }
  }
  EXPECT_NEAR(m["duration"].get<double>(), 5.0, 1e-9);
  // The resolved scenario: every field, exactly as the library resolves the file.
  const Scenario resolved = LoadScenarioFile(scenario.string());
  EXPECT_EQ(j["scenario"], ScenarioToJson(resolved));
  EXPECT_EQ(j["scenario_hash"], ScenarioHash(resolved));
  EXPECT_EQ(j["scenario"]["schema"], "adrc.scenario/1");
  EXPECT_EQ(j["scenario"]["simulation"]["duration"], 5.0);
  EXPECT_EQ(j["scenario"]["trajectory"]["x_a"]["offset"], 0.15);
  EXPECT_TRUE(j["scenario"]["controller"]["adrc"]["eso"]["gamma1"].is_number());
}

TEST(CliSimulateTest, TraceCsvHasTheDocumentedHeaderAndOneRowPerStep) {
  const TempDir dir;
  ASSERT_EQ(RunAdrc(dir, SimulateArgs(ShortScenario(dir), 3, dir / "D1")).exit_code, 0);
  const std::vector<std::string> lines = SplitLines(ReadFile(dir / "D1/trace.csv"));
  ASSERT_EQ(static_cast<long>(lines.size()), kShortSteps + 1);
  // As documented in src/io/reports/trace_csv.h and docs/output-format.md.
  const std::string header =
      "t,q_xc,q_yc,q_phi,q_theta1,q_theta2,v_wl,v_wr,v_j1,v_j2,"
      "X_xa,X_ya,X_xc,X_yc,Xd_xa,Xd_ya,Xd_xc,Xd_yc,dXd_xa,dXd_ya,dXd_xc,dXd_yc,"
      "ddXd_xa,ddXd_ya,ddXd_xc,ddXd_yc,e_xa,e_ya,e_xc,e_yc,"
      "z1_xa,z2_xa,z3_xa,z1_ya,z2_ya,z3_ya,z1_xc,z2_xc,z3_xc,z1_yc,z2_yc,z3_yc,"
      "u_xa,u_ya,u_xc,u_yc,tau_l,tau_r,tau_1,tau_2,F_x,F_y,"
      "b1_xa,b2_xa,b1_ya,b2_ya,b1_xc,b2_xc,b1_yc,b2_yc,sigma_min_J,saturated,"
      "qm_xc,qm_yc,qm_phi,qm_theta1,qm_theta2,vm_wl,vm_wr,vm_j1,vm_j2,"
      "tau_applied_l,tau_applied_r,tau_applied_1,tau_applied_2,sat_l,sat_r,sat_1,sat_2";
  EXPECT_EQ(lines[0], header);
  const std::vector<std::string> names = SplitFields(header);
  EXPECT_EQ(names, TraceColumnNames());
  const std::size_t n = names.size();
  for (long k = 1; k <= kShortSteps; ++k) {
    const std::vector<std::string> f = SplitFields(lines[static_cast<std::size_t>(k)]);
    ASSERT_EQ(f.size(), n) << "row " << k;
    const double t = std::stod(f[0]);
    ASSERT_NEAR(t, 1e-3 * static_cast<double>(k - 1), 1e-9) << "row " << k;
    ASSERT_TRUE(f[n - 1] == "0" || f[n - 1] == "1") << "row " << k;
    // The disturbance force is within ±5 N.
    ASSERT_LE(std::abs(std::stod(f[50])), 5.0) << "row " << k;
    ASSERT_LE(std::abs(std::stod(f[51])), 5.0) << "row " << k;
  }
}

TEST(CliSimulateTest, GainSetForTheRequestedControllerIsUsed) {
  const TempDir dir;
  const fs::path gains = dir / "adrc-gains.json";
  WriteFile(gains, R"({"schema": "adrc.gains/1",
                       "controller": {"name": "adrc", "ctc_pd": {"kp": 400}},
                       "provenance": {"note": "test"}})");
  const CommandResult r = RunAdrc(dir, SimulateArgs(ShortScenario(dir), 1, dir / "D") +
                                           " --controller adrc --gains " + Quote(gains));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = ReadJson(dir / "D/result.json");
  EXPECT_EQ(j["controller"], "adrc");
  EXPECT_EQ(j["gains_file"], gains.string());
  EXPECT_EQ(j["scenario"]["controller"]["name"], "adrc");
  EXPECT_EQ(j["scenario"]["controller"]["ctc_pd"]["kp"], 400.0);
}

TEST(CliSimulateTest, UnstableGainsDivergeWithExitCode3) {
  const TempDir dir;
  const fs::path scenario = WriteScenario(dir, "unstable.json", [](json& j) {
    j["simulation"]["duration"] = 5;
    j["simulation"]["failure"] = {
        {"tracking_error", nullptr}, {"saturation_time", nullptr}, {"heading_change", nullptr}};
    j["controller"] = {
        {"name", "ctc-pd"}, {"sample_time", 0.001}, {"ctc_pd", {{"kp", 4e6}, {"kd", 4e3}}}};
  });
  const CommandResult r = RunAdrc(dir, SimulateArgs(scenario, 1, dir / "D"));
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  EXPECT_TRUE(Contains(r.out, {"diverged"}));
  const json j = ReadJson(dir / "D/result.json");
  EXPECT_EQ(j["run"]["status"], "diverged");
  ASSERT_TRUE(j["run"]["divergence_reason"].is_string());
  EXPECT_FALSE(j["run"]["divergence_reason"].get<std::string>().empty());
  const long steps = j["run"]["steps"].get<long>();
  EXPECT_GT(steps, 0);
  EXPECT_LT(steps, kShortSteps);
  // The trace holds the steps that were run.
  EXPECT_EQ(static_cast<long>(SplitLines(ReadFile(dir / "D/trace.csv")).size()), steps + 1);
}

// ---- compare ----

TEST(CliCompareTest, ThreadCountDoesNotChangeTheBytes) {
  const TempDir dir;
  const fs::path scenario = ShortScenario(dir);
  for (const char* threads : {"1", "2"}) {
    const CommandResult r =
        RunAdrc(dir, "compare " + Quote(scenario) + " --seeds 3 --threads " + threads +
                         " --no-figures --out " + Quote(dir / (std::string("C") + threads)));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(Contains(r.out, {"fuzzy-adrc", "adrc", "ladrc", "ctc-pd", "*", "0/3"}));
  }
  const std::string a = ReadFile(dir / "C1/compare.json"), b = ReadFile(dir / "C2/compare.json");
  EXPECT_FALSE(a.empty());
  EXPECT_TRUE(a == b) << "compare.json depends on the thread count";
  for (const char* c : {"fuzzy-adrc", "adrc", "ladrc", "ctc-pd"}) {
    const std::string name = std::string("figure-data/") + c + ".csv";
    EXPECT_TRUE(ReadFile(dir / "C1" / name) == ReadFile(dir / "C2" / name)) << name;
  }
  const json j = json::parse(a);
  EXPECT_EQ(j["schema"], "adrc.compare/1");
  EXPECT_EQ(j["seeds"], json::array({1, 2, 3}));
  ASSERT_EQ(j["controllers"].size(), 4u);
  for (const json& c : j["controllers"]) {
    EXPECT_EQ(c["runs"].size(), 3u);
    EXPECT_EQ(c["diverged_runs"], 0);
    EXPECT_TRUE(c["itae"]["sum"]["mean"].is_number());
  }
  EXPECT_TRUE(j["lowest_mean_itae"]["sum"].is_string());
}

// ---- bad input: exit code 2, a message naming what is wrong, and no output at all ----

void ExpectRejected(const TempDir& dir, const std::string& args,
                    std::initializer_list<std::string> message_parts) {
  const fs::path out = dir / "out";
  const CommandResult r = RunAdrc(dir, args + " --out " + Quote(out));
  EXPECT_EQ(r.exit_code, 2) << args << "\nstdout: " << r.out << "\nstderr: " << r.err;
  EXPECT_TRUE(Contains(r.err, message_parts)) << args;
  EXPECT_FALSE(fs::exists(out)) << args << ": an output directory was created";
  // Nothing else appeared in the scratch directory either (no temp files).
  for (const auto& entry : fs::directory_iterator(dir.path())) {
    const std::string name = entry.path().filename().string();
    EXPECT_TRUE(name.ends_with(".json")) << args << ": unexpected " << entry.path();
  }
}

TEST(CliBadInputTest, MissingScenarioFile) {
  const TempDir dir;
  const std::string missing = (dir / "no-such-scenario.json").string();
  ExpectRejected(dir, "simulate " + Quote(missing), {"no-such-scenario.json", "cannot read"});
  ExpectRejected(dir, "compare " + Quote(missing), {"no-such-scenario.json", "cannot read"});
}

TEST(CliBadInputTest, BadFieldNamesThePathAndTheValue) {
  const TempDir dir;
  const fs::path bad = WriteScenario(dir, "bad-mass.json", [](json& j) { j["plant"]["m0"] = -1; });
  ExpectRejected(dir, "simulate " + Quote(bad), {"bad-mass.json", "$.plant.m0 = -1", "> 0"});
  ExpectRejected(dir, "compare " + Quote(bad), {"bad-mass.json", "$.plant.m0 = -1", "> 0"});
}

TEST(CliBadInputTest, UnknownControllerListsTheAllowedNames) {
  const TempDir dir;
  ExpectRejected(dir, "simulate " + Quote(ShortScenario(dir)) + " --controller nope",
                 {"nope", "fuzzy-adrc, adrc, ladrc, ctc-pd"});
  ExpectRejected(dir, "compare " + Quote(ShortScenario(dir)) + " --controllers adrc,nope",
                 {"nope", "fuzzy-adrc, adrc, ladrc, ctc-pd"});
}

TEST(CliBadInputTest, ZeroSeeds) {
  const TempDir dir;
  ExpectRejected(dir, "compare " + Quote(ShortScenario(dir)) + " --seeds 0", {"--seeds", "0"});
}

TEST(CliBadInputTest, GainSetForAnotherControllerNamesBoth) {
  const TempDir dir;
  const fs::path gains = dir / "adrc-gains.json";
  WriteFile(gains, R"({"schema": "adrc.gains/1", "controller": {"name": "adrc"}})");
  ExpectRejected(
      dir, "simulate " + Quote(ShortScenario(dir)) + " --controller ladrc --gains " + Quote(gains),
      {"adrc-gains.json", "\"adrc\"", "\"ladrc\""});
}

TEST(CliBadInputTest, BadGainSetFieldNamesThePath) {
  const TempDir dir;
  const fs::path gains = dir / "bad-gains.json";
  WriteFile(gains, R"({"schema": "adrc.gains/1",
                       "controller": {"name": "adrc", "adrc": {"feedback": {"theta1": 1.5}}}})");
  ExpectRejected(dir, "simulate " + Quote(ShortScenario(dir)) + " --gains " + Quote(gains),
                 {"bad-gains.json", "$.controller.adrc.feedback.theta1 = 1.5", "(0, 1)"});
}

// ---- --model: the controller's nominal model from a model file ----

// An adrc.model/1 file: the paper's values with `m2` and `J0` as given.
fs::path WriteModelFile(const TempDir& dir, const std::string& name, double m2, double J0) {
  const json model = {{"m0", 22},
                      {"m1", 8},
                      {"m2", m2},
                      {"l1", 0.5},
                      {"l2", 0.35},
                      {"J0", J0},
                      {"J1", 0.04},
                      {"J2", 0.03},
                      {"r", 0.1},
                      {"b", 0.25},
                      {"d", 0.1},
                      {"g", 9.81},
                      {"viscous", {0, 0, 0, 0}}};
  const fs::path path = dir / name;
  WriteFile(path, json({{"schema", "adrc.model/1"}, {"model", model}}).dump(2));
  return path;
}

double SumItae(const json& result) {
  double sum = 0;
  for (const auto& [name, channel] : result["run"]["metrics"]["channels"].items()) {
    sum += channel["itae"].get<double>();
  }
  return sum;
}

TEST(CliModelTest, SimulateWithTheNominalValuesChangesNothingAndAnotherModelDoes) {
  const TempDir dir;
  const fs::path scenario = ShortScenario(dir);
  const std::string base = "simulate " + Quote(scenario) + " --seed 3 --no-figures";
  ASSERT_EQ(RunAdrc(dir, base + " --out " + Quote(dir / "plain")).exit_code, 0);
  const fs::path same = WriteModelFile(dir, "same.json", 4, 1.15);
  const fs::path heavy = WriteModelFile(dir, "heavy.json", 6, 1.5);
  ASSERT_EQ(
      RunAdrc(dir, base + " --model " + Quote(same) + " --out " + Quote(dir / "same")).exit_code,
      0);
  const CommandResult r =
      RunAdrc(dir, base + " --model " + Quote(heavy) + " --out " + Quote(dir / "heavy"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadFile(dir / "plain/trace.csv"), ReadFile(dir / "same/trace.csv"));
  const json plain = ReadJson(dir / "plain/result.json");
  const json heavy_result = ReadJson(dir / "heavy/result.json");
  EXPECT_TRUE(plain["model_file"].is_null());
  EXPECT_EQ(heavy_result["model_file"], heavy.string());
  EXPECT_EQ(heavy_result["scenario"]["nominal_model"]["m2"], 6);
  EXPECT_EQ(heavy_result["scenario"]["plant"]["m2"], 4);  // the simulated robot is unchanged
  EXPECT_NE(SumItae(plain), SumItae(heavy_result));
}

TEST(CliModelTest, CompareRecordsTheModelFile) {
  const TempDir dir;
  const fs::path heavy = WriteModelFile(dir, "heavy.json", 6, 1.5);
  const CommandResult r =
      RunAdrc(dir, "compare " + Quote(ShortScenario(dir)) + " --seeds 1 --controllers adrc " +
                       "--no-figures --model " + Quote(heavy) + " --out " + Quote(dir / "c"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = ReadJson(dir / "c/compare.json");
  EXPECT_EQ(j["model_file"], heavy.string());
  EXPECT_EQ(j["scenario"]["nominal_model"]["J0"], 1.5);
}

TEST(CliBadInputTest, BadModelFileIsRefusedByEverySubcommandThatTakesIt) {
  const TempDir dir;
  const fs::path model = dir / "model.json";
  WriteFile(model, R"({"schema": "adrc.model/1", "model": {"m0": 22}})");
  const std::string s = Quote(ShortScenario(dir));
  const std::string m = " --model " + Quote(model);
  for (const std::string& args :
       {"simulate " + s + m, "compare " + s + m, "robustness " + s + " --runs 2" + m,
        "tune " + s + " --controller adrc --budget 2" + m}) {
    ExpectRejected(dir, args, {"model.json", "$.model"});
  }
  ExpectRejected(dir, "simulate " + s + " --model " + Quote(dir / "missing.json"),
                 {"missing.json"});
}

// ---- tune: Ctrl-C writes the best-so-far and a resumable checkpoint ----

// Runs `adrc <args>` in the background, waits until `file` exists (the job is under way), lets
// it run `extra_s` more seconds, sends SIGINT and returns the exit status; stdout and stderr go
// to dir/bg.out and dir/bg.err.
int InterruptWhenExists(const TempDir& dir, const std::string& args, const fs::path& file,
                        double extra_s) {
  const std::string rc = (dir / "bg.rc").string();
  const std::string script = AdrcBinary() + " " + args + " >" + Quote(dir / "bg.out") + " 2>" +
                             Quote(dir / "bg.err") + " & pid=$!; for i in $(seq 1 1200); do [ -e " +
                             Quote(file) + " ] && break; sleep 0.05; done; sleep " +
                             std::to_string(extra_s) + "; kill -INT $pid; wait $pid; echo $? >" +
                             Quote(rc);
  EXPECT_EQ(std::system(("sh -c " + Quote(script)).c_str()), 0);
  return std::stoi(ReadFile(rc));
}

// `adrc tune` of ladrc on the 5 s scenario into `out`, with `settings`.
std::string ShortTuneJob(const TempDir& dir, const fs::path& out, const std::string& settings) {
  return "tune " + Quote(ShortScenario(dir)) + " --controller ladrc " + settings + " --out " +
         Quote(out);
}

TEST(CliTuneTest, SigintWritesTheBestSoFarAndResumeContinuesFromTheCheckpoint) {
  const TempDir dir;
  const fs::path out = dir / "tune";
  const std::string job =
      ShortTuneJob(dir, out,
                   "--budget 100000 --train-seeds 4 --validate-seeds 2 --threads 2 "
                   "--checkpoint-every 5");
  ASSERT_EQ(InterruptWhenExists(dir, job, out / "checkpoint.json", 0.3), 130)
      << ReadFile(dir / "bg.err");
  const std::string stdout_text = ReadFile(dir / "bg.out");
  EXPECT_TRUE(Contains(stdout_text, {"interrupted", "adrc tune --resume"}));
  // The summary says that the stage was interrupted, and no NLopt result code it did not reach.
  EXPECT_TRUE(Contains(stdout_text, {"stage (", "interrupted by the user after"})) << stdout_text;
  EXPECT_EQ(stdout_text.find("MAXEVAL_REACHED"), std::string::npos) << stdout_text;
  const json summary = ReadJson(out / "summary.json");
  EXPECT_EQ(summary["termination"], "interrupted");
  EXPECT_FALSE(summary.contains("validation"));  // no validation of an unfinished search
  const json gains = ReadJson(out / "gains.json");
  EXPECT_EQ(gains["controller"]["name"], "ladrc");
  const std::size_t done = ReadJson(out / "checkpoint.json")["history"].size();
  EXPECT_GE(done, 5u);
  EXPECT_LT(done, 100000u);

  // Resume: the recorded evaluations are replayed, then new ones follow; interrupt again.
  fs::remove(dir / "bg.rc");
  ASSERT_EQ(InterruptWhenExists(dir, "tune --resume " + Quote(out), dir / "bg.err", 1.0), 130)
      << ReadFile(dir / "bg.err");
  EXPECT_TRUE(Contains(ReadFile(dir / "bg.err"),
                       {"resuming, replaying " + std::to_string(done) + " evaluations"}));
  EXPECT_GE(ReadJson(out / "checkpoint.json")["history"].size(), done);
}

TEST(CliBadInputTest, SeedCountsAndSeedsAreBounded) {
  const TempDir dir;
  ExpectRejected(dir, "compare " + Quote(ShortScenario(dir)) + " --seeds 100000000",
                 {"--seeds = 100000000", "[1, 100000]"});
  // A minus sign would wrap around to a huge unsigned seed: a usage error for every command.
  for (const std::string& cmd :
       {"simulate " + Quote(ShortScenario(dir)), "compare " + Quote(ShortScenario(dir)),
        "robustness " + Quote(ShortScenario(dir)),
        "tune " + Quote(ShortScenario(dir)) + " --controller adrc",
        "excite " + Quote(ShortScenario(dir)) + " --out " + Quote(dir / "x.csv")}) {
    const CommandResult r = RunAdrc(dir, cmd + " --seed -1");
    EXPECT_EQ(r.exit_code, 1) << cmd;
    EXPECT_TRUE(
        Contains(r.err, {"--seed", "-1", "must be an integer in [0, 18446744073709551615]"}))
        << cmd;
  }
  EXPECT_FALSE(fs::exists(dir / "x.csv"));
}

// A seed above 2^64 - 1 is refused like a negative one, not clamped to 2^64 - 1.
TEST(CliBadInputTest, SeedsAboveTwoToTheSixtyFourAreRefusedNotClamped) {
  const TempDir dir;
  const std::string s = Quote(ShortScenario(dir));
  const fs::path out = dir / "out";
  for (const std::string& cmd :
       {"simulate " + s, "compare " + s, "robustness " + s, "tune " + s + " --controller adrc"}) {
    for (const std::string seed :
         {"18446744073709551616", "99999999999999999999999", "0x10000000000000000"}) {
      const CommandResult r = RunAdrc(dir, cmd + " --seed " + seed + " --out " + Quote(out));
      EXPECT_EQ(r.exit_code, 1) << cmd << " " << seed << r.err;
      EXPECT_TRUE(
          Contains(r.err, {"--seed", seed, "must be an integer in [0, 18446744073709551615]"}))
          << cmd << ": " << r.err;
      EXPECT_TRUE(r.out.empty()) << r.out;
    }
  }
  EXPECT_FALSE(fs::exists(out));
  // 2^64 - 1 itself is a seed.
  const CommandResult max =
      RunAdrc(dir, "simulate " + s + " --no-trace --seed 18446744073709551615 --out " + Quote(out));
  EXPECT_EQ(max.exit_code, 0) << max.err;
  EXPECT_TRUE(Contains(max.out, {"seed 18446744073709551615"})) << max.out;
}

// A run that writes no trace (or no figures) into an earlier simulate's folder removes that
// run's trace.csv and figures, which would otherwise pass for its own; other files stay, and
// so do the figures in another command's folder.
TEST(CliTest, NoTraceIntoAnOldFolderRemovesTheEarlierRunsTraceAndFigures) {
  const TempDir dir;
  const fs::path out = dir / "run";
  const std::string s = Quote(ShortScenario(dir));
  ASSERT_EQ(RunAdrc(dir, "simulate " + s + " --no-figures --out " + Quote(out)).exit_code, 0);
  ASSERT_TRUE(fs::exists(out / "trace.csv"));
  fs::create_directories(out / "figures");
  WriteFile(out / "figures" / "paths.png", "earlier");  // as an earlier run's figures
  WriteFile(out / "figures" / "heading.data.csv", "earlier");
  WriteFile(out / "figures" / "notes.txt", "the user's");
  const CommandResult figures_only =
      RunAdrc(dir, "simulate " + s + " --no-figures --out " + Quote(out));
  ASSERT_EQ(figures_only.exit_code, 0) << figures_only.err;
  EXPECT_TRUE(Contains(figures_only.out, {"removed the earlier run's figures"}));
  EXPECT_TRUE(fs::exists(out / "trace.csv"));
  EXPECT_FALSE(fs::exists(out / "figures" / "paths.png"));
  EXPECT_FALSE(fs::exists(out / "figures" / "heading.data.csv"));
  EXPECT_TRUE(fs::exists(out / "figures" / "notes.txt"));

  WriteFile(out / "figures" / "torques.svg", "earlier");
  const CommandResult r = RunAdrc(dir, "simulate " + s + " --no-trace --out " + Quote(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, {"removed the earlier run's trace.csv and figures"})) << r.out;
  EXPECT_FALSE(fs::exists(out / "trace.csv"));
  EXPECT_FALSE(fs::exists(out / "figures" / "torques.svg"));
  EXPECT_TRUE(fs::exists(out / "figures" / "notes.txt"));
  EXPECT_TRUE(fs::exists(out / "result.json"));

  fs::remove(out / "figures" / "notes.txt");
  const CommandResult again = RunAdrc(dir, "simulate " + s + " --no-trace --out " + Quote(out));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_FALSE(Contains(again.out, {"removed"})) << again.out;  // nothing left to remove

  // Another command's folder (no result.json: not a simulate's) keeps its figures.
  const fs::path other = dir / "compare";
  fs::create_directories(other / "figures");
  WriteFile(other / "figures" / "heading.png", "compare's");
  const CommandResult into_other =
      RunAdrc(dir, "simulate " + s + " --no-trace --out " + Quote(other));
  ASSERT_EQ(into_other.exit_code, 0) << into_other.err;
  EXPECT_TRUE(fs::exists(other / "figures" / "heading.png"));
}

// The names of the entries of `dir`, sorted.
std::vector<std::string> Listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// `--out ""` would mean the current directory: refused (exit 2) by every command before any
// work, and nothing is written in the directory the command runs in.
TEST(CliBadInputTest, EmptyOutIsRefusedByEveryCommand) {
  const TempDir dir;
  const std::string s = Quote(ShortScenario(dir));
  const std::string cd = "cd " + Quote(dir.path()) + " && ";
  const std::vector<std::string> before = Listing(dir.path());
  for (const std::string& cmd :
       {"simulate " + s, "compare " + s, "robustness " + s, "tune " + s + " --controller adrc",
        std::string("identify --log log.csv"), "excite " + s,
        std::string("export gains.json --format json")}) {
    const CommandResult r = RunAdrc(dir, cmd + " --out ''", cd);
    EXPECT_EQ(r.exit_code, 2) << cmd << ": " << r.err;
    EXPECT_TRUE(Contains(r.err, {"--out is empty", "give a path"})) << cmd << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << cmd << ": " << r.out;
    EXPECT_EQ(Listing(dir.path()), before) << cmd;
  }
  const CommandResult design = RunAdrc(dir, "excite " + s + " --out x.csv --design ''", cd);
  EXPECT_EQ(design.exit_code, 2) << design.err;
  EXPECT_TRUE(Contains(design.err, {"--design is empty"})) << design.err;
  const CommandResult resume = RunAdrc(dir, "tune --resume ''", cd);
  EXPECT_EQ(resume.exit_code, 2) << resume.err;
  EXPECT_TRUE(Contains(resume.err, {"--resume is empty"})) << resume.err;
  EXPECT_EQ(Listing(dir.path()), before);
}

// An --out that cannot be created or written: one rule for every command, exit 2 and a message
// naming the directory, before any work (nothing printed on stdout, nothing created).
TEST(CliBadInputTest, UnwritableOutIsAnInputErrorBeforeAnyWork) {
  const TempDir dir;
  const std::string s = Quote(ShortScenario(dir));
  WriteFile(dir / "file", "not a directory\n");
  const fs::path out = dir / "file" / "out";
  for (const std::string& cmd : {"simulate " + s, "compare " + s, "robustness " + s + " --runs 2",
                                 "tune " + s + " --controller ladrc --budget 3"}) {
    const CommandResult r = RunAdrc(dir, cmd + " --out " + Quote(out));
    EXPECT_EQ(r.exit_code, 2) << cmd << ": " << r.err;
    EXPECT_TRUE(Contains(r.err, {"--out " + out.string(), "cannot create the output directory"}))
        << cmd << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << cmd << ": " << r.out;
  }
  EXPECT_EQ(ReadFile(dir / "file"), "not a directory\n");
  EXPECT_EQ(Listing(dir.path()), (std::vector<std::string>{"file", "short.json"}));
}

TEST(CliTuneTest, AJobIsNotReplacedWithoutForceNorChangedOnResume) {
  const TempDir dir;
  const fs::path out = dir / "tune";
  const std::string job = ShortTuneJob(dir, out, "--budget 3 --train-seeds 1 --validate-seeds 1");
  ASSERT_EQ(RunAdrc(dir, job).exit_code, 0);
  const std::string gains = ReadFile(out / "gains.json");
  const CommandResult again = RunAdrc(dir, job);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_TRUE(Contains(again.err, {"already holds a tune job", "--resume", "--force"}));
  EXPECT_EQ(ReadFile(out / "gains.json"), gains);
  for (const std::string extra : {" --budget 5", " --controller adrc", " --seed 2"}) {
    const CommandResult r = RunAdrc(dir, "tune --resume " + Quote(out) + extra);
    EXPECT_EQ(r.exit_code, 2) << extra;
    EXPECT_TRUE(Contains(
        r.err, {"--resume continues the job", "drop " + extra.substr(1, extra.find(' ', 1) - 1)}))
        << r.err;
  }
  EXPECT_EQ(RunAdrc(dir, "tune --resume " + Quote(out) + " --threads 1").exit_code, 0);
  EXPECT_EQ(RunAdrc(dir, job + " --force").exit_code, 0);
}

TEST(CliTuneTest, WarnsOnIdealHardwareOnlyAndListsTheDimensionsAtABound) {
  const TempDir dir;
  const std::string settings = "--budget 3 --train-seeds 1 --validate-seeds 1";
  const CommandResult ideal = RunAdrc(dir, ShortTuneJob(dir, dir / "ideal", settings));
  ASSERT_EQ(ideal.exit_code, 0) << ideal.err;
  EXPECT_TRUE(Contains(ideal.err, {"warning: the scenario's robot has ideal hardware"}));
  EXPECT_EQ(ReadJson(dir / "ideal" / "summary.json")["warnings"].size(), 1u);

  json scenario = ReadJson(ShortScenario(dir));
  scenario["plant"]["actuators"] = {{"torque_limit", {10, 10, 5, 15}}};
  WriteFile(dir / "limited.json", scenario.dump());
  const CommandResult limited =
      RunAdrc(dir, "tune " + Quote(dir / "limited.json") + " --controller ladrc " + settings +
                       " --out " + Quote(dir / "limited"));
  ASSERT_EQ(limited.exit_code, 0) << limited.err;
  EXPECT_FALSE(Contains(limited.err, {"ideal hardware"}));
  const json summary = ReadJson(dir / "limited" / "summary.json");
  EXPECT_TRUE(summary["warnings"].empty());
  // Whatever the search found, the printed list and summary.json agree.
  const std::size_t at = summary["at_bounds"].size();
  EXPECT_TRUE(Contains(limited.out, {at == 0 ? "no dimension ends within 1 % of a bound"
                                             : "end within 1 % of a bound"}));
}

}  // namespace
}  // namespace adrc
