// End-to-end tests of `adrc robustness` and `adrc simulate --replay` through the built binary
// (ADRC_BINARY): byte-identical report.json and runs.json for --threads 1 and 2; a replayed run
// reproduces its record exactly; the scenario's "robustness" section; a deliberately unstable
// gain set gives diverged runs, exit code 3 and a complete report; SIGINT gives a partial
// report; every bad input is refused with exit code 2, a message naming it and no output.
//
// Fast: scenarios/paper.json shortened to 2 s, a few runs, --no-figures (except one test).

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/cli/cli_test_util.h"

namespace adrc {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace cli_test;  // NOLINT(build/namespaces)

// scenarios/paper.json shortened to `duration` seconds, with `edit` applied.
template <typename Edit>
std::string Scenario(const TempDir& dir, double duration, Edit edit) {
  json j = ReadJson(fs::path(ADRC_SOURCE_DIR) / "scenarios/paper.json");
  j["simulation"]["duration"] = duration;
  j["name"] = "short";
  edit(j);
  const fs::path p = dir / "short.json";
  WriteFile(p, j.dump(2));
  return Quote(p.string());
}
std::string Scenario(const TempDir& dir, double duration = 2.0) {
  return Scenario(dir, duration, [](json&) {});
}

TEST(RobustnessCli, ReportAndRunsAreByteIdenticalForOneAndTwoThreads) {
  TempDir dir;
  const std::string scenario = Scenario(dir);
  const std::string out = Quote((dir / "out").string());
  const std::string args = "robustness " + scenario +
                           " --controllers fuzzy-adrc,ladrc --runs 6 --perturb "
                           "masses=20%,inertias=normal:5%,amplitude=2..8,hold=0.005/0.01 "
                           "--no-figures --out " +
                           out;
  const auto [one, two] = RunAtOneAndTwoThreads(dir, args, {"out/report.json", "out/runs.json"});
  ASSERT_EQ(two.exit_code, 0) << two.err;
  const std::string report1 = ReadFile(dir / "out/report.json");
  const std::string runs1 = ReadFile(dir / "out/runs.json");
  EXPECT_TRUE(Contains(one.out, {"fuzzy-adrc", "ladrc", "runs/s", "1 threads"}));
  EXPECT_TRUE(Contains(two.out, {"2 threads"}));

  const json report = json::parse(report1);
  EXPECT_EQ(report["schema"], "adrc.robustness/1");
  EXPECT_EQ(report["partial"], false);
  EXPECT_EQ(report["reference"], "fuzzy-adrc");
  ASSERT_EQ(report["controllers"].size(), 2u);
  const json& c = report["controllers"][1];
  EXPECT_EQ(c["completed"], 6);
  for (const char* m : {"itae", "iae", "rms", "max_abs"}) {
    for (const char* ch : {"x_a", "y_a", "x_c", "y_c", "sum"}) {
      for (const char* f : {"mean", "std", "p5", "p50", "p95", "p99", "max", "cvar95"}) {
        EXPECT_TRUE(c["metrics"][m][ch][f].is_number()) << m << ch << f;
      }
    }
  }
  EXPECT_TRUE(c["itae_vs_reference"]["sum"]["ci95"].is_array());
  EXPECT_EQ(c["worst_runs"].size(), 5u);
  EXPECT_EQ(c["sensitivity"].size(), 8u);  // 6 parameters, amplitude, hold
  const json runs = json::parse(runs1);
  ASSERT_EQ(runs["runs"].size(), 6u);
  EXPECT_EQ(runs["runs"][4]["seed"], 5);  // base seed 1 + index
  EXPECT_TRUE(fs::exists(dir / "out/report.md"));
  // Every file the report lists exists under the output directory.
  for (const char* key : {"runs", "markdown"}) {
    ASSERT_TRUE(report["files"].contains(key)) << key;
    EXPECT_TRUE(fs::exists(dir / "out" / report["files"][key].get<std::string>())) << key;
  }
}

TEST(RobustnessCli, AReplayedRunReproducesItsRecordExactly) {
  TempDir dir;
  const std::string out = (dir / "out").string();
  const CommandResult r =
      RunAdrc(dir, "robustness " + Scenario(dir) +
                       " --controllers adrc,ctc-pd --runs 5 --seed 40 --perturb "
                       "masses=20%,inertias=20%,amplitude=1..9 --no-figures --out " +
                       Quote(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json report = ReadJson(dir / "out/report.json");
  const std::string command = report["controllers"][1]["worst_runs"][0]["replay"];
  EXPECT_TRUE(Contains(command, {"adrc simulate --replay ", "runs.json#", "--controller ctc-pd"}));
  const std::size_t hash = command.find('#');
  const int k = std::stoi(command.substr(hash + 1));
  // The report's command, with the built binary and a scratch output directory.
  const std::string args = command.substr(std::string("adrc ").size());
  const CommandResult replay =
      RunAdrc(dir, args + " --no-trace --out " + Quote((dir / "replay").string()));
  ASSERT_EQ(replay.exit_code, 0) << replay.err << replay.out;
  EXPECT_TRUE(Contains(replay.out, {"reproduces its record exactly"}));
  const json result = ReadJson(dir / "replay/result.json");
  EXPECT_EQ(result["replay"]["matches_record"], true);
  const json runs = ReadJson(dir / "out/runs.json");
  json record;
  for (const json& run : runs["runs"]) {
    if (run["index"] == k) record = run;
  }
  ASSERT_FALSE(record.is_null());
  EXPECT_EQ(result["run"]["seed"], record["seed"]);
  const json& rec = record["results"]["ctc-pd"];
  const json& m = result["run"]["metrics"];
  const char* channels[] = {"x_a", "y_a", "x_c", "y_c"};
  for (int ch = 0; ch < 4; ++ch) {
    EXPECT_EQ(m["channels"][channels[ch]]["itae"].get<double>(), rec["itae"][ch].get<double>());
    EXPECT_EQ(m["channels"][channels[ch]]["max_abs"].get<double>(),
              rec["max_abs"][ch].get<double>());
  }
  EXPECT_EQ(m["control_effort"].get<double>(), rec["control_effort"].get<double>());
  EXPECT_EQ(result["run"]["steps"], rec["steps"]);
  // The perturbed plant is the recorded one; the nominal model is the scenario's.
  EXPECT_EQ(result["scenario"]["plant"]["m0"].get<double>(), record["value"][0].get<double>());
  EXPECT_EQ(result["scenario"]["nominal_model"]["m0"].get<double>(), 22.0);
  const json& amplitude = result["scenario"]["disturbance"]["amplitude"];  // scalar: both axes
  EXPECT_EQ((amplitude.is_array() ? amplitude[0] : amplitude).get<double>(),
            record["disturbance_amplitude"].get<double>());

  // Replay needs --controller when the batch had several; refuses SCENARIO and --seed.
  const std::string runs_arg = Quote(out + "/runs.json#" + std::to_string(k));
  CommandResult bad = RunAdrc(dir, "simulate --replay " + runs_arg);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(Contains(bad.err, {"several controllers", "adrc, ctc-pd"}));
  bad = RunAdrc(dir, "simulate --replay " + runs_arg + " --controller ladrc");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(Contains(bad.err, {"ladrc", "not in the batch"}));
  bad = RunAdrc(dir, "simulate --replay " + Quote(out + "/runs.json#99") + " --controller adrc");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(Contains(bad.err, {"no run with index 99"}));
  bad = RunAdrc(dir, "simulate --replay " + Quote(out + "/runs.json") + " --controller adrc");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(Contains(bad.err, {"runs.json#K"}));
  bad = RunAdrc(dir, "simulate --replay " + runs_arg + " --controller adrc --seed 3");
  EXPECT_EQ(bad.exit_code, 2);
  bad = RunAdrc(dir, "simulate --replay " + runs_arg + " --controller adrc " + Scenario(dir));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(Contains(bad.err, {"leave out the SCENARIO"}));
  bad = RunAdrc(dir, "simulate");  // neither a scenario nor --replay: a usage error
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_TRUE(Contains(bad.err, {"scenario file is required"}));
}

TEST(RobustnessCli, TheScenarioSectionGivesTheDefaults) {
  TempDir dir;
  const std::string scenario = Scenario(dir, 1.0, [](json& j) {
    j["robustness"] = {
        {"runs", 3},
        {"sampling", "random"},
        {"seed", 9},
        {"controllers", {"ladrc"}},
        {"perturbation",
         {{"parameters", {{{"name", "inertias"}, {"kind", "normal"}, {"percent", 10}}}},
          {"disturbance", {{"hold_interval", {0.01, 0.02}}}}}}};
  });
  const CommandResult r = RunAdrc(dir, "robustness " + scenario + " --no-figures --quiet --out " +
                                           Quote((dir / "out").string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json report = ReadJson(dir / "out/report.json");
  EXPECT_EQ(report["runs_requested"], 3);
  EXPECT_EQ(report["sampling"], "random");
  EXPECT_EQ(report["base_seed"], 9);
  EXPECT_EQ(report["perturbation_text"],
            "J0=normal:10%,J1=normal:10%,J2=normal:10%,hold=0.01/0.02");
  ASSERT_EQ(report["controllers"].size(), 1u);
  EXPECT_EQ(report["controllers"][0]["controller"], "ladrc");
  EXPECT_TRUE(r.err.empty()) << r.err;  // --quiet: no progress line

  // A bad section is refused with its JSON path.
  const std::string bad = Scenario(dir, 1.0, [](json& j) {
    j["robustness"] = {{"perturbation", {{"parameters", {{{"name", "J3"}, {"percent", 10}}}}}}};
  });
  const CommandResult e =
      RunAdrc(dir, "robustness " + bad + " --out " + Quote((dir / "bad").string()));
  EXPECT_EQ(e.exit_code, 2);
  EXPECT_TRUE(
      Contains(e.err, {"$.robustness.perturbation.parameters[0].name", "\"J3\"", "did you mean"}));
}

TEST(RobustnessCli, AnUnstableGainSetReportsDivergedRunsAndCompletes) {
  TempDir dir;
  WriteFile(dir / "unstable.json",
            R"({"schema": "adrc.gains/1",
                "controller": {"name": "ctc-pd", "ctc_pd": {"kp": 4e6, "kd": 4e3}},
                "provenance": {"note": "deliberately unstable: kp h^2 >> 1"}})");
  const std::string scenario = Scenario(dir, 2.0, [](json& j) {
    j["simulation"]["failure"] = {
        {"tracking_error", nullptr}, {"saturation_time", nullptr}, {"heading_change", nullptr}};
  });
  const CommandResult r = RunAdrc(
      dir, "robustness " + scenario +
               " --controllers fuzzy-adrc,ctc-pd --runs 4 --perturb masses=10% "
               "--gains " +
               Quote((dir / "unstable.json").string()) + " --out " + Quote((dir / "out").string()));
  EXPECT_EQ(r.exit_code, 3) << r.err;
  const json report = ReadJson(dir / "out/report.json");
  const json& c = report["controllers"][1];
  EXPECT_EQ(c["controller"], "ctc-pd");
  EXPECT_EQ(c["diverged"], 4);
  EXPECT_EQ(c["completed"], 0);
  EXPECT_TRUE(c["metrics"]["itae"]["sum"]["mean"].is_null());  // no completed run
  EXPECT_EQ(c["worst_runs"][0]["status"], "diverged");
  EXPECT_EQ(c["itae_vs_reference"]["sum"]["win_fraction"], 0.0);
  EXPECT_EQ(report["controllers"][0]["completed"], 4);
  EXPECT_TRUE(c["gains_file"].get<std::string>().find("unstable.json") != std::string::npos);
  const std::string md = ReadFile(dir / "out/report.md");
  EXPECT_TRUE(Contains(md, {"# Robustness report", "diverged", "--replay", "![ITAE distribution]",
                            "![Error envelope]"}));
  EXPECT_TRUE(fs::exists(dir / "out/figures/itae-distribution.png"));
  EXPECT_TRUE(fs::exists(dir / "out/figures/error-envelope.svg"));
}

TEST(RobustnessCli, SigintWritesAPartialReport) {
  TempDir dir;
  // Start the batch in the background, wait until its progress line on stderr counts a finished
  // run (so the handler is installed and some work is done, however loaded the machine), then
  // SIGINT.
  const std::string out = (dir / "bg.out").string(), err = (dir / "bg.err").string(),
                    rc = (dir / "bg.rc").string();
  const std::string script =
      AdrcBinary() + " robustness " + Scenario(dir, 10.0) +
      " --controllers adrc --runs 100000 --threads 2 --no-figures --out " +
      Quote((dir / "out").string()) + " >" + Quote(out) + " 2>" + Quote(err) + " & pid=$!; " +
      "for i in $(seq 1 1200); do grep -q 'robustness: [1-9][0-9]*/' " + Quote(err) +
      " 2>/dev/null && break; sleep 0.05; done; kill -INT $pid; wait $pid; echo $? >" + Quote(rc);
  ASSERT_EQ(std::system(("sh -c " + Quote(script)).c_str()), 0);
  EXPECT_EQ(ReadFile(rc), "130\n") << ReadFile(out);
  EXPECT_TRUE(Contains(ReadFile(out), {"interrupted: partial report"}));
  const json report = ReadJson(dir / "out/report.json");
  EXPECT_EQ(report["partial"], true);
  const long finished = report["controllers"][0]["runs_finished"];
  EXPECT_GT(finished, 0);
  EXPECT_LT(finished, 100000);
  const json runs = ReadJson(dir / "out/runs.json");
  EXPECT_EQ(runs["partial"], true);
  EXPECT_EQ(static_cast<long>(runs["runs"].size()), finished);
  EXPECT_TRUE(Contains(ReadFile(dir / "out/report.md"), {"Partial report"}));
}

// ---- --resume ----

TEST(RobustnessCli, ResumingATruncatedBatchGivesTheSameBytesAsAnUninterruptedOne) {
  TempDir dir;
  WriteFile(dir / "unstable.json",
            R"({"schema": "adrc.gains/1",
                "controller": {"name": "ctc-pd", "ctc_pd": {"kp": 4e6, "kd": 4e3}}})");
  const std::string out = Quote((dir / "out").string());
  // ctc-pd diverges: its records hold non-finite numbers (null), which are simulated again.
  const std::string scenario = Scenario(dir, 2.0, [](json& j) {
    j["simulation"]["failure"] = {
        {"tracking_error", nullptr}, {"saturation_time", nullptr}, {"heading_change", nullptr}};
  });
  const std::string args = "robustness " + scenario +
                           " --controllers fuzzy-adrc,ladrc,ctc-pd --runs 12 --envelope-runs 3 "
                           "--perturb masses=20%,inertias=normal:5% --gains " +
                           Quote((dir / "unstable.json").string()) + " --quiet --out " + out;
  ASSERT_EQ(RunAdrc(dir, args).exit_code, 3);
  const std::string report = ReadFile(dir / "out/report.json");
  const std::string runs = ReadFile(dir / "out/runs.json");
  const std::string md = ReadFile(dir / "out/report.md");

  // An interrupted batch: runs 4, 5 and 9 missing, one controller missing from run 7, and a
  // non-finite number (written as null, so not exactly recorded) in run 2.
  json partial = json::parse(runs);
  partial["partial"] = true;
  json kept = json::array();
  for (json& rec : partial["runs"]) {
    const int k = rec["index"];
    if (k == 4 || k == 5 || k == 9) continue;
    if (k == 7) rec["results"].erase("ladrc");
    if (k == 2) rec["results"]["fuzzy-adrc"]["itae"][1] = nullptr;
    kept.push_back(rec);
  }
  partial["runs"] = kept;
  WriteFile(dir / "out/runs.json", partial.dump());
  fs::remove(dir / "out/report.json");
  fs::remove(dir / "out/report.md");

  const CommandResult resumed = RunAdrc(dir, args + " --resume");
  EXPECT_EQ(resumed.exit_code, 3) << resumed.err;
  EXPECT_TRUE(Contains(resumed.out,
                       {"resuming: 7 of 12 runs finished before; simulating 7 (2 of them again"}))
      << resumed.out;
  EXPECT_EQ(ReadFile(dir / "out/runs.json"), runs);
  EXPECT_EQ(ReadFile(dir / "out/report.json"), report);
  EXPECT_EQ(ReadFile(dir / "out/report.md"), md);
}

TEST(RobustnessCli, ResumeRefusesAnotherJobOrAMissingBatch) {
  TempDir dir;
  const std::string scenario = Scenario(dir);
  const std::string common =
      "robustness " + scenario + " --quiet --no-figures --out " + Quote((dir / "out").string());
  const std::string job = " --controllers adrc --runs 3 --perturb masses=10% --seed 1";
  ASSERT_EQ(RunAdrc(dir, common + job).exit_code, 0);
  const std::string runs = ReadFile(dir / "out/runs.json");
  for (const auto& [other, message] :
       {std::pair<std::string, std::string>{" --controllers adrc --runs 3 --perturb masses=10% "
                                            "--seed 9",
                                            "$.base_seed = 1, this job has 9"},
        {" --controllers adrc --runs 4 --perturb masses=10% --seed 1",
         "$.runs_requested = 3, this job has 4"},
        {" --controllers adrc --runs 3 --perturb masses=5% --seed 1", "$.perturbation"},
        {" --controllers ladrc --runs 3 --perturb masses=10% --seed 1", "$.controllers differs"}}) {
    const CommandResult r = RunAdrc(dir, common + other + " --resume");
    EXPECT_EQ(r.exit_code, 2) << other << "\n" << r.err;
    EXPECT_TRUE(Contains(r.err, {"--resume:", "runs.json was written by another job", message}))
        << other;
    EXPECT_EQ(ReadFile(dir / "out/runs.json"), runs) << other << ": the batch was touched";
  }
  const CommandResult none = RunAdrc(dir, "robustness " + scenario + " --runs 3 --out " +
                                              Quote((dir / "new").string()) + " --resume");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_TRUE(Contains(none.err, {"does not exist", "run without --resume"}));
  EXPECT_FALSE(fs::exists(dir / "new"));
}

TEST(RobustnessCli, TheScenarioSectionIsCheckedLikeTheOptions) {
  TempDir dir;
  for (const auto& [runs, message] : {std::pair<json, std::string>{0, "$.robustness.runs = 0"},
                                      {-3, "$.robustness.runs = -3"},
                                      {2.5, "$.robustness.runs = 2.5"}}) {
    const std::string scenario = Scenario(dir, 2.0, [&runs = runs](json& j) {
      j["robustness"] = {{"runs", runs}};
    });
    const CommandResult r =
        RunAdrc(dir, "robustness " + scenario + " --out " + Quote((dir / "out").string()));
    EXPECT_EQ(r.exit_code, 2) << message;
    EXPECT_TRUE(Contains(r.err, {message, "must be an integer in [1, 10000000]"})) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out")) << message;
  }
}

struct BadInput {
  const char* name;
  const char* args;        // after "robustness SCENARIO"
  const char* message[3];  // parts expected in stderr
};

class RobustnessBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(RobustnessBadInput, IsRefusedBeforeAnyWork) {
  TempDir dir;
  WriteFile(dir / "garbage.json", "{ not json");
  WriteFile(dir / "ladrc-gains.json",
            R"({"schema": "adrc.gains/1", "controller": {"name": "ladrc"}})");
  std::string args = GetParam().args;
  for (const auto& [key, value] :
       {std::pair<std::string, std::string>{"@GARBAGE@", (dir / "garbage.json").string()},
        {"@LADRC@", (dir / "ladrc-gains.json").string()},
        {"@MISSING@", (dir / "missing.json").string()}}) {
    const std::size_t at = args.find(key);
    if (at != std::string::npos) args.replace(at, key.size(), Quote(value));
  }
  const CommandResult r = RunAdrc(
      dir, "robustness " + Scenario(dir) + " " + args + " --out " + Quote((dir / "out").string()));
  EXPECT_EQ(r.exit_code, 2) << r.err << r.out;
  for (const char* part : GetParam().message) {
    if (part != nullptr) {
      EXPECT_TRUE(Contains(r.err, {part}));
    }
  }
  EXPECT_FALSE(fs::exists(dir / "out/report.json"));
  EXPECT_EQ(r.out, "");  // nothing started
}

INSTANTIATE_TEST_SUITE_P(
    All, RobustnessBadInput,
    ::testing::Values(
        BadInput{"UnknownParameter",
                 "--perturb m3=10%",
                 {"--perturb \"m3=10%\"", "unknown plant parameter", "did you mean \"m0\""}},
        BadInput{
            "MisspeltGroup", "--perturb masess=10%", {"did you mean \"masses\"", nullptr, nullptr}},
        BadInput{
            "NegativePercent", "--perturb m0=-10%", {"m0=-10%", "must be in (0, 90]", nullptr}},
        BadInput{"AbsurdPercent", "--perturb masses=95%", {"95", "must be in (0, 90]", "negative"}},
        BadInput{"AbsurdSigma", "--perturb J0=normal:50%", {"(0, 30]", nullptr, nullptr}},
        BadInput{
            "UnknownDistribution", "--perturb J0=gauss:5", {"uniform, normal", nullptr, nullptr}},
        BadInput{"FrictionOfZero", "--perturb viscous=10%", {"nominal value", "is 0", nullptr}},
        BadInput{"HoldNotAMultiple", "--perturb hold=0.0015", {"multiple", nullptr, nullptr}},
        BadInput{"Gravity", "--perturb g=1%", {"gravity", nullptr, nullptr}},
        BadInput{"ZeroRuns", "--runs 0", {"--runs = 0", "must be in [1,", nullptr}},
        BadInput{"ZeroThreads", "--threads 0", {"--threads = 0", "must be >= 1", nullptr}},
        BadInput{"NegativeThreads", "--threads -2", {"--threads = -2", nullptr, nullptr}},
        BadInput{"BadSampling", "--sampling sobol", {"--sampling", "lhs or random", nullptr}},
        BadInput{
            "UnknownController", "--controllers adrc,pid", {"pid", "unknown controller", nullptr}},
        BadInput{"ReferenceNotInList",
                 "--controllers adrc,ladrc --reference ctc-pd",
                 {"--reference ctc-pd", "not among", nullptr}},
        BadInput{"UnreadableGains", "--gains @MISSING@", {"missing.json", "cannot read", nullptr}},
        BadInput{
            "InvalidGains", "--gains @GARBAGE@", {"garbage.json", "JSON syntax error", nullptr}},
        BadInput{"GainsForAnotherController",
                 "--controllers adrc --gains @LADRC@",
                 {"ladrc", "not among", nullptr}}),
    [](const ::testing::TestParamInfo<BadInput>& info) { return info.param.name; });

}  // namespace
}  // namespace adrc
