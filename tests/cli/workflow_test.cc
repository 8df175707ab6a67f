// End-to-end tests of `adrc excite` and `adrc identify` through the built binary (ADRC_BINARY),
// and of the README walk-through scripts/workflow.sh (--quick): log through the plant's sensors →
// identify → tune against the identified uncertainty → robustness → export → the true robot.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "src/io/inputs/model_file_json.h"
#include "src/plot/gnuplot_figures.h"
#include "tests/cli/cli_test_util.h"

namespace adrc {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace cli_test;  // NOLINT(build/namespaces)

// A 12 s exciting log of the off-nominal robot (m2 +30 %, J0 −20 %) with the paper as nominal.
void WriteScenario(const fs::path& path) {
  json s = json::parse(ReadFile(fs::path(ADRC_SOURCE_DIR) / "scenarios/paper-ahead.json"));
  s["plant"]["m2"] = 5.2;
  s["plant"]["J0"] = 0.92;
  s["plant"]["viscous"] = {0.05, 0.05, 0.02, 0.03};
  s["nominal_model"] = {{"m2", 4}, {"J0", 1.15}, {"viscous", 0}};
  s["simulation"]["duration"] = 5;
  std::ofstream(path) << s.dump(2);
}

TEST(IdentifyCli, ExciteThenIdentifyWritesTheReportAndTheModel) {
  TempDir dir;
  WriteScenario(dir / "robot.json");
  const CommandResult ex =
      RunShell(dir, AdrcBinary() + " excite " + Quote((dir / "robot.json").string()) + " --out " +
                        Quote((dir / "log.csv").string()) +
                        " --duration 12 --period 5 --harmonics 4 --budget 200");
  ASSERT_EQ(ex.exit_code, 0) << ex.out << ex.err;
  EXPECT_NE(ex.out.find("inseparable by any trajectory: m1"), std::string::npos) << ex.out;
  const CommandResult id = RunShell(
      dir, AdrcBinary() + " identify --log " + Quote((dir / "log.csv").string()) + " --scenario " +
               Quote((dir / "robot.json").string()) + " --out " + Quote((dir / "id").string()));
  ASSERT_EQ(id.exit_code, 0) << id.out << id.err;
  EXPECT_NE(id.err.find("warning: m1 is not identifiable"), std::string::npos) << id.err;
  EXPECT_NE(id.out.find("identifiable combination: m0 + m1"), std::string::npos) << id.out;

  const json j = json::parse(ReadFile(dir / "id/identified.json"));
  EXPECT_EQ(j["schema"], "adrc.identification/1");
  EXPECT_EQ(j["method"], "equation-error");
  EXPECT_EQ(j["parameters"]["m1"]["identifiable"], false);
  EXPECT_TRUE(j["parameters"]["m1"]["std"].is_null());
  EXPECT_NEAR(j["parameters"]["m2"]["estimate"].get<double>(), 5.2, 5.2e-4);
  EXPECT_NEAR(j["parameters"]["J0"]["estimate"].get<double>(), 0.92, 0.92e-3);
  EXPECT_GT(j["parameters"]["J0"]["std"].get<double>(), 0.0);
  EXPECT_EQ(j["identifiability"]["combinations"][0]["expression"], "m0 + m1");
  EXPECT_GT(j["identifiability"]["condition_number"].get<double>(), 1.0);
  EXPECT_TRUE(j["identifiability"]["condition_number_all_requested"].is_null());  // rank deficient
  EXPECT_EQ(j["correlation"]["parameters"].size(), 9u);
  EXPECT_EQ(j["correlation"]["matrix"].size(), 9u);
  for (const char* c : {"tau_l", "tau_r", "tau_1", "tau_2"}) {
    EXPECT_GT(j["residuals"]["coordinates"][c]["r2"].get<double>(), 0.999) << c;
    EXPECT_TRUE(j["residuals"]["coordinates"][c].contains("rms")) << c;
  }
  ASSERT_EQ(j["ceres"].size(), 2u);
  EXPECT_EQ(j["ceres"][1]["termination"], "CONVERGENCE");
  EXPECT_TRUE(j["ceres"][1].contains("message"));
  EXPECT_TRUE(j["ceres"][1].contains("iterations"));
  EXPECT_TRUE(j["ceres"][1].contains("final_cost"));
  EXPECT_EQ(j["model"].size(), 13u);
  // The model file and identified.json give the same nominal model.
  const ModelParams a = LoadModelFile((dir / "id/identified.json").string());
  const ModelParams b = LoadModelFile((dir / "id/model.json").string());
  EXPECT_EQ(a.m2, j["model"]["m2"].get<double>());
  EXPECT_EQ(a.J0, b.J0);
  EXPECT_EQ(a.viscous, b.viscous);
  if (GnuplotAvailable()) {
    EXPECT_TRUE(fs::exists(dir / "id/figures/torques.png"));
    EXPECT_TRUE(fs::exists(dir / "id/figures/torques.svg"));
  }
}

TEST(IdentifyCli, ExciteWarnsWhenTheDesignCannotBeFollowed) {
  TempDir dir;
  WriteScenario(dir / "robot.json");
  // A period of 1 ms asks for absurd speeds: the log is written, with a warning that says so.
  const CommandResult r =
      RunShell(dir, AdrcBinary() + " excite " + Quote(dir / "robot.json") + " --out " +
                        Quote(dir / "log.csv") + " --duration 3 --period 0.001 --budget 100");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: the design exceeds the limits by"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir / "log.csv"));
}

TEST(IdentifyCli, BadInputExitsWithTwoBeforeWritingAnything) {
  TempDir dir;
  const std::string out = " --out " + Quote((dir / "out").string());
  std::ofstream(dir / "nan.csv") << "t,q_xc,q_yc,q_phi,q_theta1,q_theta2,v_wl,v_wr,v_j1,v_j2,tau_l,"
                                    "tau_r,tau_1,tau_2\n0,0,0,0,0,0,0,0,0,0,0,0,0,0\n"
                                    "0.001,0,0,0,0,0,0,0,nan,0,0,0,0,0\n";
  const std::map<std::string, std::string> cases = {
      {" identify --log " + Quote((dir / "nan.csv").string()) + " --params m3" + out,
       "unknown parameter \"m3\" (did you mean \"m0\"?)"},
      {" identify --log " + Quote((dir / "missing.csv").string()) + out, "cannot read log"},
      {" identify --log " + Quote((dir / "nan.csv").string()) + out, "nan.csv:3: v_j1 = nan"},
      {" identify --log " + Quote((dir / "nan.csv").string()) + " --loss huber" + out,
       "the scale K is missing"},
      {" identify --log " + Quote((dir / "nan.csv").string()) + " --method ee" + out,
       "unknown method"},
      {" excite " + Quote((dir / "none.json").string()) + " --out " +
           Quote((dir / "x.csv").string()),
       "none.json"},
  };
  for (const auto& [args, message] : cases) {
    const CommandResult r = RunShell(dir, AdrcBinary() + args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir / "out")) << args;
  }
  WriteScenario(dir / "robot.json");
  const CommandResult r =
      RunShell(dir, AdrcBinary() + " excite " + Quote((dir / "robot.json").string()) + " --out " +
                        Quote((dir / "x.csv").string()) + " --channels V,omga");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("did you mean \"omega\"?"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "x.csv"));
}

// The walk-through on its default scenario (scenarios/robot.json, or paper.json with sensor
// noise): the gains tuned against the identified uncertainty do better than the start gains on
// the true robot (the scenario's plant, which only the log saw), and the robustness study on
// plants drawn from the identification predicts the true robot's ITAE within 5 %.
TEST(Workflow, GainsTunedAgainstTheIdentifiedUncertaintyDoBetterOnTheTrueRobot) {
  TempDir dir;
  const std::string script = (fs::path(ADRC_SOURCE_DIR) / "scripts/workflow.sh").string();
  const CommandResult r =
      RunShell(dir, "ADRC=" + AdrcBinary() + " OUT=" + Quote((dir / "wf").string()) + " " +
                        Quote(script) + " --quick");
  ASSERT_EQ(r.exit_code, 0) << r.out << "\n" << r.err;
  for (const char* step : {"== 1. log", "== 2. identify", "== 3. tune", "== 4. robustness",
                           "== 5. export", "== 6. true robot"}) {
    EXPECT_NE(r.out.find(step), std::string::npos) << step;
  }
  EXPECT_TRUE(fs::exists(dir / "wf/identify/identified.json"));
  EXPECT_TRUE(ReadJson(dir / "wf/tune/job.json").contains("perturb_from"));
  EXPECT_TRUE(Contains(ReadFile(dir / "wf/robustness/report.md"), {"| plants from |"}));
  EXPECT_TRUE(fs::exists(dir / "wf/export/adrc_gains.h"));
  std::map<std::string, double> v;
  std::istringstream lines(r.out);
  int results = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("RESULT ", 0) != 0) continue;
    ++results;
    std::istringstream items(line.substr(7));
    for (std::string item; items >> item;) {
      const std::size_t eq = item.find('=');
      if (eq != std::string::npos && item.substr(0, eq) != "controller") {
        v[item.substr(0, eq)] = std::stod(item.substr(eq + 1));
      }
    }
  }
  ASSERT_EQ(results, 2) << r.out;
  EXPECT_LT(v.at("itae_tuned"), v.at("itae_start")) << r.out;
  EXPECT_NEAR(v.at("true_robot_itae"), v.at("robustness_itae_mean"),
              0.05 * v.at("robustness_itae_mean"))
      << r.out;
  EXPECT_LE(v.at("robustness_itae_mean"), v.at("robustness_itae_p95"));
}

}  // namespace
}  // namespace adrc
