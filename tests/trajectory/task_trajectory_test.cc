// Desired trajectories (src/trajectory/task_trajectory.h): the analytic Ẋ_d, Ẍ_d of both forms
// against central differences of X_d; the sampled natural spline interpolates its knots, is C²
// across them with zero second derivative at both ends, and holds the end values (zero
// velocity and acceleration) outside [t_0, t_N]; Prepare() names bad tables. The smooth start
// (smooth_start = T): the warped reference starts at rest (no velocity step), is continuous in
// X, Ẋ, Ẍ where the blend ends, runs T/2 behind the unwarped one after it, and its Ẋ, Ẍ are the
// derivatives of its X; the warp is monotone with its rate in [0, 1]; T = 0 is the unwarped
// reference.
#include "src/trajectory/task_trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace adrc {
namespace {

// Central differences of X_d and Ẋ_d at t (step h), compared with Ẋ_d and Ẍ_d.
void ExpectDerivativesMatchDifferences(const TaskTrajectory& tr, double t, double h,
                                       double tolerance) {
  const TaskSample s = tr.Evaluate(t), ahead = tr.Evaluate(t + h), behind = tr.Evaluate(t - h);
  EXPECT_LT(((ahead.position - behind.position) / (2 * h) - s.velocity).norm(), tolerance) << t;
  EXPECT_LT(((ahead.velocity - behind.velocity) / (2 * h) - s.acceleration).norm(), tolerance) << t;
}

SampledTrajectory Knots() {
  SampledTrajectory s;
  s.time = {0.0, 0.5, 1.5, 2.0, 3.5};
  s.position = {Eigen::Vector4d(0.0, 0.0, 0.0, 0.0), Eigen::Vector4d(0.3, 0.1, 0.2, -0.1),
                Eigen::Vector4d(0.8, -0.2, 0.7, 0.0), Eigen::Vector4d(1.0, 0.3, 0.9, 0.2),
                Eigen::Vector4d(2.0, 0.0, 1.8, -0.3)};
  return s;
}

TaskTrajectory SampledForm() {
  TaskTrajectory tr;
  tr.kind = TaskTrajectory::Kind::kSampled;
  tr.sampled = Knots();
  EXPECT_EQ(tr.sampled.Prepare(), "");
  return tr;
}

TEST(TaskTrajectory, LinearPlusSineDerivativesMatchFiniteDifferences) {
  TaskTrajectory tr = PaperTrajectory();
  tr.sine[3] = {0.1, -0.2, 0.4, 1.3, 0.7};  // every term at once
  for (double t : {0.0, 0.37, 2.0, 11.1, 59.0})
    ExpectDerivativesMatchDifferences(tr, t, 1e-5, 1e-8);
  // The paper's eq. (15) itself.
  const TaskSample s = PaperTrajectory().Evaluate(2.0);
  EXPECT_EQ(s.position, Eigen::Vector4d(1.0, 0.3 * std::sin(0.4), 1.0, 0.0));
  EXPECT_EQ(s.velocity, Eigen::Vector4d(0.5, 0.3 * 0.2 * std::cos(0.4), 0.5, 0.0));
}

TEST(TaskTrajectory, SampledSplineInterpolatesTheKnotsAndItsDerivativesAreConsistent) {
  const TaskTrajectory tr = SampledForm();
  for (std::size_t k = 0; k < tr.sampled.time.size(); ++k) {
    EXPECT_LT((tr.Evaluate(tr.sampled.time[k]).position - tr.sampled.position[k]).norm(), 1e-15);
  }
  for (double t : {0.1, 0.49, 0.8, 1.7, 2.9, 3.4})
    ExpectDerivativesMatchDifferences(tr, t, 1e-6, 1e-7);
}

TEST(TaskTrajectory, SampledSplineIsC2AtInteriorKnotsAndNaturalAtTheEnds) {
  const TaskTrajectory tr = SampledForm();
  const std::vector<double>& T = tr.sampled.time;
  const double eps = 1e-9;
  for (std::size_t k = 1; k + 1 < T.size(); ++k) {
    const TaskSample left = tr.Evaluate(T[k] - eps), right = tr.Evaluate(T[k] + eps);
    EXPECT_LT((left.position - right.position).norm(), 1e-8) << "knot " << k;
    EXPECT_LT((left.velocity - right.velocity).norm(), 1e-7) << "knot " << k;
    EXPECT_LT((left.acceleration - right.acceleration).norm(), 1e-6) << "knot " << k;
    // A real kink-free join, not a flat one: the spline bends at these knots.
    EXPECT_GT(left.acceleration.norm(), 1e-2) << "knot " << k;
  }
  EXPECT_LT(tr.Evaluate(T.front() + eps).acceleration.norm(), 1e-6);
  EXPECT_LT(tr.Evaluate(T.back() - eps).acceleration.norm(), 1e-6);
}

TEST(TaskTrajectory, SampledSplineHoldsItsEndValuesOutsideTheKnots) {
  const TaskTrajectory tr = SampledForm();
  for (double t : {-5.0, -1e-12, 0.0}) {
    const TaskSample s = tr.Evaluate(t);
    EXPECT_EQ(s.position, tr.sampled.position.front());
    EXPECT_EQ(s.velocity, Eigen::Vector4d::Zero());
    EXPECT_EQ(s.acceleration, Eigen::Vector4d::Zero());
  }
  for (double t : {3.5, 3.5 + 1e-12, 100.0}) {
    const TaskSample s = tr.Evaluate(t);
    EXPECT_EQ(s.position, tr.sampled.position.back());
    EXPECT_EQ(s.velocity, Eigen::Vector4d::Zero());
    EXPECT_EQ(s.acceleration, Eigen::Vector4d::Zero());
  }
}

TEST(TaskTrajectory, TwoKnotsGiveTheStraightLine) {
  TaskTrajectory tr;
  tr.kind = TaskTrajectory::Kind::kSampled;
  tr.sampled.time = {1.0, 3.0};
  tr.sampled.position = {Eigen::Vector4d(0, 0, 0, 0), Eigen::Vector4d(2, -1, 1, 0.5)};
  ASSERT_EQ(tr.sampled.Prepare(), "");
  const TaskSample s = tr.Evaluate(1.5);
  EXPECT_LT((s.position - Eigen::Vector4d(0.5, -0.25, 0.25, 0.125)).norm(), 1e-15);
  EXPECT_LT((s.velocity - Eigen::Vector4d(1, -0.5, 0.5, 0.25)).norm(), 1e-15);
  EXPECT_EQ(s.acceleration, Eigen::Vector4d::Zero());
}

TEST(TaskTrajectory, PrepareNamesTheBadRow) {
  SampledTrajectory s = Knots();
  s.time[3] = s.time[2];
  EXPECT_NE(s.Prepare().find("row 4: time 1.5 is not greater than the previous 1.5"),
            std::string::npos);
  s = Knots();
  s.position[1][2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(s.Prepare(), "row 2: non-finite value");
  s = Knots();
  s.time.resize(1);
  s.position.resize(1);
  EXPECT_EQ(s.Prepare(), "a sampled trajectory needs at least 2 rows, got 1");
  s = Knots();
  s.position.pop_back();
  EXPECT_EQ(s.Prepare(), "time and position have different lengths");
}

// ---- smooth start ----

// The paper's eq. (15) plus a term on every channel, with a smooth start of T.
TaskTrajectory Smooth(double T) {
  TaskTrajectory tr = PaperTrajectory();
  tr.sine[3] = {0.1, -0.2, 0.4, 1.3, 0.7};
  tr.smooth_start = T;
  return tr;
}

TEST(SmoothStart, StartsAtRestWithoutAVelocityStep) {
  const TaskTrajectory tr = Smooth(2.0);
  const TaskSample s0 = tr.Evaluate(0.0);
  EXPECT_EQ(s0.position, tr.EvaluateUnwarped(0.0).position);
  EXPECT_EQ(s0.velocity, Eigen::Vector4d::Zero());
  EXPECT_EQ(s0.acceleration, Eigen::Vector4d::Zero());
  // The unwarped reference asks for 0.5 m/s at once; the warped one only ~ (t/T)³ of it.
  EXPECT_EQ(tr.EvaluateUnwarped(0.0).velocity[0], 0.5);
  const TaskSample early = tr.Evaluate(0.02);  // τ = 0.01
  EXPECT_LT(early.velocity.norm(), 1e-5);
  EXPECT_LT(early.acceleration.norm(), 1e-2);
}

TEST(SmoothStart, IsContinuousInPositionVelocityAndAccelerationWhereTheBlendEnds) {
  for (double T : {0.5, 2.0, 7.0}) {
    const TaskTrajectory tr = Smooth(T);
    const double eps = 1e-9;
    const TaskSample left = tr.Evaluate(T - eps), at = tr.Evaluate(T), right = tr.Evaluate(T + eps);
    EXPECT_LT((left.position - right.position).norm(), 1e-8) << T;
    EXPECT_LT((left.velocity - right.velocity).norm(), 1e-8) << T;
    EXPECT_LT((left.acceleration - right.acceleration).norm(), 1e-7) << T;
    // At T the warp has caught up with the unwarped rate: Ẋ^s(T) = X'(T/2).
    EXPECT_LT((at.velocity - tr.EvaluateUnwarped(T / 2).velocity).norm(), 1e-15) << T;
  }
}

TEST(SmoothStart, DerivativesMatchFiniteDifferencesInAndAfterTheBlend) {
  const TaskTrajectory tr = Smooth(2.0);
  for (double t : {0.01, 0.3, 1.0, 1.7, 1.99, 2.01, 5.0, 40.0})
    ExpectDerivativesMatchDifferences(tr, t, 1e-5, 1e-8);
}

TEST(SmoothStart, LagsByHalfTheBlendAfterIt) {
  TaskTrajectory line;  // linear: X_d(t) = offset + slope t
  for (std::size_t i = 0; i < 4; ++i) {
    line.sine[i].offset = 0.1 * static_cast<double>(i);
    line.sine[i].slope = 0.5 - 0.2 * static_cast<double>(i);
  }
  line.smooth_start = 3.0;
  for (double t : {3.0, 3.1, 10.0, 59.999}) {
    const TaskSample warped = line.Evaluate(t), late = line.EvaluateUnwarped(t - 1.5);
    EXPECT_LT((warped.position - late.position).norm(), 1e-14) << t;
    EXPECT_LT((warped.velocity - late.velocity).norm(), 1e-15) << t;
    EXPECT_EQ(warped.acceleration, Eigen::Vector4d::Zero()) << t;
  }
  // During the blend the warped line is behind the unwarped one and never faster.
  for (int k = 1; k < 60; ++k) {
    const double t = 0.05 * k;
    const TaskSample warped = line.Evaluate(t), unwarped = line.EvaluateUnwarped(t);
    EXPECT_LT(warped.position[0], unwarped.position[0]) << t;
    EXPECT_LE(warped.velocity[0], unwarped.velocity[0] * (1.0 + 1e-15)) << t;
  }
}

TEST(SmoothStart, WarpIsMonotoneWithItsRateInZeroOne) {
  const double T = 1.5;
  double previous = SmoothStartWarp(0.0, T).s;
  for (int k = 1; k <= 200; ++k) {
    const double t = 0.01 * k;
    const TimeWarp w = SmoothStartWarp(t, T);
    EXPECT_GE(w.s, previous) << t;
    EXPECT_GE(w.rate, 0.0) << t;
    EXPECT_LE(w.rate, 1.0 + 1e-15) << t;
    EXPECT_GE(w.acceleration, 0.0) << t;
    // Peak of s̈ = 30 τ²(1 − τ)² / T at τ = 1/2: 1.875 / T.
    EXPECT_LE(w.acceleration, 1.875 / T + 1e-12) << t;
    previous = w.s;
  }
  EXPECT_EQ(SmoothStartWarp(T, T).s, T / 2);
  EXPECT_EQ(SmoothStartWarp(-1.0, T).rate, 0.0);
}

TEST(SmoothStart, ZeroIsTheUnwarpedReference) {
  const TaskTrajectory tr = Smooth(0.0);
  for (double t : {0.0, 0.37, 2.0, 59.0}) {
    const TaskSample a = tr.Evaluate(t), b = tr.EvaluateUnwarped(t);
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.velocity, b.velocity);
    EXPECT_EQ(a.acceleration, b.acceleration);
  }
}

TEST(SmoothStart, WarpsASampledTrajectoryToo) {
  TaskTrajectory tr;
  tr.kind = TaskTrajectory::Kind::kSampled;
  tr.sampled.time = {0.0, 1.0, 2.5, 4.0};
  tr.sampled.position = {Eigen::Vector4d(0, 0, 0, 0), Eigen::Vector4d(0.5, 0.1, 0.5, 0.0),
                         Eigen::Vector4d(1.2, 0.0, 1.1, 0.1), Eigen::Vector4d(2.0, -0.1, 2.0, 0.0)};
  ASSERT_EQ(tr.sampled.Prepare(), "");
  tr.smooth_start = 1.0;
  EXPECT_EQ(tr.Evaluate(0.0).velocity, Eigen::Vector4d::Zero());
  for (double t : {0.2, 0.8, 1.3, 3.0}) ExpectDerivativesMatchDifferences(tr, t, 1e-6, 1e-6);
}

}  // namespace
}  // namespace adrc
