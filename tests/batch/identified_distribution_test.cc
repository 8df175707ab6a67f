// Plants drawn from an identification (src/batch/identified_distribution.h, through
// SamplePerturbations): 20,000 draws from a known covariance have its mean and covariance (within
// bounds derived from the sample size), for random and LHS sampling; a positive semi-definite
// (singular) covariance is sampled on its subspace; parameters not identifiable follow the
// uniform ±20 % fallback and move the combination's base parameter with them; truncation keeps
// every parameter positive; a run is a pure function of (distribution, seed, i); bad
// distributions are refused with the field, the value and what is allowed.
#include "src/batch/identified_distribution.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "src/batch/plant_perturbation.h"

namespace adrc {
namespace {

// m0, J0, m2 with correlations (−0.5 between m0 and J0, +0.3 between J0 and m2).
IdentifiedPlantDistribution ThreeParameters() {
  IdentifiedPlantDistribution d;
  d.identified = {{"m0", 24.0}, {"J0", 0.9}, {"m2", 5.0}};
  const double s0 = 0.5, s1 = 0.03, s2 = 0.2;
  d.covariance.resize(3, 3);
  d.covariance << s0 * s0, -0.5 * s0 * s1, 0.0,  //
      -0.5 * s0 * s1, s1 * s1, 0.3 * s1 * s2,    //
      0.0, 0.3 * s1 * s2, s2 * s2;
  d.coupling = Eigen::MatrixXd::Zero(3, 0);
  d.source = "identified.json";
  d.source_fnv1a64 = "0123456789abcdef";
  return d;
}

std::vector<PerturbationSample> Draw(const IdentifiedPlantDistribution& d, int n,
                                     SamplingMethod sampling, std::uint64_t seed = 3) {
  PerturbationSpec spec;
  spec.identified = std::make_shared<const IdentifiedPlantDistribution>(d);
  EXPECT_EQ(ValidatePerturbationSpec(spec), "");
  return SamplePerturbations(spec, ModelParams{}, PlantHardware{}, n, seed, sampling);
}

// Sample mean and covariance of the first `k` drawn values.
void Moments(const std::vector<PerturbationSample>& s, std::size_t k, Eigen::VectorXd* mean,
             Eigen::MatrixXd* cov) {
  const double n = static_cast<double>(s.size());
  *mean = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(k));
  for (const PerturbationSample& x : s) {
    for (std::size_t a = 0; a < k; ++a) (*mean)[static_cast<Eigen::Index>(a)] += x.value[a] / n;
  }
  *cov = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(k));
  for (const PerturbationSample& x : s) {
    for (std::size_t a = 0; a < k; ++a) {
      for (std::size_t b = 0; b < k; ++b) {
        (*cov)(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) +=
            (x.value[a] - (*mean)[static_cast<Eigen::Index>(a)]) *
            (x.value[b] - (*mean)[static_cast<Eigen::Index>(b)]) / (n - 1.0);
      }
    }
  }
}

// Mean within 4 standard errors σ/√n; covariance entry (a, b) within 4 standard errors
// √((Σ_aa Σ_bb + Σ_ab²) / n) (the normal's sampling variance of a covariance).
void ExpectMoments(const IdentifiedPlantDistribution& d, const std::vector<PerturbationSample>& s) {
  Eigen::VectorXd mean;
  Eigen::MatrixXd cov;
  const std::size_t k = d.identified.size();
  Moments(s, k, &mean, &cov);
  const double n = static_cast<double>(s.size());
  const Eigen::MatrixXd& c = d.covariance;
  for (Eigen::Index a = 0; a < static_cast<Eigen::Index>(k); ++a) {
    EXPECT_NEAR(mean[a], d.identified[static_cast<std::size_t>(a)].estimate,
                4.0 * std::sqrt(c(a, a) / n))
        << d.identified[static_cast<std::size_t>(a)].name;
    for (Eigen::Index b = 0; b < static_cast<Eigen::Index>(k); ++b) {
      const double se = std::sqrt((c(a, a) * c(b, b) + c(a, b) * c(a, b)) / n);
      EXPECT_NEAR(cov(a, b), c(a, b), 4.0 * se) << a << "," << b;
    }
  }
}

TEST(IdentifiedDistribution, RandomDrawsHaveTheMeanAndCovariance) {
  const IdentifiedPlantDistribution d = ThreeParameters();
  const auto s = Draw(d, 20000, SamplingMethod::kRandom);
  ExpectMoments(d, s);
  // The plant carries the draw; the relative change is against the nominal plant.
  EXPECT_EQ(s[5].plant.m0, s[5].value[0]);
  EXPECT_EQ(s[5].plant.J2, ModelParams{}.J2);
  EXPECT_DOUBLE_EQ(s[5].relative[0], s[5].value[0] / ModelParams{}.m0 - 1.0);
}

TEST(IdentifiedDistribution, LhsDrawsHaveTheMeanAndCovariance) {
  const IdentifiedPlantDistribution d = ThreeParameters();
  ExpectMoments(d, Draw(d, 20000, SamplingMethod::kLhs));
}

TEST(IdentifiedDistribution, SemiDefiniteCovarianceIsSampledOnItsSubspace) {
  // m0 and m1 perfectly anti-correlated (only m0 + m1 is uncertain... not at all): rank 1.
  IdentifiedPlantDistribution d;
  d.identified = {{"m0", 22.0}, {"m1", 8.0}};
  d.covariance.resize(2, 2);
  d.covariance << 0.04, -0.04, -0.04, 0.04;
  d.coupling = Eigen::MatrixXd::Zero(2, 0);
  d.source = "x.json";
  ASSERT_EQ(ValidateIdentifiedDistribution(d), "");
  const auto s = Draw(d, 20000, SamplingMethod::kRandom);
  ExpectMoments(d, s);
  for (const PerturbationSample& x : s) EXPECT_NEAR(x.value[0] + x.value[1], 30.0, 1e-12);
}

TEST(IdentifiedDistribution, UnidentifiableParametersFollowTheUniformFallback) {
  // m0 stands for m0 + m1 (m1 not identifiable, held at 8): m0 = x − (m1 − 8).
  IdentifiedPlantDistribution d;
  d.identified = {{"m0", 22.0}};
  d.covariance = Eigen::MatrixXd::Constant(1, 1, 0.01);
  d.fallback = {{"m1", 8.0}, {"J1", 0.04}};
  d.coupling = Eigen::MatrixXd::Zero(1, 2);
  d.coupling(0, 0) = 1.0;
  d.source = "x.json";
  ASSERT_EQ(ValidateIdentifiedDistribution(d), "");
  const int n = 20000;
  const auto s = Draw(d, n, SamplingMethod::kRandom);
  double sum_j1 = 0, sum_j1_sq = 0, sum_c = 0, sum_c_sq = 0;
  for (const PerturbationSample& x : s) {
    ASSERT_EQ(x.value.size(), 3u);
    const double m1 = x.value[1], j1 = x.value[2];
    EXPECT_GE(m1, 0.8 * 8.0);
    EXPECT_LE(m1, 1.2 * 8.0);
    EXPECT_GE(j1, 0.8 * 0.04);
    EXPECT_LE(j1, 1.2 * 0.04);
    EXPECT_EQ(x.plant.m1, m1);
    EXPECT_EQ(x.plant.J1, j1);
    sum_j1 += j1;
    sum_j1_sq += j1 * j1;
    const double combination = x.value[0] + m1;  // the data determined m0 + m1 = 30 ± 0.1
    sum_c += combination;
    sum_c_sq += combination * combination;
  }
  // Uniform on [0.8, 1.2]·0.04: mean 0.04, variance (0.4·0.04)²/12.
  const double var_u = std::pow(0.4 * 0.04, 2) / 12.0;
  EXPECT_NEAR(sum_j1 / n, 0.04, 4.0 * std::sqrt(var_u / n));
  EXPECT_NEAR(sum_j1_sq / n - std::pow(sum_j1 / n, 2), var_u, 4.0 * var_u * std::sqrt(0.8 / n));
  EXPECT_NEAR(sum_c / n, 30.0, 4.0 * std::sqrt(0.01 / n));
  EXPECT_NEAR(sum_c_sq / n - std::pow(sum_c / n, 2), 0.01, 4.0 * 0.01 * std::sqrt(2.0 / n));
}

TEST(IdentifiedDistribution, TruncationKeepsEveryParameterPositive) {
  // J2 with a relative std of 60 % and viscous_1 at 0.01 ± 0.02: J2 ≥ 0.1 estimate by
  // resampling, viscous_1 clipped at 0.
  IdentifiedPlantDistribution d;
  d.identified = {{"J2", 0.03}, {"viscous_1", 0.01}};
  d.covariance = Eigen::MatrixXd::Zero(2, 2);
  d.covariance(0, 0) = std::pow(0.6 * 0.03, 2);
  d.covariance(1, 1) = std::pow(0.02, 2);
  d.coupling = Eigen::MatrixXd::Zero(2, 0);
  d.source = "x.json";
  int clipped = 0;
  for (const PerturbationSample& x : Draw(d, 5000, SamplingMethod::kLhs)) {
    EXPECT_GE(x.plant.J2, 0.1 * 0.03);
    EXPECT_GE(x.plant.viscous[2], 0.0);
    clipped += x.plant.viscous[2] == 0.0;
  }
  EXPECT_GT(clipped, 5000 / 5);  // P(N(0.01, 0.02²) < 0) = 31 %
}

TEST(IdentifiedDistribution, ARunIsAPureFunctionOfTheSeedAndItsIndex) {
  const IdentifiedPlantDistribution d = ThreeParameters();
  const auto a = Draw(d, 10, SamplingMethod::kRandom, 5);
  const auto b = Draw(d, 40, SamplingMethod::kRandom, 5);
  const auto c = Draw(d, 10, SamplingMethod::kRandom, 6);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].value, b[i].value) << i;
    EXPECT_NE(a[i].value, c[i].value) << i;
  }
  const auto l1 = Draw(d, 12, SamplingMethod::kLhs, 5), l2 = Draw(d, 12, SamplingMethod::kLhs, 5);
  for (std::size_t i = 0; i < l1.size(); ++i) EXPECT_EQ(l1[i].value, l2[i].value);
}

TEST(IdentifiedDistribution, BadDistributionsAreRefusedWithTheFieldAndWhatIsAllowed) {
  struct Case {
    const char* what;
    void (*edit)(IdentifiedPlantDistribution*);
    const char* message;
  };
  const Case cases[] = {
      {"not symmetric", [](IdentifiedPlantDistribution* d) { d->covariance(0, 1) *= 2; },
       "covariance.matrix[0][1] = -0.015: must equal covariance.matrix[1][0] = -0.0075 (a "
       "covariance is symmetric"},
      {"not PSD",
       [](IdentifiedPlantDistribution* d) {
         d->covariance(0, 1) = d->covariance(1, 0) = 0.1;  // |corr| > 1
       },
       "covariance.matrix: smallest eigenvalue"},
      {"negative variance", [](IdentifiedPlantDistribution* d) { d->covariance(2, 2) = -1; },
       "covariance.matrix[2][2] = -1: must be >= 0 (a variance)"},
      {"none identified",
       [](IdentifiedPlantDistribution* d) {
         d->identified.clear();
         d->covariance.resize(0, 0);
       },
       "covariance.parameters = []: no identifiable parameter"},
      {"coulomb", [](IdentifiedPlantDistribution* d) { d->identified[1].name = "coulomb_1"; },
       "parameters.coulomb_1: not a parameter of the scenario's plant model (the simulated plant "
       "has no Coulomb friction; identify without it); allowed: m0, m1"},
      {"gravity", [](IdentifiedPlantDistribution* d) { d->identified[1].name = "g"; },
       "parameters.g: not a parameter of the scenario's plant model"},
      {"negative mass", [](IdentifiedPlantDistribution* d) { d->identified[2].estimate = -5; },
       "parameters.m2.estimate = -5: must be > 0"},
  };
  for (const Case& c : cases) {
    IdentifiedPlantDistribution d = ThreeParameters();
    c.edit(&d);
    const std::string err = ValidateIdentifiedDistribution(d);
    EXPECT_NE(err.find(c.message), std::string::npos) << c.what << ": " << err;
  }
  EXPECT_EQ(ValidateIdentifiedDistribution(ThreeParameters()), "");
  // With ad-hoc plant parameters in the same spec.
  PerturbationSpec spec;
  spec.identified = std::make_shared<const IdentifiedPlantDistribution>(ThreeParameters());
  spec.parameters.push_back({"m0", PerturbationKind::kUniform, 20.0});
  EXPECT_NE(
      ValidatePerturbationSpec(spec).find("the plant parameters come from the identification"),
      std::string::npos);
}

}  // namespace
}  // namespace adrc
