// `adrc tune --constraint`: bad constraints are refused before any work with what is allowed; a
// constrained job records its constraints in job.json, their values in history.csv and the
// checkpoint, reports them in summary.json (training, active, held-out), and a resume from a
// cut checkpoint gives the same bytes; unconstrained jobs keep their files as they were.
// `adrc tune --pareto METRIC --points N`: bad values are refused with what is allowed; a sweep
// writes pareto.csv, pareto.json (a gain set per point, the dominated points and the knee
// marked), the points' tune outputs and the figure; a point's gains.json is usable with
// --gains; --resume takes the finished points as they are and computes only the rest. With
// --pareto-start first the points after the first run at once, the front is the same on 1 and
// 2 threads, and a resume with points finished out of order computes only the missing ones.
#include <gtest/gtest.h>

#include "tests/cli/cli_test_util.h"

namespace adrc {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace cli_test;  // NOLINT(build/namespaces)

// The paper's robot on hardware with limits and noise, `duration` seconds.
fs::path RobotScenario(const TempDir& dir, double duration = 4) {
  return WriteEditedScenario(dir, "scenarios/paper.json", "robot.json", [duration](json& j) {
    j["plant"]["actuators"] = {{"torque_limit", {20, 20, 15, 10}}, {"lag", 0.002}};
    j["plant"]["sensors"] = {{"q", {{"noise", 0.001}}}, {"v", {{"noise", 0.01}}}};
    j["simulation"]["duration"] = duration;
  });
}

std::string Job(const TempDir& dir, const std::string& settings) {
  return "tune " + Quote(RobotScenario(dir)) +
         " --controller ladrc --budget 30 --train-seeds 2 --validate-seeds 3 --threads 2 " +
         settings;
}

TEST(CliTuneConstraintTest, BadConstraintsAreRefusedBeforeAnyWorkWithWhatIsAllowed) {
  const TempDir dir;
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"'torque<=5'", {"unknown metric \"torque\"", "allowed: peak_after_start, saturation"}},
      {"'saturation<=0'", {"the limit 0 must be > 0"}},
      {"'saturation<=-1'", {"the limit -1 must be > 0"}},
      {"'saturation<=0.1@median'", {"unknown statistic \"median\"", "allowed: max, or qQ"}},
      {"'saturation<=0.1@q1.5'", {"the quantile 1.5 must be in (0, 1)"}},
      {"'saturation=0.1'", {"no \"<=\"", "METRIC<=LIMIT[@STAT]"}},
  };
  for (const auto& [arg, parts] : cases) {
    const fs::path out = dir / "out";
    const CommandResult r = RunAdrc(dir, Job(dir, "--constraint " + arg + " --out " + Quote(out)));
    EXPECT_EQ(r.exit_code, 2) << arg << r.err;
    for (const std::string& p : parts) EXPECT_TRUE(Contains(r.err, {p})) << arg;
    EXPECT_FALSE(fs::exists(out)) << arg;
  }
  const CommandResult r = RunAdrc(
      dir, Job(dir, "--constraint 'saturation<=0.1' --algorithm GN_CRS2_LM,LN_BOBYQA --out " +
                        Quote(dir / "out")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, {"GN_CRS2_LM", "cannot take the --constraint", "GN_ISRES"}));
}

// history.csv without its wall_time column (the only field that depends on the machine).
std::string WithoutWallTime(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::istringstream ls(line);
    std::string x;
    while (std::getline(ls, x, ',')) f.push_back(x);
    for (std::size_t i = 0; i < f.size(); ++i)
      if (i != 5) out += f[i] + (i + 1 < f.size() ? "," : "\n");
  }
  return out;
}

TEST(CliTuneConstraintTest, AConstrainedJobReportsItsConstraintsAndResumesToTheSameBytes) {
  const TempDir dir;
  const fs::path out = dir / "tune";
  const std::string job =
      Job(dir, "--constraint 'total_variation<=6000' --constraint 'saturation<=0.2@q0.5' --out " +
                   Quote(out));
  const CommandResult r = RunAdrc(dir, job);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.err, {"GN_ORIG_DIRECT_L then LN_COBYLA"}));  // the constrained default
  EXPECT_TRUE(Contains(r.out, {"constraints at the best point", "total_variation<=6000@max",
                               "saturation<=0.2@q0.5", "validation"}));
  const json job_json = ReadJson(out / "job.json");
  EXPECT_EQ(job_json["constraints"], json({"total_variation<=6000@max", "saturation<=0.2@q0.5"}));
  const json summary = ReadJson(out / "summary.json");
  ASSERT_EQ(summary["constraints"].size(), 2u);
  const json& tv = summary["constraints"][0];
  EXPECT_EQ(tv["metric"], "total_variation");
  EXPECT_EQ(tv["limit"], 6000.0);
  EXPECT_EQ(tv["met_on_training"], tv["training"].get<double>() <= 6000.0);
  EXPECT_EQ(tv["active"], std::abs(tv["training"].get<double>() / 6000.0 - 1) <= 0.01);
  EXPECT_EQ(tv["met_on_validation"], tv["validation"].get<double>() <= 6000.0);
  EXPECT_TRUE(summary["training"].contains("feasible"));
  const std::string history = ReadFile(out / "history.csv");
  EXPECT_EQ(history.rfind("evaluation,stage,objective,best_so_far,diverged_runs,wall_time,"
                          "total_variation@max,saturation@q0.5,ladrc.omega_o",
                          0),
            0u);

  // Cut the checkpoint to its first 20 evaluations, as an interruption would leave it, resume.
  const std::string full_history = WithoutWallTime(history);
  const json gains = ReadJson(out / "gains.json")["controller"];
  json ck = ReadJson(out / "checkpoint.json");
  ASSERT_EQ(ck["history"].size(), 30u);
  ASSERT_TRUE(ck["history"][25].contains("constraints"));
  ck["history"].erase(ck["history"].begin() + 20, ck["history"].end());
  WriteFile(out / "checkpoint.json", ck.dump(2));
  const CommandResult resumed = RunAdrc(dir, "tune --resume " + Quote(out));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_TRUE(Contains(resumed.err, {"replaying 20 evaluations"}));
  EXPECT_EQ(WithoutWallTime(ReadFile(out / "history.csv")), full_history);
  EXPECT_EQ(ReadJson(out / "gains.json")["controller"].dump(), gains.dump());
  EXPECT_EQ(ReadJson(out / "summary.json")["constraints"].dump(), summary["constraints"].dump());
}

TEST(CliTuneConstraintTest, AnUnconstrainedJobKeepsItsFilesAsBefore) {
  const TempDir dir;
  const fs::path out = dir / "tune";
  ASSERT_EQ(RunAdrc(dir, Job(dir, "--out " + Quote(out))).exit_code, 0);
  EXPECT_FALSE(ReadJson(out / "job.json").contains("constraints"));
  EXPECT_FALSE(ReadJson(out / "summary.json").contains("constraints"));
  EXPECT_FALSE(ReadJson(out / "checkpoint.json")["history"][0].contains("constraints"));
  EXPECT_EQ(ReadFile(out / "history.csv")
                .rfind("evaluation,stage,objective,best_so_far,diverged_runs,wall_time,ladrc.", 0),
            0u);
}

// ---- --pareto ----

std::string Sweep(const TempDir& dir, const std::string& settings) {
  return "tune " + Quote(RobotScenario(dir, 3)) +
         " --controller ladrc --budget 48 --train-seeds 2 --validate-seeds 2 --threads 2 " +
         settings;
}

TEST(CliTuneParetoTest, BadParetoAndPointsAreRefusedWithWhatIsAllowed) {
  const TempDir dir;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--pareto itae", "allowed: total_variation, rms_torque, peak_after_start"},
      {"--pareto saturation", "not a metric of a front"},
      {"--pareto total_variation --points 1", "--points = 1: must be in [2, 50]"},
      {"--pareto total_variation --points 30", "at most --budget / 2 = 24"},
      {"--points 4", "--points needs --pareto METRIC"},
      {"--pareto total_variation --pareto-start sideways",
       "--pareto-start = \"sideways\": allowed: chain, first"},
      {"--pareto-start first", "--pareto-start needs --pareto METRIC"},
  };
  for (const auto& [args, message] : cases) {
    const fs::path out = dir / "out";
    const CommandResult r = RunAdrc(dir, Sweep(dir, args + " --out " + Quote(out)));
    EXPECT_EQ(r.exit_code, 2) << args << r.err;
    EXPECT_TRUE(Contains(r.err, {message})) << args;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
}

TEST(CliTuneParetoTest, ASweepWritesTheFrontWithUsableGainsAndResumesWithoutRecomputing) {
  const TempDir dir;
  const fs::path out = dir / "front";
  const CommandResult r =
      RunAdrc(dir, Sweep(dir, "--pareto total_variation --points 4 --out " + Quote(out)));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, {"Pareto front", "total_variation [N·m]", "held-out"}));
  const json front = ReadJson(out / "pareto.json");
  EXPECT_EQ(front["schema"], "adrc.pareto/1");
  // A chain's job file is as before --pareto-start, so older checkpoints still resume.
  EXPECT_FALSE(ReadJson(out / "job.json")["pareto"].contains("start"));
  ASSERT_EQ(front["points"].size(), 4u);
  EXPECT_TRUE(front["points"][0]["epsilon"].is_null());
  for (const json& p : front["points"]) {
    EXPECT_EQ(p["gains"]["schema"], "adrc.gains/1");
    EXPECT_EQ(p["gains"], ReadJson(out / p["gains_file"].get<std::string>()));
  }
  EXPECT_TRUE(fs::exists(out / "pareto.csv"));
  EXPECT_TRUE(fs::exists(out / "figures" / "pareto.png") ||
              Contains(r.err, {"Pareto figure not drawn"}));
  // A point's gain set is a gain set like any other.
  const CommandResult sim =
      RunAdrc(dir, "simulate " + Quote(RobotScenario(dir, 3)) + " --gains " +
                       Quote(out / "points" / "2" / "gains.json") + " --out " + Quote(dir / "sim"));
  EXPECT_EQ(sim.exit_code, 0) << sim.err;

  // Keep points 0 and 1 in the checkpoint, as an interruption during point 2 would; resume.
  const std::string first_history = ReadFile(out / "points" / "0" / "history.csv");
  json ck = ReadJson(out / "pareto-checkpoint.json");
  ck["finished"].erase(ck["finished"].begin() + 2, ck["finished"].end());
  WriteFile(out / "pareto-checkpoint.json", ck.dump(2));
  fs::remove(out / "points" / "2" / "checkpoint.json");
  const CommandResult resumed = RunAdrc(dir, "tune --resume " + Quote(out));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_TRUE(Contains(resumed.err, {"resuming after 2 finished points, replaying 0 evaluations",
                                     "point 3/4", "point 4/4"}));
  EXPECT_FALSE(Contains(resumed.err, {"point 1/4"}));
  // Point 0 was not recomputed (its files, wall times included, are as they were).
  EXPECT_EQ(ReadFile(out / "points" / "0" / "history.csv"), first_history);
  const json again = ReadJson(out / "pareto.json");
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(again["points"][i]["best_x"], front["points"][i]["best_x"]) << i;
    EXPECT_EQ(again["points"][i]["training"], front["points"][i]["training"]) << i;
    EXPECT_EQ(again["points"][i]["knee"], front["points"][i]["knee"]) << i;
  }
  EXPECT_EQ(again["knee"], front["knee"]);
}

TEST(CliTuneParetoTest, PointsFromTheFirstRunAtOnceWhateverTheThreadsAndResumeOutOfOrder) {
  const TempDir dir;
  const fs::path out = dir / "front";
  const std::string sweep = "--pareto total_variation --points 4 --pareto-start first --out ";
  const CommandResult r = RunAdrc(dir, Sweep(dir, sweep + Quote(out)));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.err, {"points 2 on at once"}));
  EXPECT_EQ(ReadJson(out / "job.json")["pareto"]["start"], "first");
  std::string on_one_thread = Sweep(dir, sweep + Quote(dir / "one"));
  on_one_thread.replace(on_one_thread.find("--threads 2"), 11, "--threads 1");
  const CommandResult one = RunAdrc(dir, on_one_thread);
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const json front = ReadJson(out / "pareto.json");
  const json front1 = ReadJson(dir / "one" / "pareto.json");
  ASSERT_EQ(front["points"].size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(front1["points"][i]["best_x"], front["points"][i]["best_x"]) << i;
    EXPECT_EQ(front1["points"][i]["training"], front["points"][i]["training"]) << i;
    EXPECT_EQ(front1["points"][i]["validation"], front["points"][i]["validation"]) << i;
  }

  // Points 0 and 2 finished, 1 and 3 not begun: the resume computes 1 and 3 only.
  json ck = ReadJson(out / "pareto-checkpoint.json");
  ck["finished"] = json::array({ck["finished"][0], ck["finished"][2]});
  WriteFile(out / "pareto-checkpoint.json", ck.dump(2));
  fs::remove(out / "points" / "1" / "checkpoint.json");
  fs::remove(out / "points" / "3" / "checkpoint.json");
  const CommandResult resumed = RunAdrc(dir, "tune --resume " + Quote(out));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_TRUE(Contains(resumed.err, {"resuming after 2 finished points, replaying 0 evaluations",
                                     "point 2/4", "point 4/4"}));
  EXPECT_FALSE(Contains(resumed.err, {"point 3/4,"}));
  const json again = ReadJson(out / "pareto.json");
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(again["points"][i]["best_x"], front["points"][i]["best_x"]) << i;
    EXPECT_EQ(again["points"][i]["training"], front["points"][i]["training"]) << i;
  }
  EXPECT_EQ(again["knee"], front["knee"]);
}

}  // namespace
}  // namespace adrc
