#include "src/control/feedback_linearization.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <cmath>
#include <cstring>
#include <random>

namespace adrc {
namespace {

bool SameBits(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 4) == 0;
}

// The damped inverse (adrc_runtime::DampedTaskAcceleration, shared with the runtime) has the
// bits of the Eigen 3.4 expression it replaced, Jᵀ (J Jᵀ + λ² I).llt().solve(b), on random,
// nearly singular and manipulator Jacobians of mixed magnitudes.
TEST(DampedTaskAcceleration, HasTheBitsOfEigensLltOnDouble) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-8, 8);
  std::uniform_real_distribution<double> angle(-3.2, 3.2);
  const ModelParams p;
  int checked = 0;
  for (int trial = 0; trial < 6000; ++trial) {
    Eigen::Matrix4d J;
    if (trial % 2 == 0) {
      for (int i = 0; i < 16; ++i) J(i) = std::ldexp(mantissa(rng), exponent(rng));
      if (trial % 4 == 2) J.col(3) = J.col(2) * 0.5 + 1e-6 * J.col(3);  // nearly singular
    } else {
      Vec5<double> q;
      q << angle(rng), angle(rng), angle(rng), angle(rng), 1e-3 * angle(rng);  // θ2 ≈ 0
      J = TaskJacobian(p, q);
    }
    Eigen::Vector4d b;
    for (int i = 0; i < 4; ++i) b[i] = std::ldexp(mantissa(rng), exponent(rng));
    const double threshold = 0.01 * (1.0 + trial % 7);
    const double max_damping = 0.01 * (1.0 + trial % 5);
    const double sigma_min = threshold * (trial % 11) / 11.0;
    const double ratio = sigma_min / threshold;
    const double damping2 = max_damping * max_damping * (1.0 - ratio * ratio);
    Eigen::Matrix4d JJt = J * J.transpose();
    JJt.diagonal().array() += damping2;
    Eigen::Vector4d expected;
    expected.noalias() = J.transpose() * JJt.llt().solve(b);
    EXPECT_TRUE(SameBits(DampedTaskAcceleration(J, b, sigma_min, threshold, max_damping), expected))
        << "trial " << trial;
    ++checked;
  }
  EXPECT_EQ(checked, 6000);
}

TEST(SmallestSingularValue, MatchesSvdOnRandomAndNearSingularMatrices) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    Eigen::Matrix4d A;
    for (int i = 0; i < 16; ++i) A(i) = n(rng);
    if (trial % 3 == 1) A.col(3) = A.col(2) * 0.5 + 1e-4 * A.col(3);  // nearly singular
    if (trial % 3 == 2) A.col(3) = A.col(2);                          // exactly singular
    Eigen::JacobiSVD<Eigen::Matrix4d> svd(A);
    const double expected = svd.singularValues()(3);
    EXPECT_NEAR(SmallestSingularValue(A), expected, 1e-9 * svd.singularValues()(0) + 1e-7)
        << "trial " << trial;
  }
}

TEST(SmallestSingularValue, MatchesSvdOnTheManipulatorJacobian) {
  const ModelParams p;
  for (double t2 = 0.0; t2 <= 3.2; t2 += 0.01) {
    Vec5<double> q;
    q << 0.1, 0.2, 0.3, 1.2, t2;
    const Eigen::Matrix4d J = TaskJacobian(p, q);
    Eigen::JacobiSVD<Eigen::Matrix4d> svd(J);
    EXPECT_NEAR(SmallestSingularValue(J), svd.singularValues()(3), 1e-9) << "theta2 " << t2;
  }
}

TEST(FeedbackLinearization, ProducesTheCommandedTaskAccelerationAwayFromSingularities) {
  const ModelParams p;
  FeedbackLinearization fl(p, FeedbackLinearizationOptions{});
  Vec5<double> q;
  q << 0.0, 0.0, 0.2, 0.9, 0.6;
  const Eigen::Vector4d v(0.5, 0.7, -0.3, 0.2);
  LinearizationPoint pt;
  fl.Prepare(q, v, &pt);
  const Eigen::Vector4d u(0.3, -0.2, 0.1, 0.05);
  const LinearizationResult r = fl.Torque(pt, u);
  // Forward dynamics of the same model with that torque gives Ẍ = J v̇ + J̇ v = u.
  const Eigen::Vector4d vdot = pt.dynamics.mass.llt().solve(r.torque - pt.dynamics.bias);
  EXPECT_LT((pt.jacobian * vdot + pt.jacobian_rate_times_v - u).norm(), 1e-10);
  EXPECT_LT((r.u_applied - u).norm(), 1e-10);
  EXPECT_FALSE(r.saturated);
}

TEST(FeedbackLinearization, StaysFiniteAtTheSingularityAndReportsAppliedAcceleration) {
  const ModelParams p;
  FeedbackLinearization fl(p, FeedbackLinearizationOptions{});
  Vec5<double> q;
  q << 0.0, 0.0, 0.0, 1.5707963267948966, 1.5707963267948966;  // arm vertical: det J = 0
  LinearizationPoint pt;
  fl.Prepare(q, Eigen::Vector4d::Zero(), &pt);
  EXPECT_LT(pt.sigma_min, 1e-12);
  const LinearizationResult r = fl.Torque(pt, Eigen::Vector4d(0.2, 0.1, 0.5, 0.0));
  EXPECT_TRUE(r.torque.allFinite());
  EXPECT_TRUE(r.u_applied.allFinite());
}

TEST(FeedbackLinearization, ClipsTorqueAndTheObserverSeesTheClippedAcceleration) {
  const ModelParams p;
  FeedbackLinearizationOptions opt;
  opt.torque_limit = {1.0, 1.0, 1.0, 1.0};
  FeedbackLinearization fl(p, opt);
  Vec5<double> q;
  q << 0.0, 0.0, 0.0, 0.5, 0.7;
  LinearizationPoint pt;
  fl.Prepare(q, Eigen::Vector4d::Zero(), &pt);
  const LinearizationResult r = fl.Torque(pt, Eigen::Vector4d(10.0, 0.0, 10.0, 0.0));
  EXPECT_TRUE(r.saturated);
  EXPECT_LE(r.torque.cwiseAbs().maxCoeff(), 1.0);
  const Eigen::Vector4d vdot = pt.dynamics.mass.llt().solve(r.torque - pt.dynamics.bias);
  EXPECT_LT((pt.jacobian * vdot + pt.jacobian_rate_times_v - r.u_applied).norm(), 1e-10);
}

}  // namespace
}  // namespace adrc
