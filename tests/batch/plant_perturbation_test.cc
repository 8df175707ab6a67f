// Perturbation sampling: LHS fills every stratum of every dimension exactly once and covers the
// requested ranges; random sampling covers them too and is a prefix-stable pure function of
// (base seed, run index); a dimension's draws do not depend on the other dimensions; the
// controller's nominal model is never touched; every bad spec is refused with a message that
// names the field.
#include "src/batch/plant_perturbation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "src/batch/run_statistics.h"

namespace adrc {
namespace {

PerturbationSpec MixedSpec() {
  PerturbationSpec spec;
  spec.parameters.push_back({"m0", PerturbationKind::kUniform, 20.0});
  spec.parameters.push_back({"J0", PerturbationKind::kNormal, 10.0});
  spec.parameters.push_back({"l2", PerturbationKind::kUniform, 5.0});
  spec.disturbance.amplitude = UniformRange{2.0, 8.0};
  spec.disturbance.hold_intervals = {0.005, 0.01, 0.02};
  return spec;
}

double NormalCdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

TEST(PlantPerturbation, LhsFillsEveryStratumOnceInEveryDimension) {
  const PerturbationSpec spec = MixedSpec();
  ASSERT_EQ(ValidatePerturbationSpec(spec), "");
  const ModelParams nominal;
  const int n = 60;
  const auto runs = SamplePerturbations(spec, nominal, PlantHardware{}, n, 7, SamplingMethod::kLhs);
  ASSERT_EQ(runs.size(), static_cast<std::size_t>(n));
  std::set<int> m0_strata, j0_strata, l2_strata, amp_strata;
  std::array<int, 3> hold_count{};
  for (const PerturbationSample& s : runs) {
    // uniform ±20 %: u = (δ / 0.2 + 1) / 2
    const double u_m0 = (s.relative[0] / 0.2 + 1.0) / 2.0;
    ASSERT_GE(u_m0, 0.0);
    ASSERT_LT(u_m0, 1.0);
    m0_strata.insert(static_cast<int>(u_m0 * n));
    // normal σ = 10 %: u = Φ(δ / 0.1) (truncation at ±3σ keeps the stratum)
    const double z = s.relative[1] / 0.1;
    ASSERT_LE(std::abs(z), kNormalTruncation + 1e-12);
    j0_strata.insert(static_cast<int>(NormalCdf(z) * n));
    l2_strata.insert(static_cast<int>((s.relative[2] / 0.05 + 1.0) / 2.0 * n));
    ASSERT_TRUE(s.disturbance_amplitude);
    const double a = (*s.disturbance_amplitude)[0];
    EXPECT_EQ((*s.disturbance_amplitude)[1], a);
    amp_strata.insert(static_cast<int>((a - 2.0) / 6.0 * n));
    ASSERT_TRUE(s.hold_interval);
    const auto it = std::find(spec.disturbance.hold_intervals.begin(),
                              spec.disturbance.hold_intervals.end(), *s.hold_interval);
    ASSERT_NE(it, spec.disturbance.hold_intervals.end());
    ++hold_count[static_cast<std::size_t>(it - spec.disturbance.hold_intervals.begin())];
    // The perturbed plant holds the values; the rest is nominal.
    EXPECT_EQ(s.plant.m0, s.value[0]);
    EXPECT_DOUBLE_EQ(s.plant.m0, nominal.m0 * (1.0 + s.relative[0]));
    EXPECT_DOUBLE_EQ(s.plant.J0, nominal.J0 * (1.0 + s.relative[1]));
    EXPECT_EQ(s.plant.m1, nominal.m1);
    EXPECT_EQ(s.plant.J2, nominal.J2);
  }
  EXPECT_EQ(m0_strata.size(), static_cast<std::size_t>(n));
  EXPECT_EQ(j0_strata.size(), static_cast<std::size_t>(n));
  EXPECT_EQ(l2_strata.size(), static_cast<std::size_t>(n));
  EXPECT_EQ(amp_strata.size(), static_cast<std::size_t>(n));
  for (int c : hold_count) EXPECT_EQ(c, n / 3);  // 60 strata over 3 values: 20 each
}

TEST(PlantPerturbation, RandomSamplingCoversTheRangesAndHasTheRequestedMoments) {
  const PerturbationSpec spec = MixedSpec();
  const int n = 4000;
  const auto runs =
      SamplePerturbations(spec, ModelParams{}, PlantHardware{}, n, 3, SamplingMethod::kRandom);
  std::vector<double> m0, j0;
  for (const auto& s : runs) {
    m0.push_back(s.relative[0]);
    j0.push_back(s.relative[1]);
  }
  const auto [lo, hi] = std::minmax_element(m0.begin(), m0.end());
  EXPECT_GE(*lo, -0.2);
  EXPECT_LT(*hi, 0.2);
  EXPECT_LT(*lo, -0.199);
  EXPECT_GT(*hi, 0.199);
  EXPECT_NEAR(Mean(m0), 0.0, 0.01);
  EXPECT_NEAR(SampleStd(m0), 0.2 / std::sqrt(3.0), 0.005);  // uniform: half-width / √3
  EXPECT_NEAR(Mean(j0), 0.0, 0.01);
  EXPECT_NEAR(SampleStd(j0), 0.1, 0.005);
}

TEST(PlantPerturbation, RunsArePureFunctionsOfSeedAndIndex) {
  const PerturbationSpec spec = MixedSpec();
  const auto a =
      SamplePerturbations(spec, ModelParams{}, PlantHardware{}, 50, 11, SamplingMethod::kRandom);
  const auto b =
      SamplePerturbations(spec, ModelParams{}, PlantHardware{}, 20, 11, SamplingMethod::kRandom);
  for (std::size_t i = 0; i < b.size(); ++i) {  // random: a prefix does not depend on n
    EXPECT_EQ(a[i].relative, b[i].relative);
    EXPECT_EQ(a[i].seed, 11u + i);
    EXPECT_EQ(a[i].index, static_cast<int>(i));
  }
  const auto l1 =
      SamplePerturbations(spec, ModelParams{}, PlantHardware{}, 30, 11, SamplingMethod::kLhs);
  const auto l2 =
      SamplePerturbations(spec, ModelParams{}, PlantHardware{}, 30, 11, SamplingMethod::kLhs);
  for (std::size_t i = 0; i < l1.size(); ++i) EXPECT_EQ(l1[i].relative, l2[i].relative);
  const auto other =
      SamplePerturbations(spec, ModelParams{}, PlantHardware{}, 30, 12, SamplingMethod::kLhs);
  EXPECT_NE(l1[0].relative, other[0].relative);

  // A dimension's draws do not depend on which other dimensions are listed.
  PerturbationSpec only_j0;
  only_j0.parameters.push_back(spec.parameters[1]);
  const auto c =
      SamplePerturbations(only_j0, ModelParams{}, PlantHardware{}, 30, 11, SamplingMethod::kLhs);
  for (std::size_t i = 0; i < c.size(); ++i) EXPECT_EQ(c[i].relative[0], l1[i].relative[1]);
}

TEST(PlantPerturbation, ApplyChangesThePlantOnlyNeverTheNominalModel) {
  Scenario base = PaperScenario();
  const auto runs =
      SamplePerturbations(MixedSpec(), base.plant, base.hardware, 3, 1, SamplingMethod::kLhs);
  const Scenario s = ApplyPerturbation(base, runs[1]);
  EXPECT_EQ(s.plant.m0, runs[1].value[0]);
  EXPECT_EQ(s.nominal.m0, base.nominal.m0);
  EXPECT_EQ(s.nominal.J0, base.nominal.J0);
  EXPECT_EQ(s.disturbance.amplitude, *runs[1].disturbance_amplitude);
  EXPECT_EQ(s.disturbance.hold_interval, *runs[1].hold_interval);
  EXPECT_EQ(ValidateModelParameters(s.plant), "");
}

TEST(PlantPerturbation, EmptySpecGivesTheNominalPlantAndConsecutiveSeeds) {
  const ModelParams nominal;
  const auto runs = SamplePerturbations({}, nominal, PlantHardware{}, 4, 100, SamplingMethod::kLhs);
  ASSERT_EQ(runs.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(runs[static_cast<std::size_t>(i)].seed, 100u + static_cast<unsigned>(i));
    EXPECT_EQ(runs[static_cast<std::size_t>(i)].plant.m0, nominal.m0);
    EXPECT_FALSE(runs[static_cast<std::size_t>(i)].hold_interval);
  }
  EXPECT_TRUE(
      SamplePerturbations({}, nominal, PlantHardware{}, 0, 1, SamplingMethod::kLhs).empty());
}

TEST(PlantPerturbation, NormalQuantileInvertsTheCdf) {
  EXPECT_NEAR(NormalQuantile(0.975), 1.959963984540054, 1e-13);
  EXPECT_NEAR(NormalQuantile(0.5), 0.0, 1e-15);
  EXPECT_NEAR(NormalQuantile(0.001), -3.090232306167814, 1e-12);
  for (double u : {1e-10, 0.01, 0.02425, 0.1, 0.3, 0.7, 0.97575, 0.999}) {
    EXPECT_NEAR(NormalCdf(NormalQuantile(u)), u, 1e-14 + 1e-12 * u) << u;
    if (u >= 0.01) {
      EXPECT_NEAR(NormalQuantile(u), -NormalQuantile(1.0 - u), 1e-12) << u;
    }
  }
  EXPECT_TRUE(std::isinf(NormalQuantile(0.0)));
}

std::string Validate(const ParameterPerturbation& p) {
  PerturbationSpec spec;
  spec.parameters.push_back(p);
  return ValidatePerturbationSpec(spec);
}

TEST(PlantPerturbation, BadSpecsAreRefusedWithTheFieldNamed) {
  EXPECT_NE(Validate({"m3", PerturbationKind::kUniform, 10})
                .find("parameters[0].name = \"m3\": unknown plant parameter (did you mean"),
            std::string::npos);
  EXPECT_NE(Validate({"J_0", PerturbationKind::kUniform, 10}).find("did you mean \"J0\""),
            std::string::npos);
  EXPECT_NE(Validate({"g", PerturbationKind::kUniform, 10}).find("gravity"), std::string::npos);
  const std::string big = Validate({"m0", PerturbationKind::kUniform, 95});
  EXPECT_NE(big.find("parameters[0].percent = 95: must be in (0, 90]"), std::string::npos) << big;
  EXPECT_NE(big.find("negative"), std::string::npos);
  EXPECT_NE(Validate({"m0", PerturbationKind::kUniform, -5}).find("percent = -5"),
            std::string::npos);
  EXPECT_NE(Validate({"m0", PerturbationKind::kUniform, 0}).find("percent = 0"), std::string::npos);
  EXPECT_NE(Validate({"m0", PerturbationKind::kNormal, 40}).find("(0, 30]"), std::string::npos);
  EXPECT_NE(Validate({"m0", PerturbationKind::kUniform, NAN}).find("percent"), std::string::npos);
  EXPECT_EQ(Validate({"m0", PerturbationKind::kUniform, 90}), "");
  EXPECT_EQ(Validate({"viscous_2", PerturbationKind::kNormal, 30}), "");

  PerturbationSpec twice;
  twice.parameters = {{"m0", PerturbationKind::kUniform, 5}, {"m0", PerturbationKind::kNormal, 5}};
  EXPECT_NE(ValidatePerturbationSpec(twice).find("parameters[1].name = \"m0\": perturbed twice"),
            std::string::npos);
  PerturbationSpec amp;
  amp.disturbance.amplitude = UniformRange{5, 2};
  EXPECT_NE(ValidatePerturbationSpec(amp).find("disturbance.amplitude.max"), std::string::npos);
  amp.disturbance.amplitude = UniformRange{-1, 2};
  EXPECT_NE(ValidatePerturbationSpec(amp).find("disturbance.amplitude.min"), std::string::npos);
  PerturbationSpec hold;
  hold.disturbance.hold_intervals = {0.01, 0.0};
  EXPECT_NE(ValidatePerturbationSpec(hold).find("disturbance.hold_interval[1] = 0"),
            std::string::npos);
}

TEST(PlantPerturbation, SpecsThatDoNotSuitTheScenarioAreRefused) {
  Scenario s = PaperScenario();
  PerturbationSpec friction;
  friction.parameters.push_back({"viscous_l", PerturbationKind::kUniform, 10});
  EXPECT_NE(ValidatePerturbationForScenario(friction, s).find("nominal value"), std::string::npos);
  PerturbationSpec hold;
  hold.disturbance.hold_intervals = {0.0015};
  EXPECT_NE(ValidatePerturbationForScenario(hold, s).find("multiple"), std::string::npos);
  hold.disturbance.hold_intervals = {0.002};
  EXPECT_EQ(ValidatePerturbationForScenario(hold, s), "");
  s.disturbance.enabled = false;
  EXPECT_NE(ValidatePerturbationForScenario(hold, s).find("disabled"), std::string::npos);
}

TEST(PlantPerturbation, GroupsExpand) {
  EXPECT_EQ(ExpandParameterGroup("masses"), (std::vector<std::string>{"m0", "m1", "m2"}));
  EXPECT_EQ(ExpandParameterGroup("inertias"), (std::vector<std::string>{"J0", "J1", "J2"}));
  EXPECT_EQ(ExpandParameterGroup("r"), (std::vector<std::string>{"r"}));
}

TEST(PlantPerturbation, UnknownNameListsEveryParameterButGravityThenTheGroups) {
  EXPECT_EQ(ExpandParameterGroup("viscous"),
            (std::vector<std::string>{"viscous_l", "viscous_r", "viscous_1", "viscous_2"}));
  PerturbationSpec spec;
  spec.parameters.push_back({"m3", PerturbationKind::kUniform, 10.0});
  EXPECT_EQ(ValidatePerturbationSpec(spec),
            "parameters[0].name = \"m3\": unknown plant parameter (did you mean \"m0\"?); "
            "allowed: m0, m1, m2, l1, l2, J0, J1, J2, r, b, d, viscous_l, viscous_r, viscous_1, "
            "viscous_2, masses, inertias, viscous");
  spec.parameters[0].name = "g";
  EXPECT_EQ(ValidatePerturbationSpec(spec),
            "parameters[0].name = \"g\": gravity is not a plant parameter to perturb; allowed: "
            "m0, m1, m2, l1, l2, J0, J1, J2, r, b, d, viscous_l, viscous_r, viscous_1, viscous_2, "
            "masses, inertias, viscous");
}

}  // namespace
}  // namespace adrc
