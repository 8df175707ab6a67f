// The hardware record of a tuned gain set: adrc tune writes the hash, summary and torque limits
// of the plant it tuned on; the warning appears exactly when another plant's hash differs (not
// for the same hardware, not for a gain set without a record) and names both summaries; the
// recorded limits read back (null = no limit) and a damaged record is refused with its path.
#include "src/io/inputs/hardware_provenance.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/io/inputs/plant_hardware_json.h"
#include "src/io/inputs/scenario_json.h"
#include "src/io/reports/tune_outputs.h"

namespace adrc {
namespace {

PlantHardware Limited() {
  PlantHardware h;
  h.actuators.torque_limit = {20, 20, 15, ActuatorConfig::kNone};
  h.sensors.q_noise.fill(1e-4);
  return h;
}

TEST(HardwareProvenance, TuneRecordsThePlantItTunedOn) {
  TuneJob job;
  job.scenario = LoadScenarioFile("scenarios/paper.json");
  job.scenario.hardware = Limited();
  job.scenario_file = "scenarios/paper.json";
  TuneJobResult result;
  result.best_config = job.scenario.controller;
  const GainSet gains = TunedGainSet(job, result, nlohmann::json::object());
  const nlohmann::json& hw = gains.provenance.at("hardware");
  EXPECT_EQ(hw.at("hash"), HardwareHash(job.scenario.hardware));
  EXPECT_EQ(hw.at("summary"), HardwareSummary(job.scenario.hardware));
  EXPECT_EQ(hw.at("torque_limit"), nlohmann::json({20.0, 20.0, 15.0, nullptr}));
  // The record reads back as the plant's limits.
  const auto limits = ProvenanceTorqueLimits(gains);
  ASSERT_TRUE(limits);
  EXPECT_EQ((*limits)[2], 15.0);
  EXPECT_TRUE(std::isinf((*limits)[3]));
  EXPECT_EQ(hw.at("known_to_controller"), true);
  // Tuned with a controller that did not clip: deployed without limits, as it was tuned.
  GainSet unaware = gains;
  unaware.provenance["hardware"]["known_to_controller"] = false;
  const auto none = ProvenanceTorqueLimits(unaware);
  ASSERT_TRUE(none);
  for (double x : *none) EXPECT_TRUE(std::isinf(x));
}

TEST(HardwareProvenance, TheWarningAppearsExactlyWhenTheHardwareDiffers) {
  GainSet gains;
  gains.source = "tuned/gains.json";
  const PlantHardware tuned_on = Limited();
  EXPECT_EQ(TunedOnOtherHardwareWarning(gains, tuned_on), "");  // no record: no warning
  gains.provenance["hardware"] = HardwareProvenanceJson(tuned_on);
  EXPECT_EQ(TunedOnOtherHardwareWarning(gains, tuned_on), "");  // the same hardware
  PlantHardware other = tuned_on;
  other.actuators.lag[0] = 0.002;
  EXPECT_EQ(TunedOnOtherHardwareWarning(gains, other),
            "warning: tuned/gains.json was tuned on other hardware (" + HardwareSummary(tuned_on) +
                "); this scenario's plant has " + HardwareSummary(other));
  EXPECT_NE(TunedOnOtherHardwareWarning(gains, PlantHardware{}).find("ideal"), std::string::npos);
}

TEST(HardwareProvenance, ADamagedTorqueLimitRecordIsRefusedWithItsPath) {
  GainSet gains;
  gains.source = "g.json";
  EXPECT_FALSE(ProvenanceTorqueLimits(gains));
  gains.provenance["hardware"] = {{"torque_limit", {20, -1, 15, 15}}};
  try {
    ProvenanceTorqueLimits(gains);
    FAIL() << "accepted a negative limit";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("g.json: $.provenance.hardware.torque_limit[1]"),
              std::string::npos)
        << e.what();
  }
  gains.provenance["hardware"] = {{"torque_limit", {20, 20}}};
  EXPECT_THROW(ProvenanceTorqueLimits(gains), InputError);
}

}  // namespace
}  // namespace adrc
