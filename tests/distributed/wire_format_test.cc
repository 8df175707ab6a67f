// The wire records of adrc-mpi (src/distributed/wire_format.h): a run's sample and result
// survive the trip exactly, and the same value always gives the same bytes. (No MPI needed:
// wire_format.cc is plain C++, built into the test binary as well.)
#include "src/distributed/wire_format.h"

#include <gtest/gtest.h>

#include "src/batch/batch_runner.h"
#include "src/batch/robustness_study.h"
#include "src/batch/run_record.h"
#include "src/io/inputs/scenario_json.h"

namespace adrc::distributed {
namespace {

Scenario ShortScenario() {
  Scenario s = LoadScenarioFile("scenarios/paper.json");
  s.simulation.duration = 0.5;
  return s;
}

// Masses, inertias, the disturbance's amplitude and hold interval, and for run 1 a hardware
// change with a latency (flags 4 and 8).
std::vector<PerturbationSample> Samples(const Scenario& base) {
  PerturbationSpec spec;
  for (const char* n : {"m0", "m1", "J2"})
    spec.parameters.push_back({n, PerturbationKind::kUniform, 20.0});
  spec.disturbance.amplitude = UniformRange{2.0, 30.0};
  spec.disturbance.hold_intervals = {0.005, 0.01};
  auto samples = SamplePerturbations(spec, base.plant, base.hardware, 3, 7, SamplingMethod::kLhs);
  PlantHardware hw = base.hardware;
  hw.actuators.torque_limit = {40.0, 40.0, 30.0, 30.0};
  samples[1].hardware = hw;
  samples[1].latency = 0.0;
  return samples;
}

TEST(WireFormat, ASampleDecodesToTheSameRunAndEncodesToTheSameBytes) {
  const Scenario base = ShortScenario();
  const std::vector<PerturbationSample> samples = Samples(base);
  std::vector<char> bytes, again;
  AppendSamples(samples, &bytes);
  AppendSamples(samples, &again);
  ASSERT_EQ(bytes.size(), samples.size() * kWireSampleBytes);
  EXPECT_EQ(bytes, again);  // padding is zero: the same value, the same bytes
  const std::vector<PerturbationSample> decoded = DecodeSamples(bytes);
  ASSERT_EQ(decoded.size(), samples.size());
  const std::vector<RunResult> direct = RunBatch(base, base.controller, samples);
  const std::vector<RunResult> via_wire = RunBatch(base, base.controller, decoded);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    EXPECT_EQ(decoded[i].index, samples[i].index);
    EXPECT_EQ(decoded[i].seed, samples[i].seed);
    EXPECT_EQ(decoded[i].hardware.has_value(), samples[i].hardware.has_value());
    EXPECT_EQ(ScenarioToJson(ApplyPerturbation(base, decoded[i])),
              ScenarioToJson(ApplyPerturbation(base, samples[i])));
    EXPECT_TRUE(SameRecord(via_wire[i], direct[i])) << "run " << i;
  }
}

TEST(WireFormat, AResultDecodesToTheSameRecordSeedAndFinalState) {
  const Scenario base = ShortScenario();
  std::vector<RunResult> results = RunBatch(base, base.controller, Samples(base));
  results[2].status = RunStatus::kDiverged;  // every enum field survives
  results[2].divergence = DivergenceReason::kErrorBound;
  std::vector<char> bytes;
  AppendResults(results, &bytes);
  ASSERT_EQ(bytes.size(), results.size() * kWireResultBytes);
  const std::vector<RunResult> decoded = DecodeResults(bytes);
  ASSERT_EQ(decoded.size(), results.size());
  for (std::size_t i = 0; i < results.size(); ++i) {
    EXPECT_TRUE(SameRecord(decoded[i], results[i])) << "run " << i;
    EXPECT_EQ(decoded[i].seed, results[i].seed);
    EXPECT_EQ(decoded[i].final_state.q, results[i].final_state.q);
    EXPECT_EQ(decoded[i].final_state.v, results[i].final_state.v);
    EXPECT_EQ(decoded[i].metrics.deployment.peak_heading_rate,
              results[i].metrics.deployment.peak_heading_rate);
  }
  EXPECT_EQ(decoded[2].divergence, DivergenceReason::kErrorBound);
}

TEST(WireFormat, ConfigurationsRoundTripAndATruncatedMessageIsRefused) {
  const Scenario base = ShortScenario();
  std::vector<ControllerConfig> configs(2, base.controller);
  configs[1].kind = ControllerKind::kLadrc;
  configs[1].ladrc[0].omega_o = 123.0;
  std::vector<char> bytes;
  AppendConfigs(configs, &bytes);
  const std::vector<ControllerConfig> decoded = DecodeConfigs(bytes);
  ASSERT_EQ(decoded.size(), 2u);
  EXPECT_EQ(decoded[1].kind, ControllerKind::kLadrc);
  EXPECT_EQ(decoded[1].ladrc[0].omega_o, 123.0);
  bytes.pop_back();
  EXPECT_THROW(DecodeConfigs(bytes), std::runtime_error);
}

}  // namespace
}  // namespace adrc::distributed
