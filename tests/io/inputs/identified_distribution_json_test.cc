// --perturb-from's reader (src/io/inputs/identified_distribution_json.h): an identified.json as
// `adrc identify` writes it (IdentificationResultToJson) gives the estimate, the covariance, the
// unidentifiable parameters and the combination coupling; the object written into job.json reads
// back to the same bits; every bad file is refused naming the file, the JSON path, the value and
// what is allowed.
#include "src/io/inputs/identified_distribution_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "src/io/reports/identification_json.h"

namespace adrc {
namespace {

using nlohmann::json;

ParameterEstimate Estimate(int index, double estimate, double std, bool identified) {
  ParameterEstimate e;
  e.index = index;
  e.name = std::string(kIdentificationParameterNames[static_cast<std::size_t>(index)]);
  e.prior = estimate;
  e.scale = estimate;
  e.estimate = estimate;
  e.std = identified ? std : std::nan("");
  e.status = identified ? EstimateStatus::kIdentified : EstimateStatus::kNotIdentifiable;
  if (!identified) e.reason = "linearly dependent on m0";
  return e;
}

// m0 and J0 identified (m0 stands for m0 + m1), m1 not identifiable (held at 8).
json IdentifiedJson() {
  IdentificationResult r;
  r.parameters = {Estimate(0, 24.1, 0.3, true), Estimate(1, 8.0, 0.0, false),
                  Estimate(5, 0.93, 0.02, true)};
  r.identified = {0, 2};
  r.covariance.resize(2, 2);
  r.covariance << 0.09, -0.001, -0.001, 0.0004;
  r.correlation = r.covariance;
  r.identifiability.base = {0, 2};
  r.identifiability.dependent = {1};
  r.identifiability.dependence = {DependenceKind::kLinearlyDependent};
  r.identifiability.dependent_scaled_std = {std::numeric_limits<double>::infinity()};
  IdentifiedCombination c;
  c.terms = {{0, 1.0}, {1, 1.0}};
  c.expression = "m0 + m1";
  c.value = 32.1;
  c.std = 0.3;
  r.combinations = {c};
  r.estimate.model.m0 = 24.1;
  r.estimate.model.J0 = 0.93;
  return IdentificationResultToJson(r, IdentificationReportInput{});
}

TEST(IdentifiedDistributionJson, ReadsWhatAdrcIdentifyWrites) {
  const json j = IdentifiedJson();
  const std::string source = "identify/identified.json";
  const IdentifiedPlantDistribution d =
      IdentifiedDistributionFromJson(JsonNode(j, "$", source), "00000000000000aa");
  ASSERT_EQ(d.identified.size(), 2u);
  EXPECT_EQ(d.identified[0].name, "m0");
  EXPECT_EQ(d.identified[0].estimate, 24.1);
  EXPECT_EQ(d.identified[1].name, "J0");
  EXPECT_EQ(d.covariance(0, 1), -0.001);
  EXPECT_EQ(d.covariance(1, 1), 0.0004);
  ASSERT_EQ(d.fallback.size(), 1u);
  EXPECT_EQ(d.fallback[0].name, "m1");
  EXPECT_EQ(d.fallback[0].estimate, 8.0);
  EXPECT_EQ(d.fallback_percent, 20.0);
  EXPECT_EQ(d.coupling(0, 0), 1.0);  // m0 moves against m1
  EXPECT_EQ(d.coupling(1, 0), 0.0);
  EXPECT_EQ(d.source, source);
  EXPECT_EQ(d.source_fnv1a64, "00000000000000aa");

  // What job.json holds reads back to the same bits (and writes the same JSON again).
  const json written = IdentifiedDistributionToJson(d);
  const IdentifiedPlantDistribution back =
      IdentifiedDistributionFromJson(JsonNode(written, "$.perturb_from", "job.json"));
  EXPECT_EQ(IdentifiedDistributionToJson(back), written);
  EXPECT_EQ(back.source, source);
  EXPECT_EQ(back.covariance, d.covariance);
  EXPECT_EQ(back.coupling, d.coupling);
}

TEST(IdentifiedDistributionJson, BadFilesAreRefusedNamingThePathTheValueAndWhatIsAllowed) {
  struct Case {
    const char* what;
    void (*edit)(json*);
    const char* message;
  };
  const Case cases[] = {
      {"schema", [](json* j) { (*j)["schema"] = "adrc.model/1"; },
       "f.json: $.schema = \"adrc.model/1\": must be \"adrc.identification/1\""},
      {"no covariance", [](json* j) { j->erase("covariance"); },
       "f.json: $.covariance.parameters: missing required key"},
      {"null entry", [](json* j) { (*j)["covariance"]["matrix"][1][0] = nullptr; },
       "f.json: $.covariance.matrix[1][0] = null: must be a number"},
      {"not symmetric", [](json* j) { (*j)["covariance"]["matrix"][1][0] = 0.5; },
       "f.json: $.covariance.matrix[0][1] = -0.001: must equal covariance.matrix[1][0] = 0.5"},
      {"not PSD",
       [](json* j) {
         (*j)["covariance"]["matrix"][0][1] = 0.5;
         (*j)["covariance"]["matrix"][1][0] = 0.5;
       },
       "f.json: $.covariance.matrix: smallest eigenvalue"},
      {"none identifiable",
       [](json* j) {
         for (auto& p : (*j)["parameters"]) p["identifiable"] = false;
         (*j)["covariance"] = {{"parameters", json::array()}, {"matrix", json::array()}};
         (*j)["identifiability"]["combinations"] = json::array();
       },
       "f.json: $.covariance.parameters = []: no identifiable parameter"},
      {"coulomb",
       [](json* j) {
         (*j)["parameters"]["coulomb_1"] = {{"estimate", 0.2}, {"identifiable", false}};
       },
       "f.json: $.parameters.coulomb_1: not a parameter of the scenario's plant model"},
      {"unlisted", [](json* j) { (*j)["covariance"]["parameters"][1] = "m1"; },
       "f.json: $.covariance.parameters[1] = \"m1\": must be a parameter that $.parameters lists "
       "as identifiable"},
  };
  for (const Case& c : cases) {
    json j = IdentifiedJson();
    c.edit(&j);
    try {
      IdentifiedDistributionFromJson(JsonNode(j, "$", "f.json"), "0");
      ADD_FAILURE() << c.what << ": accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos)
          << c.what << ": " << e.what();
    }
  }
  const std::string missing = (std::filesystem::temp_directory_path() / "no-such-identified.json");
  try {
    LoadIdentifiedDistribution(missing);
    ADD_FAILURE() << "a missing file was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(missing + ": cannot read identified.json"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace adrc
