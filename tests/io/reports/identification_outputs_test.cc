// The files of `adrc identify` and `adrc excite` that src/io writes: model.json reads back
// exactly and keeps its model on one line, the torque table has one row per equation, the
// excitation design file holds the coefficients and limits.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "src/io/inputs/model_file_json.h"
#include "src/io/reports/excitation_json.h"
#include "src/io/reports/identification_figure.h"

namespace adrc {
namespace {

TEST(IdentificationOutputs, ModelFileReadsBackExactlyWithTheModelOnOneLine) {
  ModelParams m;
  m.m0 = 12.345678901234567;
  m.J1 = 1.0 / 3.0;
  m.viscous = {0.1, 0.2, 0.30000000000000004, 0.4};
  const std::string text = ModelFileText(m, "a \"quoted\" description");
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_EQ(j["schema"], kModelSchema);
  EXPECT_EQ(j["description"], "a \"quoted\" description");
  const ModelParams back = ModelFileFromJson(j, "model.json");
  EXPECT_EQ(back.m0, m.m0);
  EXPECT_EQ(back.J1, m.J1);
  EXPECT_EQ(back.viscous, m.viscous);
  // Four lines: "{", schema, description, the model; then "}".
  std::istringstream lines(text);
  std::string line;
  int count = 0, model_lines = 0;
  while (std::getline(lines, line)) {
    ++count;
    if (line.find("\"model\": {") != std::string::npos && line.back() == '}') ++model_lines;
  }
  EXPECT_EQ(count, 5);
  EXPECT_EQ(model_lines, 1);
}

TEST(IdentificationOutputs, TorqueTableHasOneRowPerEquation) {
  IdentificationResult r;
  for (int k = 0; k < 3; ++k) {
    EquationSample s;
    s.t = 0.5 * k;
    s.tau << 1.0 + k, 2.0, 3.0, 4.0;
    r.equations.data.equations.push_back(s);
    r.predicted_torque.push_back(Vec4<double>(0.1, 0.2, 0.3, 0.4 + k));
  }
  const std::string csv = TorqueComparisonCsv(r);
  EXPECT_EQ(csv,
            "t,tau_l,tau_r,tau_1,tau_2,model_tau_l,model_tau_r,model_tau_1,model_tau_2\n"
            "0,1,2,3,4,0.1,0.2,0.3,0.4\n"
            "0.5,2,2,3,4,0.1,0.2,0.3,1.4\n"
            "1,3,2,3,4,0.1,0.2,0.3,2.4\n");
}

TEST(ExcitationOutputs, DesignFileHoldsCoefficientsLimitsAndQuality) {
  ExcitationDesign d;
  d.trajectory.harmonics = 2;
  d.trajectory.channel[kExciteTheta2] = {0.4, {0.1, 0.2}, {0.3, 0.4}};
  d.condition_number = 2.5;
  d.design_parameters = {"m0", "J1"};
  d.inseparable_parameters = {"m1"};
  ExcitationDesignReportInput in;
  in.scenario_file = "s.json";
  in.log_file = "log.csv";
  in.limits.theta2_min = -0.2;
  in.seed = 42;
  const nlohmann::json j = ExcitationDesignToJson(d, in);
  EXPECT_EQ(j["schema"], "adrc.excitation/1");
  EXPECT_EQ(j["channels"]["theta2"]["center"], 0.4);
  EXPECT_EQ(j["channels"]["theta2"]["b"], (std::vector<double>{0.3, 0.4}));
  EXPECT_EQ(j["limits"]["theta2_range"], (std::vector<double>{-0.2, 1.2}));
  EXPECT_EQ(j["limits"]["max_torque"], (std::vector<double>{6, 6, 6, 14}));
  EXPECT_EQ(j["condition_number"], 2.5);
  EXPECT_EQ(j["inseparable_parameters"], (std::vector<std::string>{"m1"}));
  EXPECT_EQ(j["seed"], 42);
  EXPECT_EQ(j["log"], "log.csv");
  EXPECT_TRUE(j.contains("program"));
}

}  // namespace
}  // namespace adrc
