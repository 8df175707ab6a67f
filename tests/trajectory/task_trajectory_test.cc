// Desired trajectories (src/trajectory/task_trajectory.h): the analytic Ẋ_d, Ẍ_d of both forms
// against central differences of X_d; the sampled natural spline interpolates its knots, is C²
// across them with zero second derivative at both ends, and holds the end values (zero
// velocity and acceleration) outside [t_0, t_N]; Prepare() names bad tables.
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

}  // namespace
}  // namespace adrc
