// The hardware part of a perturbation spec in its two forms: --perturb text and the scenario's
// robustness.perturbation JSON read into the same spec and write back to themselves (a tune job
// stores the text); a spec without hardware keeps its JSON form; bad items are refused naming
// the item or the JSON path, the value and the rule.
#include "src/io/inputs/perturbation_json.h"

#include <gtest/gtest.h>

#include <string>

namespace adrc {
namespace {

using nlohmann::json;

std::string TextError(const std::string& text) {
  try {
    ParsePerturbationText(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

std::string JsonError(const json& spec) {
  try {
    PerturbationSpecFromJson(JsonNode(spec, "$.robustness.perturbation", "s.json"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(PerturbationJson, HardwareTextAndJsonGiveTheSameSpecAndWriteBack) {
  const std::string text =
      "masses=10%,torque_limit=20%,lag=normal:10%,rate_limit.tau_2=5%,q_noise=50%,"
      "latency=0/0.001/0.002";
  const PerturbationSpec spec = ParsePerturbationText(text);
  ASSERT_EQ(spec.parameters.size(), 3u);  // masses expand
  ASSERT_EQ(spec.hardware.scaled.size(), 4u);
  EXPECT_EQ(spec.hardware.scaled[1].name, "lag");
  EXPECT_EQ(spec.hardware.scaled[1].kind, PerturbationKind::kNormal);
  EXPECT_EQ(spec.hardware.scaled[2].name, "rate_limit.tau_2");
  EXPECT_EQ(spec.hardware.scaled[3].percent, 50.0);
  EXPECT_EQ(spec.hardware.latencies, (std::vector<double>{0.0, 0.001, 0.002}));

  const std::string back = PerturbationSpecToText(spec);
  EXPECT_EQ(PerturbationSpecToText(ParsePerturbationText(back)), back);
  EXPECT_NE(back.find("torque_limit=20%"), std::string::npos) << back;
  EXPECT_NE(back.find("latency=0/0.001/0.002"), std::string::npos) << back;

  const json j = PerturbationSpecToJson(spec);
  EXPECT_EQ(j["hardware"]["latency"], json({0.0, 0.001, 0.002}));
  EXPECT_EQ(j["hardware"]["scaled"][0]["name"], "torque_limit");
  const PerturbationSpec from_json =
      PerturbationSpecFromJson(JsonNode(j, "$.robustness.perturbation", "s.json"));
  EXPECT_EQ(PerturbationSpecToJson(from_json), j);
  EXPECT_EQ(PerturbationSpecToText(from_json), back);
}

TEST(PerturbationJson, ASpecWithoutHardwareKeepsItsJsonForm) {
  const json j = PerturbationSpecToJson(ParsePerturbationText("masses=20%,hold=0.005/0.01"));
  EXPECT_FALSE(j.contains("hardware"));
  EXPECT_EQ(j.size(), 2u);  // parameters, disturbance
}

TEST(PerturbationJson, BadHardwareItemsAreRefusedWithTheItemAndTheRule) {
  EXPECT_NE(
      TextError("torque_limt=10%")
          .find("--perturb \"torque_limt=10%\": \"torque_limt\": unknown plant parameter (did "
                "you mean \"torque_limit\"?)"),
      std::string::npos);
  EXPECT_NE(TextError("lag=-5%").find("--perturb \"lag=-5%\": percentage -5 must be in (0, 90] "
                                      "for a uniform perturbation"),
            std::string::npos);
  EXPECT_NE(TextError("q_noise=normal:31%").find("must be in (0, 30] for a normal"),
            std::string::npos);
  EXPECT_NE(TextError("latency=0/-0.001").find("each L >= 0 in s (whole control periods)"),
            std::string::npos);
  EXPECT_NE(TextError("latency=0.001,latency=0.002").find("the latency is given twice"),
            std::string::npos);
  EXPECT_NE(TextError("torque_limit.tau_1=5%,torque_limit=5%")
                .find("\"torque_limit\" scales a value that \"torque_limit.tau_1\" scales too"),
            std::string::npos);
}

TEST(PerturbationJson, BadHardwareJsonIsRefusedWithItsPath) {
  EXPECT_NE(JsonError({{"hardware", {{"scaled", {{{"name", "lags"}, {"percent", 5}}}}}}})
                .find("s.json: $.robustness.perturbation.hardware.scaled[0].name = \"lags\": "
                      "unknown hardware quantity (did you mean \"lag\"?)"),
            std::string::npos);
  EXPECT_NE(JsonError({{"hardware", {{"scaled", {{{"name", "lag"}, {"percent", -1}}}}}}})
                .find("hardware.scaled[0].percent = -1: must be in (0, 90]"),
            std::string::npos);
  EXPECT_NE(JsonError({{"hardware", {{"latency", {0.001, -0.002}}}}})
                .find("$.robustness.perturbation.hardware.latency[1]"),
            std::string::npos);
  EXPECT_NE(JsonError({{"hardware", {{"lag", 5}}}}).find("hardware.lag"), std::string::npos);
  EXPECT_NE(JsonError({{"parameters", {{{"name", "torque_limit"}, {"percent", 5}}}}})
                .find("(a hardware quantity: list it under hardware.scaled)"),
            std::string::npos);
}

}  // namespace
}  // namespace adrc
