// The stages of Identify() on their own (optim/identification/equation_error.h, covariance.h,
// coordinate_fit.h, motion_excitation.h): the equation-error passes recover known parameters
// from noise-free synthetic data whose torques satisfy the filtered equations exactly, the
// pass-2 covariance is σ̂² S (J_Bᵀ J_B)⁻¹ S of the whitened Jacobian, and the statistics and
// the excitation measure give known values.

#include <gtest/gtest.h>

#include <cmath>

#include "optim/identification/coordinate_fit.h"
#include "optim/identification/covariance.h"
#include "optim/identification/equation_error.h"
#include "optim/identification/motion_excitation.h"
#include "tests/optim/identification_test_util.h"

namespace adrc {
namespace {

using testing_util::MakeLog;
using testing_util::PerturbedTruth;

// The robot moving along a multi-sine (wheels, turret, pitch), 6 s at 1 kHz, without torques.
std::vector<LogSample> MotionRows(bool platform_moves = true) {
  std::vector<LogSample> rows(6000);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const double t = 1e-3 * static_cast<double>(k);
    LogSample& s = rows[k];
    s.t = t;
    const double wl = platform_moves ? 2.0 * std::sin(1.3 * t) + 0.7 * std::sin(4.1 * t) : 0.0;
    const double wr =
        platform_moves ? 1.5 * std::sin(1.7 * t + 1.0) + 0.9 * std::sin(3.3 * t) : 0.0;
    s.v << wl, wr, 0.8 * 2.1 * std::cos(2.1 * t) + 0.3 * 5.2 * std::cos(5.2 * t),
        0.5 * 1.9 * std::cos(1.9 * t + 0.4) + 0.2 * 4.6 * std::cos(4.6 * t);
    s.q << 0.0, 0.0, 0.2 * std::sin(0.9 * t), 0.8 * std::sin(2.1 * t) + 0.3 * std::sin(5.2 * t),
        0.3 + 0.5 * std::sin(1.9 * t + 0.4) + 0.2 * std::sin(4.6 * t);
  }
  return rows;
}

// The perturbed robot with m1 at the prior value: the data determine only m0 + m1, so with m1
// held at the prior the estimate of m0 is the truth's only then.
IdentifiedParameters<double> Truth() {
  IdentifiedParameters<double> p;
  p.model = PerturbedTruth();
  p.model.m1 = ModelParams{}.m1;
  return p;
}

// The log with the torques of `truth` on every interval (zero-order hold): every filtered
// equation holds exactly for `truth`.
IdentificationLog ExactLog(const IdentifiedParameters<double>& truth) {
  std::vector<LogSample> rows = MotionRows();
  const EquationSampleSet motion = BuildEquationSamples(MakeLog(rows, false), {});
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
    rows[i].tau = IntervalModelTorque(truth, motion.data.intervals[i]);
  }
  rows.back().tau = rows[rows.size() - 2].tau;
  return MakeLog(rows, false);
}

struct Stages {
  IdentificationLog log;
  EquationSampleSet equations;
  ParameterScaling scaling;
  EquationErrorPass1 pass1;
};

// Pass 1 on the exact log from the paper's values, the parameters without m1 (which no log
// separates from m0) and without geometry.
const Stages& ExactStages() {
  static const Stages* stages = [] {
    auto* s = new Stages;
    s->log = ExactLog(Truth());
    s->equations = BuildEquationSamples(s->log, {});
    const std::vector<int> requested = ParseIdentificationParameterList("m0,m2,J0,J1,J2,viscous");
    s->scaling = ScaleParameters(s->equations.data, {}, requested);
    s->pass1 = SolveEquationErrorPass1(s->equations.data, {}, s->scaling, false, {});
    return s;
  }();
  return *stages;
}

TEST(EquationErrorStages, TheSyntheticTorquesSatisfyTheEquationsOfTheTruth) {
  const Stages& s = ExactStages();
  double worst = 0.0, size = 0.0;
  for (const Vec4<double>& r : EquationErrorResiduals(s.equations.data, Truth())) {
    worst = std::max(worst, r.cwiseAbs().maxCoeff());
  }
  for (const EquationSample& e : s.equations.data.equations) {
    size = std::max(size, e.tau.cwiseAbs().maxCoeff());
  }
  EXPECT_GT(size, 0.5);
  EXPECT_LT(worst, 1e-12 * size);
}

TEST(EquationErrorStages, PassOneRecoversKnownParametersFromNoiseFreeData) {
  const Stages& s = ExactStages();
  EXPECT_TRUE(s.pass1.regressor.affine);
  EXPECT_TRUE(s.pass1.summary.usable);
  const IdentifiedParameters<double> truth = Truth();
  for (std::size_t j = 0; j < s.scaling.indices.size(); ++j) {
    const int idx = s.scaling.indices[j];
    const double expected = IdentificationParameterValue(truth, idx);
    EXPECT_NEAR(s.pass1.x[j] * s.scaling.scale[j], expected, 1e-6 * std::max(1.0, expected))
        << kIdentificationParameterNames[static_cast<std::size_t>(idx)];
  }
  // Friction (prior 0) is scaled by the coordinate's mean inertia, not by 1.
  EXPECT_NE(s.scaling.scale.back(), 1.0);
  EXPECT_EQ(s.scaling.lower.front(), 1e-6);  // m0 > 0
  EXPECT_EQ(s.scaling.lower.back(), 0.0);    // viscous ≥ 0
}

TEST(EquationErrorStages, PassTwoRecoversTheParametersWithTheCovarianceOfTheWhitenedJacobian) {
  const Stages& s = ExactStages();
  const IdentifiabilityAnalysis ia =
      AnalyzeIdentifiability(s.pass1.jacobian, s.pass1.sigma2, IdentifiabilityOptions{});
  ASSERT_EQ(ia.base.size(), s.scaling.indices.size());
  const EquationErrorPass2 pass2 =
      SolveEquationErrorPass2(s.equations.data, {}, s.scaling, s.pass1, ia.base, {});
  const IdentifiedParameters<double> truth = Truth();
  for (int idx : s.scaling.indices) {
    const double expected = IdentificationParameterValue(truth, idx);
    EXPECT_NEAR(IdentificationParameterValue(pass2.estimate, idx), expected,
                1e-6 * std::max(1.0, expected));
  }
  ASSERT_TRUE(pass2.covariance_computed);
  // The residual is affine: pass 2's whitened Jacobian is pass 1's, C = (JᵀJ)⁻¹.
  const Eigen::MatrixXd& J = s.pass1.jacobian;
  const Eigen::MatrixXd expected = (J.transpose() * J).inverse();
  const Eigen::MatrixXd& C = pass2.covariance.unscaled;
  EXPECT_LT((C - expected).norm(), 1e-6 * expected.norm());
  for (Eigen::Index a = 0; a < C.rows(); ++a) {
    const double sa = s.scaling.scale[static_cast<std::size_t>(a)];
    EXPECT_NEAR(pass2.covariance.covariance(a, a),
                pass2.residual_variance_factor * C(a, a) * sa * sa,
                1e-12 * pass2.covariance.covariance(a, a));
    EXPECT_DOUBLE_EQ(pass2.covariance.correlation(a, a), 1.0);
  }
  EXPECT_EQ(pass2.num_downweighted, 0u);
}

TEST(EquationErrorStages, TheNoiseJacobianOfNoiseFreeDataIsSmall) {
  const Stages& s = ExactStages();
  const Eigen::MatrixXd N = NoiseJacobian(s.log, s.equations, s.pass1, s.scaling, {});
  ASSERT_EQ(N.rows(), s.pass1.jacobian.rows());
  ASSERT_EQ(N.cols(), s.pass1.jacobian.cols());
  // The noise estimate of a smooth noise-free log is at the round-off level.
  EXPECT_LT(N.norm(), 1e-3 * s.pass1.jacobian.norm());
}

TEST(EquationErrorStages, TheEquationFitOfTheTruthIsExact) {
  const Stages& s = ExactStages();
  std::vector<Vec4<double>> predicted;
  const std::vector<CoordinateFit> fit =
      EquationFit(s.equations.data, Truth(), false, s.pass1.sigma, &predicted);
  ASSERT_EQ(fit.size(), 4u);
  ASSERT_EQ(predicted.size(), s.equations.data.equations.size());
  for (const CoordinateFit& f : fit) {
    EXPECT_GT(f.r2, 1.0 - 1e-12) << f.name;
    EXPECT_EQ(f.count, predicted.size());
  }
  EXPECT_EQ(fit[3].name, "tau_2");
  EXPECT_NEAR(predicted[7][2], s.equations.data.equations[7].tau[2], 1e-10);
}

TEST(Covariance, ScalesByTheVarianceFactorAndTheParameterScales) {
  Eigen::MatrixXd C(2, 2);
  C << 4.0, -1.0, -1.0, 1.0;
  const ParameterCovariance p = ScaleCovariance(C, 2.0, {10.0, 0.5});
  EXPECT_DOUBLE_EQ(p.covariance(0, 0), 800.0);
  EXPECT_DOUBLE_EQ(p.covariance(0, 1), -10.0);
  EXPECT_DOUBLE_EQ(p.covariance(1, 1), 0.5);
  EXPECT_DOUBLE_EQ(p.correlation(0, 1), -0.5);
  EXPECT_DOUBLE_EQ(p.correlation(1, 0), -0.5);
  EXPECT_EQ(p.unscaled, C);
  Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(2, 2);
  const Eigen::MatrixXd r = CorrelationMatrix(zero);
  EXPECT_EQ(r, Eigen::MatrixXd::Identity(2, 2));
}

TEST(CoordinateFit, GivesTheMomentsRSquaredAndLagOneAutocorrelation) {
  // Residuals alternate ±1 (ρ₁ = −1 up to the end effect), measured 0, 2, 0, 2, ….
  std::vector<double> e, y;
  for (int k = 0; k < 100; ++k) {
    e.push_back(k % 2 ? 1.0 : -1.0);
    y.push_back(k % 2 ? 2.0 : 0.0);
  }
  const CoordinateFit f = SummarizeResiduals("tau_l", "N m", e, y, 0.25);
  EXPECT_EQ(f.count, 100u);
  EXPECT_DOUBLE_EQ(f.mean, 0.0);
  EXPECT_DOUBLE_EQ(f.rms, 1.0);
  EXPECT_DOUBLE_EQ(f.max_abs, 1.0);
  EXPECT_DOUBLE_EQ(f.r2, 0.0);  // SS_res = SS_tot = 100
  EXPECT_NEAR(f.lag1_autocorrelation, -0.99, 1e-12);
  EXPECT_EQ(f.whitening_std, 0.25);
  EXPECT_TRUE(std::isnan(SummarizeResiduals("x", "", e, std::vector<double>(100, 3.0), 1).r2));
}

TEST(MotionExcitation, APlatformAtRestIsNotMovingWhileTheArmIs) {
  const EquationSampleSet moving = BuildEquationSamples(MakeLog(MotionRows(true), false), {});
  const EquationSampleSet still = BuildEquationSamples(MakeLog(MotionRows(false), false), {});
  const std::vector<MotionExcitation> a = MeasureMotionExcitation(moving, ModelParams{});
  const std::vector<MotionExcitation> b = MeasureMotionExcitation(still, ModelParams{});
  ASSERT_EQ(a.size(), 4u);
  for (const MotionExcitation& e : a) EXPECT_TRUE(e.moving) << e.name;
  EXPECT_FALSE(b[0].moving);
  EXPECT_FALSE(b[1].moving);
  EXPECT_TRUE(b[2].moving);
  EXPECT_TRUE(b[3].moving);
  // The turret rate 1.68 cos(2.1 t) + 1.56 cos(5.2 t) has RMS √((1.68² + 1.56²) / 2) ≈ 1.62.
  EXPECT_NEAR(a[2].rms_velocity, std::sqrt((1.68 * 1.68 + 1.56 * 1.56) / 2), 0.05);
  EXPECT_EQ(b[0].rms_velocity, 0.0);
}

}  // namespace
}  // namespace adrc
