// Model identification (optim/identification): round trips on simulated logs, honesty of the
// reported standard deviations, identifiability, the Jet model against the double model, and
// the excitation design.
//
// Logs: the perturbed robot (masses and inertias off by up to ±15 %, viscous friction) tracking
// an exciting trajectory for 10 s at 1 kHz with the paper's ±5 N end-effector force logged.

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "optim/identification/differentiator.h"
#include "optim/identification/excitation.h"
#include "optim/identification/identification_model.h"
#include "optim/identification/identifier.h"
#include "src/common/input_error.h"
#include "src/model/mobile_manipulator.h"
#include "src/sim/closed_loop_simulator.h"
#include "tests/optim/identification_test_util.h"

namespace adrc {
namespace {

using testing_util::AddNoise;
using testing_util::MakeLog;
using testing_util::NoiseLevels;
using testing_util::PerturbedTruth;
using testing_util::TestScenario;
using testing_util::TestTrajectory;
using testing_util::TrueValueOf;

// The noise-free 10 s log of the perturbed robot (computed once).
const std::vector<LogSample>& CleanRows() {
  static const std::vector<LogSample> rows = [] {
    const Scenario s = TestScenario(PerturbedTruth());
    return SimulateExcitation(s, TestTrajectory(10.0), ExcitationLimits{}, 1);
  }();
  return rows;
}

IdentifiedParameters<double> PaperPrior() { return IdentifiedParameters<double>{}; }

const ParameterEstimate& Find(const IdentificationResult& r, const std::string& name) {
  for (const ParameterEstimate& e : r.parameters) {
    if (e.name == name) return e;
  }
  ADD_FAILURE() << "no parameter " << name;
  return r.parameters.front();
}

bool HasWarningMentioning(const IdentificationResult& r, const std::string& word) {
  for (const std::string& w : r.warnings) {
    if (w.find(word) != std::string::npos) return true;
  }
  return false;
}

// ---------------------------------------------------------------------------------------------
// The model used by the residuals.

TEST(IdentificationModel, JetAndDoubleModelsGiveTheSameResiduals) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  IdentifiedParameters<double> p;
  p.model = PerturbedTruth();
  p.coulomb = {0.1, 0.2, 0.05, 0.07};
  const int kIdx[6] = {0, 2, 5, 6, 7, 14};  // m0 m2 J0 J1 J2 viscous_1
  using J = ceres::Jet<double, 6>;
  for (int trial = 0; trial < 50; ++trial) {
    IntervalSample s;
    s.q << u(rng), u(rng), 3 * u(rng), 3 * u(rng), 1.5 * u(rng);
    s.trig = ComputeTrig(s.q);
    s.v << 5 * u(rng), 5 * u(rng), u(rng), u(rng);
    s.accel << 10 * u(rng), 10 * u(rng), 3 * u(rng), 3 * u(rng);
    s.force_body << 5 * u(rng), 5 * u(rng);
    const Vec4<double> rd = IntervalModelTorque(p, s);
    IdentifiedParameters<J> pj = p.Cast<J>();
    for (int i = 0; i < 6; ++i) {
      J x(IdentificationParameterValue(p, kIdx[i]));
      x.v[i] = 1.0;
      IdentificationParameterByIndex(pj, kIdx[i]) = x;
    }
    const Vec4<J> rj = IntervalModelTorque(pj, s);
    for (int c = 0; c < 4; ++c) {
      EXPECT_NEAR(rj[c].a, rd[c], 1e-12 * (1.0 + std::abs(rd[c])));
      // The Jet derivatives against central differences of the double model.
      for (int i = 0; i < 6; ++i) {
        const double h = 1e-6 * (1.0 + std::abs(IdentificationParameterValue(p, kIdx[i])));
        IdentifiedParameters<double> a = p, b = p;
        IdentificationParameterByIndex(a, kIdx[i]) += h;
        IdentificationParameterByIndex(b, kIdx[i]) -= h;
        const double fd = (IntervalModelTorque(a, s)[c] - IntervalModelTorque(b, s)[c]) / (2 * h);
        EXPECT_NEAR(rj[c].v[i], fd, 1e-6 * (1.0 + std::abs(fd)));
      }
    }
    // Independent path: Mr, h from the literal definition (full M, S, c) and J_aᵀF from J.
    const ReducedDynamics<double> ref = ComputeReducedDynamicsReference(p.model, s.q, s.v);
    const Vec2<double> fw(s.trig.cphi * s.force_body[0] - s.trig.sphi * s.force_body[1],
                          s.trig.sphi * s.force_body[0] + s.trig.cphi * s.force_body[1]);
    const Vec4<double> ft = EndEffectorForceToJointTorque(TaskJacobian(p.model, s.q), fw);
    const Vec4<double> expected = ref.mass * s.accel + ref.bias - ft;
    for (int c = 0; c < 4; ++c)
      EXPECT_NEAR(rd[c], expected[c], 1e-10 * (1.0 + std::abs(expected[c])));
  }
}

TEST(IdentificationModel, ReducedSimulationMatchesThePlant) {
  IdentifiedParameters<double> p;
  p.model = PerturbedTruth();
  PlantState x;
  x.q << 0.3, -0.2, 0.4, 0.7, 0.5;
  x.v << 2.0, -1.0, 0.5, -0.4;
  ReducedState<double> z;
  z << x.q[2], x.q[3], x.q[4], x.v;
  const Eigen::Vector4d tau(0.3, -0.2, 0.5, 7.0);
  const Eigen::Vector2d f(2.0, -3.0);
  for (int k = 0; k < 200; ++k) {
    Rk4Step(p.model, 1e-3, tau, f, &x);
    ReducedRk4Step(p, 1e-3, tau, tau, f, f, 0.01, &z);
  }
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(z[i], x.q[2 + i], 1e-12);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(z[3 + i], x.v[i], 1e-11);
}

TEST(IdentificationModel, SavitzkyGolayIsExactForPolynomialsOnIrregularSteps) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> jitter(0.7, 1.3);
  double t[21];
  t[0] = 0.3;
  for (int i = 1; i < 21; ++i) t[i] = t[i - 1] + 1e-3 * jitter(rng);
  double d[21], s[21];
  SavitzkyGolayWeights(t, 10, 2, d, s);
  double deriv = 0.0, value = 0.0;
  const double tc = t[10];
  for (int i = 0; i < 21; ++i) {
    const double x = 1.0 + 2.0 * t[i] - 3.0 * t[i] * t[i];
    deriv += d[i] * x;
    value += s[i] * x;
  }
  EXPECT_NEAR(deriv, 2.0 - 6.0 * tc, 1e-9);
  EXPECT_NEAR(value, 1.0 + 2.0 * tc - 3.0 * tc * tc, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Round trips.

TEST(Identification, RecoversEveryIdentifiableParameterWithinOnePercentWithoutNoise) {
  const ModelParams truth = PerturbedTruth();
  const IdentificationResult r = Identify(MakeLog(CleanRows()), PaperPrior(), {});
  ASSERT_EQ(r.parameters.size(), 10u);
  for (const ParameterEstimate& e : r.parameters) {
    if (e.status != EstimateStatus::kIdentified) continue;
    const double t = TrueValueOf(r, e.index, truth);
    EXPECT_NEAR(e.estimate, t, 0.01 * std::abs(t)) << e.name;
  }
  // m1 is not separable from m0; the identified combination is the true sum.
  EXPECT_EQ(Find(r, "m1").status, EstimateStatus::kNotIdentifiable);
  ASSERT_EQ(r.combinations.size(), 1u);
  EXPECT_EQ(r.combinations[0].expression, "m0 + m1");
  EXPECT_NEAR(r.combinations[0].value, truth.m0 + truth.m1, 1e-4 * (truth.m0 + truth.m1));
  // The identified model reproduces the true dynamics.
  const ModelParams& m = r.estimate.model;
  Vec5<double> q;
  q << 0, 0, 0.3, 0.8, 0.6;
  Vec4<double> v(1.0, -2.0, 0.5, 0.3);
  const ReducedDynamics<double> a = ComputeReducedDynamics(m, q, v);
  const ReducedDynamics<double> b = ComputeReducedDynamics(truth, q, v);
  EXPECT_LT((a.mass - b.mass).norm(), 1e-4 * b.mass.norm());
  EXPECT_LT((a.bias - b.bias).norm(), 1e-4 * b.bias.norm());
  // Ceres summaries.
  ASSERT_GE(r.ceres.size(), 2u);
  for (const CeresRunSummary& s : r.ceres) {
    EXPECT_TRUE(s.usable) << s.message;
    EXPECT_EQ(s.termination, "CONVERGENCE");
    EXPECT_FALSE(s.message.empty());
  }
  EXPECT_TRUE(r.affine_regressor);
  EXPECT_LT(r.identifiability.condition_base, 100.0);
  for (const CoordinateFit& f : r.fit) EXPECT_GT(f.r2, 0.999999) << f.name;
}

TEST(Identification, NoisyEstimatesAreWithinThreeStandardDeviations) {
  const ModelParams truth = PerturbedTruth();
  const NoiseLevels noise{1e-3, 0.01, 0.02, 0.1};
  const IdentificationResult r =
      Identify(MakeLog(AddNoise(CleanRows(), noise, 11)), PaperPrior(), {});
  int identified = 0;
  for (const ParameterEstimate& e : r.parameters) {
    if (e.status != EstimateStatus::kIdentified) continue;
    ++identified;
    const double t = TrueValueOf(r, e.index, truth);
    EXPECT_GT(e.std, 0.0) << e.name;
    EXPECT_LE(std::abs(e.estimate - t), 3.0 * e.std)
        << e.name << " = " << e.estimate << " ± " << e.std << ", true " << t;
  }
  EXPECT_EQ(identified, 9);
  EXPECT_NEAR(r.residual_variance_factor, 1.0, 0.3);
  // Correlation matrix: symmetric, unit diagonal.
  for (Eigen::Index i = 0; i < r.correlation.rows(); ++i) {
    EXPECT_NEAR(r.correlation(i, i), 1.0, 1e-12);
    for (Eigen::Index j = 0; j < r.correlation.cols(); ++j) {
      EXPECT_NEAR(r.correlation(i, j), r.correlation(j, i), 1e-12);
      EXPECT_LE(std::abs(r.correlation(i, j)), 1.0 + 1e-12);
    }
  }
}

TEST(Identification, ReportedStandardDeviationsAreHonest) {
  // 20 logs with independent measurement noise: the spread of the estimates matches the
  // average reported standard deviation within a factor of 2.
  const NoiseLevels noise{1e-3, 0.01, 0.02, 0.1};
  constexpr int kRepeats = 20;
  std::vector<std::vector<double>> est, sd;
  std::vector<std::string> names;
  for (int k = 0; k < kRepeats; ++k) {
    const IdentificationResult r =
        Identify(MakeLog(AddNoise(CleanRows(), noise, 100 + k)), PaperPrior(), {});
    std::vector<double> e, s;
    for (int b : r.identified) {
      e.push_back(r.parameters[static_cast<std::size_t>(b)].estimate);
      s.push_back(r.parameters[static_cast<std::size_t>(b)].std);
      if (k == 0) names.push_back(r.parameters[static_cast<std::size_t>(b)].name);
    }
    ASSERT_EQ(e.size(), names.size());
    est.push_back(e);
    sd.push_back(s);
  }
  for (std::size_t j = 0; j < names.size(); ++j) {
    double mean = 0.0, reported = 0.0;
    for (int k = 0; k < kRepeats; ++k) {
      mean += est[static_cast<std::size_t>(k)][j];
      reported += sd[static_cast<std::size_t>(k)][j];
    }
    mean /= kRepeats;
    reported /= kRepeats;
    double var = 0.0;
    for (int k = 0; k < kRepeats; ++k) {
      var += std::pow(est[static_cast<std::size_t>(k)][j] - mean, 2);
    }
    const double spread = std::sqrt(var / (kRepeats - 1));
    EXPECT_GT(spread / reported, 0.5)
        << names[j] << ": spread " << spread << ", reported " << reported;
    EXPECT_LT(spread / reported, 2.0)
        << names[j] << ": spread " << spread << ", reported " << reported;
  }
}

TEST(Identification, OutputErrorRefinesTheEquationErrorEstimate) {
  const ModelParams truth = PerturbedTruth();
  std::vector<LogSample> rows(CleanRows().begin(), CleanRows().begin() + 4001);  // 4 s
  IdentificationOptions o;
  o.method = IdentificationMethod::kOutputError;
  o.differentiator.window = 0.05;
  const IdentificationResult r =
      Identify(MakeLog(AddNoise(rows, {1e-4, 0.005, 0.0, 0.0}, 3)), PaperPrior(), o);
  ASSERT_EQ(r.ceres.size(), 4u);
  EXPECT_NE(r.ceres[2].stage.find("output-error"), std::string::npos);
  for (const CeresRunSummary& s : r.ceres) EXPECT_TRUE(s.usable) << s.stage << ": " << s.message;
  EXPECT_GT(r.output_error_segments, 10u);
  for (const ParameterEstimate& e : r.parameters) {
    if (e.status != EstimateStatus::kIdentified) continue;
    const double t = TrueValueOf(r, e.index, truth);
    EXPECT_LE(std::abs(e.estimate - t), std::max(3.0 * e.std, 1e-3 * std::abs(t)))
        << e.name << " = " << e.estimate << " ± " << e.std << ", true " << t;
  }
  ASSERT_EQ(r.output_fit.size(), 7u);
  for (const CoordinateFit& f : r.output_fit) EXPECT_GT(f.r2, 0.99) << f.name;
}

TEST(Identification, HandlesIrregularTimeSteps) {
  // A custom simulation with steps of 0.7–1.3 ms, torque held over each step.
  const ModelParams truth = PerturbedTruth();
  const ExcitationTrajectory tr = TestTrajectory(6.0);
  const ModelParams nominal;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> jitter(0.7, 1.3);
  PlantState x;
  x.q << 0, 0, 0, tr.channel[kExciteTheta1].center, tr.channel[kExciteTheta2].center;
  std::vector<LogSample> rows;
  double t = 0.0;
  Eigen::Vector2d wheel_error = Eigen::Vector2d::Zero();
  while (t < 6.0) {
    const double h = 1e-3 * jitter(rng);
    const ExcitationReference ref = EvaluateExcitation(tr, nominal, t);
    const Eigen::Vector4d ev = ref.v - x.v;
    const Eigen::Vector4d ep(wheel_error[0], wheel_error[1], ref.theta1 - x.q[3],
                             ref.theta2 - x.q[4]);
    const ReducedDynamics<double> dyn = ComputeReducedDynamics(nominal, x.q, x.v);
    LogSample s;
    s.t = t;
    s.q = x.q;
    s.v = x.v;
    s.tau = dyn.mass * (ref.vdot + 20.0 * ev + 100.0 * ep) + dyn.bias;
    rows.push_back(s);
    Rk4Step(truth, h, s.tau, Eigen::Vector2d::Zero(), &x);
    wheel_error += h * ev.head<2>();
    t += h;
  }
  const IdentificationLog log = MakeLog(rows, false);
  EXPECT_LT(log.min_step, 0.75e-3);
  EXPECT_GT(log.max_step, 1.25e-3);
  const IdentificationResult r = Identify(log, PaperPrior(), {});
  for (const ParameterEstimate& e : r.parameters) {
    if (e.status != EstimateStatus::kIdentified) continue;
    const double tv = TrueValueOf(r, e.index, truth);
    EXPECT_NEAR(e.estimate, tv, 0.01 * std::abs(tv)) << e.name;
  }
}

TEST(Identification, RobustLossResistsOutliers) {
  const ModelParams truth = PerturbedTruth();
  std::vector<LogSample> rows = AddNoise(CleanRows(), {1e-4, 0.005, 0.01, 0.0}, 21);
  // Spikes: every 97th row, +-4 N m on one torque (a logging glitch).
  for (std::size_t k = 50; k < rows.size(); k += 97) rows[k].tau[k % 4] += (k % 2 ? 4.0 : -4.0);
  IdentificationOptions plain, robust;
  robust.loss = ParseLossSpec("huber:1.5");
  const IdentificationResult a = Identify(MakeLog(rows), PaperPrior(), plain);
  const IdentificationResult b = Identify(MakeLog(rows), PaperPrior(), robust);
  double err_plain = 0.0, err_robust = 0.0;
  for (const ParameterEstimate& e : b.parameters) {
    if (e.status != EstimateStatus::kIdentified) continue;
    const double t = TrueValueOf(b, e.index, truth);
    err_robust = std::max(err_robust, std::abs(e.estimate - t) / std::abs(t));
    const ParameterEstimate& ea = Find(a, e.name);
    err_plain = std::max(err_plain, std::abs(ea.estimate - t) / std::abs(t));
  }
  EXPECT_LT(err_robust, err_plain);
  EXPECT_GT(b.num_downweighted, 0u);
  EXPECT_EQ(b.ceres.back().stage.find("huber") != std::string::npos, true);
}

TEST(Identification, IdentifiesGeometryFromTheKinematics) {
  ModelParams truth = PerturbedTruth();
  truth.r = 0.105;
  truth.b = 0.24;
  truth.d = 0.11;
  truth.l2 = 0.37;
  const Scenario s = TestScenario(truth);
  const std::vector<LogSample> rows =
      SimulateExcitation(s, TestTrajectory(5.0), ExcitationLimits{}, 2);
  IdentificationOptions o;
  o.parameters = ParseIdentificationParameterList("default,geometry");
  const IdentificationResult r = Identify(MakeLog(rows), PaperPrior(), o);
  EXPECT_TRUE(r.kinematics);
  EXPECT_FALSE(r.affine_regressor);  // r, b, d, l2 enter nonlinearly: autodiff every iteration
  for (const char* name : {"r", "b", "d", "l2", "m2", "J2"}) {
    const ParameterEstimate& e = Find(r, name);
    ASSERT_EQ(e.status, EstimateStatus::kIdentified) << name << ": " << e.reason;
    const double t = TrueValueOf(r, e.index, truth);
    EXPECT_NEAR(e.estimate, t, 0.01 * t) << name;
  }
  ASSERT_EQ(r.fit.size(), 7u);
}

// ---------------------------------------------------------------------------------------------
// Identifiability.

TEST(Identification, ReportsParametersWithoutEffectAndInseparableCombinations) {
  IdentificationOptions o;
  o.parameters = ParseIdentificationParameterList("masses,l1,J0");
  const IdentificationResult r = Identify(MakeLog(CleanRows()), PaperPrior(), o);
  const ParameterEstimate& l1 = Find(r, "l1");
  EXPECT_EQ(l1.status, EstimateStatus::kNotIdentifiable);
  EXPECT_NE(l1.reason.find("no effect"), std::string::npos) << l1.reason;
  EXPECT_EQ(l1.estimate, l1.prior);
  const ParameterEstimate& m1 = Find(r, "m1");
  EXPECT_EQ(m1.status, EstimateStatus::kNotIdentifiable);
  EXPECT_NE(m1.reason.find("m0"), std::string::npos) << m1.reason;
  EXPECT_TRUE(std::isnan(m1.std));
  EXPECT_TRUE(HasWarningMentioning(r, "m1 is not identifiable"));
  EXPECT_TRUE(HasWarningMentioning(r, "l1 is not identifiable"));
  ASSERT_EQ(r.combinations.size(), 1u);
  const IdentifiedCombination& c = r.combinations[0];
  ASSERT_EQ(c.terms.size(), 2u);
  EXPECT_NEAR(c.terms[1].coefficient, 1.0, 1e-6);
  EXPECT_EQ(c.expression, "m0 + m1");
  EXPECT_FALSE(std::isfinite(r.identifiability.condition_all));
  EXPECT_EQ(r.identifiability.numerical_rank, 3);  // m0 (+ m1), m2, J0; l1 has no column
}

// Realistic sensors: without them, the micro-motions of a "fixed" platform (tracking errors
// under the arm's reaction) would identify everything, correctly, from noise-free data.
const NoiseLevels kSensorNoise{1e-3, 0.01, 0.02, 0.0};

TEST(Identification, PlatformThatNeverMovesLeavesItsParametersUnidentified) {
  const Scenario s = TestScenario(PerturbedTruth(), false);
  const std::vector<LogSample> rows =
      AddNoise(SimulateExcitation(s, TestTrajectory(10.0, {false, false, true, true}),
                                  ExcitationLimits{}, 1),
               kSensorNoise, 4);
  const IdentificationResult r = Identify(MakeLog(rows, false), PaperPrior(), {});
  for (const char* name : {"m0", "m1", "J0", "viscous_l", "viscous_r"}) {
    const ParameterEstimate& e = Find(r, name);
    EXPECT_EQ(e.status, EstimateStatus::kNotIdentifiable) << name << " = " << e.estimate;
    EXPECT_EQ(e.estimate, e.prior) << name;
    EXPECT_TRUE(HasWarningMentioning(r, std::string(name) + " is not identifiable")) << name;
    if (std::string(name) != "m1") {
      EXPECT_TRUE(e.reason.find("measurement noise") != std::string::npos ||
                  e.reason.find("poorly excited") != std::string::npos)
          << name << ": " << e.reason;
    }
  }
  // The platform's small reaction motions are reported, well below the arm's.
  ASSERT_EQ(r.excitation.size(), 4u);
  EXPECT_LT(r.excitation[0].rms_velocity, 0.02 * r.excitation[3].rms_velocity);
  // What is identified is still right.
  const ModelParams truth = PerturbedTruth();
  for (const ParameterEstimate& e : r.parameters) {
    if (e.status != EstimateStatus::kIdentified) continue;
    const double t = TrueValueOf(r, e.index, truth);
    EXPECT_LE(std::abs(e.estimate - t), 3.0 * e.std) << e.name;
  }
  // --strict turns it into an error naming them.
  IdentificationOptions strict;
  strict.strict = true;
  try {
    Identify(MakeLog(rows, false), PaperPrior(), strict);
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("J0"), std::string::npos) << e.what();
  }
}

TEST(Identification, ArmThatNeverMovesLeavesItsFrictionUnidentified) {
  // Joints held stiffly (a 40 rad/s tracking loop) while the platform drives and turns.
  const Scenario s = TestScenario(PerturbedTruth(), false);
  const std::vector<LogSample> rows =
      AddNoise(SimulateExcitation(s, TestTrajectory(10.0, {true, true, false, false}),
                                  ExcitationLimits{}, 1, nullptr, 40.0),
               kSensorNoise, 5);
  const IdentificationResult r = Identify(MakeLog(rows, false), PaperPrior(), {});
  for (const char* name : {"viscous_1", "viscous_2"}) {
    EXPECT_EQ(Find(r, name).status, EstimateStatus::kNotIdentifiable) << name;
  }
  EXPECT_TRUE(HasWarningMentioning(r, "turret rate"));
  EXPECT_TRUE(HasWarningMentioning(r, "pitch rate"));
  const ModelParams truth = PerturbedTruth();
  for (const ParameterEstimate& e : r.parameters) {
    if (e.status != EstimateStatus::kIdentified) continue;
    const double t = TrueValueOf(r, e.index, truth);
    EXPECT_LE(std::abs(e.estimate - t), 3.0 * e.std) << e.name;
  }
}

// ---------------------------------------------------------------------------------------------
// Excitation design.

TEST(ExcitationDesign, LowersTheConditionNumberWithinTheLimits) {
  ExcitationDesignOptions o;
  o.period = 5.0;
  o.harmonics = 3;
  o.duration = 10.0;
  o.budget = 400;
  o.starts = 1;
  o.points = 100;
  const ExcitationLimits limits;
  const ExcitationDesign d = DesignExcitation(ModelParams{}, limits, o);
  EXPECT_LT(d.condition_number, d.initial_condition_number);
  EXPECT_LT(d.condition_number, 10.0);
  EXPECT_LT(d.max_violation, 0.02);
  ASSERT_EQ(d.inseparable_parameters.size(), 1u);
  EXPECT_EQ(d.inseparable_parameters[0], "m1");
  // The reference starts and ends at rest.
  const ExcitationReference r0 = EvaluateExcitation(d.trajectory, ModelParams{}, 0.0);
  const ExcitationReference r1 = EvaluateExcitation(d.trajectory, ModelParams{}, 10.0);
  EXPECT_LT(r0.v.norm() + r0.vdot.norm(), 1e-12);
  EXPECT_LT(r1.v.norm() + r1.vdot.norm(), 1e-12);
  // Tracked in simulation within the controller's torque limits.
  ExcitationRunStats stats;
  const std::vector<LogSample> rows =
      SimulateExcitation(TestScenario(ModelParams{}), d.trajectory, limits, 1, &stats);
  EXPECT_EQ(rows.size(), 10001u);
  for (int i = 0; i < 4; ++i)
    EXPECT_LE(stats.peak_torque[i], 1.5 * limits.max_torque[static_cast<std::size_t>(i)] + 1e-9);
}

}  // namespace
}  // namespace adrc
