// Properties of the mobile manipulator model: inertia SPD, constraint satisfied, Jacobians
// against finite differences, energy conserved (and power balance with torque), Jet == double.
#include "src/model/mobile_manipulator.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "src/sim/closed_loop_simulator.h"

namespace adrc {
namespace {

Vec5<double> RandomQ(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  Vec5<double> q;
  for (int i = 0; i < 5; ++i) q[i] = u(rng);
  return q;
}

Eigen::Vector4d RandomV(std::mt19937_64& rng, double scale = 2.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng));
}

TEST(MobileManipulatorModel, InertiaIsSymmetricPositiveDefinite) {
  std::mt19937_64 rng(1);
  const ModelParams p;
  for (int trial = 0; trial < 1000; ++trial) {
    const Vec5<double> q = RandomQ(rng);
    const Mat5<double> M = InertiaMatrix(p, q);
    EXPECT_NEAR((M - M.transpose()).norm(), 0.0, 1e-15);
    Eigen::SelfAdjointEigenSolver<Mat5<double>> eig(M);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 1e-3) << "q = " << q.transpose();
    const Mat4<double> Mr =
        ComputeReducedDynamicsReference(p, q, Eigen::Vector4d::Zero().eval()).mass;
    Eigen::SelfAdjointEigenSolver<Mat4<double>> eig_r(Mr);
    EXPECT_GT(eig_r.eigenvalues().minCoeff(), 0.0);
  }
}

TEST(MobileManipulatorModel, VelocityMapSpansTheConstraintNullSpace) {
  std::mt19937_64 rng(2);
  const ModelParams p;
  for (int trial = 0; trial < 200; ++trial) {
    const Vec5<double> q = RandomQ(rng);
    EXPECT_LT((ConstraintMatrix(p, q) * VelocityMap(p, q)).norm(), 1e-15);
    Eigen::JacobiSVD<Mat54<double>> svd(VelocityMap(p, q));
    EXPECT_GT(svd.singularValues().minCoeff(), 1e-3);  // rank 4
  }
}

TEST(MobileManipulatorModel, TaskJacobianMatchesFiniteDifferences) {
  std::mt19937_64 rng(3);
  const ModelParams p;
  const double eps = 1e-6;
  for (int trial = 0; trial < 100; ++trial) {
    const Vec5<double> q = RandomQ(rng);
    const Eigen::Vector4d v = RandomV(rng);
    const Vec5<double> qd = VelocityMap(p, q) * v;
    const Eigen::Vector4d fd =
        (TaskPosition(p, (q + eps * qd).eval()) - TaskPosition(p, (q - eps * qd).eval())) /
        (2 * eps);
    EXPECT_LT((TaskJacobian(p, q) * v - fd).norm(), 1e-8);
    // J̇ v = d/dt (J(q(t)) v) at fixed v.
    const Eigen::Vector4d fd_rate =
        (TaskJacobian(p, (q + eps * qd).eval()) - TaskJacobian(p, (q - eps * qd).eval())) * v /
        (2 * eps);
    EXPECT_LT((TaskJacobianRateTimesV(p, q, v) - fd_rate).norm(), 1e-7);
    // Ṡ v likewise.
    const Vec5<double> fd_s =
        (VelocityMap(p, (q + eps * qd).eval()) - VelocityMap(p, (q - eps * qd).eval())) * v /
        (2 * eps);
    EXPECT_LT((VelocityMapRateTimesV(p, q, v) - fd_s).norm(), 1e-7);
  }
}

TEST(MobileManipulatorModel, JacobianDeterminantVanishesOnlyAtArmSingularities) {
  std::mt19937_64 rng(4);
  const ModelParams p;
  for (int trial = 0; trial < 100; ++trial) {
    const Vec5<double> q = RandomQ(rng);
    const double expected =
        p.r * p.r * p.d / (2 * p.b) * p.l2 * p.l2 * std::abs(std::sin(q[4]) * std::cos(q[4]));
    EXPECT_NEAR(std::abs(TaskJacobian(p, q).determinant()), expected, 1e-12);
  }
}

TEST(MobileManipulatorModel, CoriolisMatchesLagrangeFromFiniteDifferences) {
  // c = Ṁ q̇ − ½ ∂/∂q (q̇ᵀ M q̇), computed by central differences of M.
  std::mt19937_64 rng(5);
  const ModelParams p;
  const double eps = 1e-6;
  for (int trial = 0; trial < 100; ++trial) {
    const Vec5<double> q = RandomQ(rng);
    Vec5<double> qd;
    for (int i = 0; i < 5; ++i) qd[i] = RandomV(rng)[0];
    const Mat5<double> Mdot =
        (InertiaMatrix(p, (q + eps * qd).eval()) - InertiaMatrix(p, (q - eps * qd).eval())) /
        (2 * eps);
    Vec5<double> grad;
    for (int k = 0; k < 5; ++k) {
      Vec5<double> dq = Vec5<double>::Zero();
      dq[k] = eps;
      grad[k] = 0.5 *
                (qd.dot(InertiaMatrix(p, (q + dq).eval()) * qd) -
                 qd.dot(InertiaMatrix(p, (q - dq).eval()) * qd)) /
                (2 * eps);
    }
    EXPECT_LT((CoriolisVector(p, q, qd) - (Mdot * qd - grad)).norm(), 1e-7);
  }
}

// Total energy along an unforced, frictionless run (RK4, 0.1 ms, 5 s).
TEST(MobileManipulatorModel, EnergyIsConservedWithoutTorqueFrictionOrDisturbance) {
  const ModelParams p;
  std::mt19937_64 rng(6);
  for (int trial = 0; trial < 3; ++trial) {
    PlantState x;
    x.q = RandomQ(rng);
    x.v = RandomV(rng, 3.0);
    const double e0 = KineticEnergy(p, x.q, x.v) + PotentialEnergy(p, x.q);
    double max_constraint = 0;
    for (int k = 0; k < 50000; ++k) {
      Rk4Step(p, 1e-4, Eigen::Vector4d::Zero(), Eigen::Vector2d::Zero(), &x);
      if (k % 1000 == 0) {
        // A(q) q̇ = 0 along the run.
        max_constraint = std::max(
            max_constraint, std::abs((ConstraintMatrix(p, x.q) * VelocityMap(p, x.q) * x.v)(0)));
      }
    }
    const double e1 = KineticEnergy(p, x.q, x.v) + PotentialEnergy(p, x.q);
    EXPECT_NEAR(e1, e0, 1e-8 * std::max(1.0, std::abs(e0))) << "trial " << trial;
    EXPECT_LT(max_constraint, 1e-14);
  }
}

// With a constant torque the energy changes by the work ∫ τᵀ v dt (constraint forces do none).
TEST(MobileManipulatorModel, PowerBalanceWithTorqueAndForce) {
  ModelParams p;
  PlantState x;
  x.q << 0.3, -0.2, 0.4, 0.7, 0.5;
  x.v << 1.0, -0.5, 0.3, -0.2;
  const Eigen::Vector4d tau(0.8, -0.4, 0.2, 1.5);
  const Eigen::Vector2d force(2.0, -3.0);
  const double h = 1e-4;
  const double e0 = KineticEnergy(p, x.q, x.v) + PotentialEnergy(p, x.q);
  double work = 0.0;
  for (int k = 0; k < 20000; ++k) {
    // Power at the step's ends, trapezoid (accurate to O(h²)).
    const Eigen::Vector4d gen0 = tau + EndEffectorForceToJointTorque(TaskJacobian(p, x.q), force);
    const double p0 = gen0.dot(x.v);
    Rk4Step(p, h, tau, force, &x);
    const Eigen::Vector4d gen1 = tau + EndEffectorForceToJointTorque(TaskJacobian(p, x.q), force);
    work += 0.5 * h * (p0 + gen1.dot(x.v));
  }
  const double e1 = KineticEnergy(p, x.q, x.v) + PotentialEnergy(p, x.q);
  EXPECT_NEAR(e1 - e0, work, 1e-5 * std::max(1.0, std::abs(work)));
}

TEST(MobileManipulatorModel, JetModelAgreesWithDoubleAndFiniteDifferences) {
  using Jet = ceres::Jet<double, 1>;
  std::mt19937_64 rng(7);
  const ModelParams p;
  for (int trial = 0; trial < 20; ++trial) {
    const Vec5<double> q = RandomQ(rng);
    const Eigen::Vector4d v = RandomV(rng);
    // Differentiate h(q, v; m2) with respect to m2 by the Jet.
    ModelParameters<Jet> pj = p.Cast<Jet>();
    pj.m2 = Jet(p.m2, 0);
    const Vec5<Jet> qj = q.cast<Jet>();
    const Vec4<Jet> vj = v.cast<Jet>();
    const ReducedDynamics<Jet> dj = ComputeReducedDynamics(pj, qj, vj);
    const ReducedDynamics<double> dd = ComputeReducedDynamics(p, q, v);
    ModelParams pp = p, pm = p;
    const double eps = 1e-6;
    pp.m2 += eps;
    pm.m2 -= eps;
    const Eigen::Vector4d fd =
        (ComputeReducedDynamics(pp, q, v).bias - ComputeReducedDynamics(pm, q, v).bias) / (2 * eps);
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(dj.bias[i].a, dd.bias[i], 1e-13 * (1.0 + std::abs(dd.bias[i])));
      EXPECT_NEAR(dj.bias[i].v[0], fd[i], 1e-6);
      for (int j = 0; j < 4; ++j) EXPECT_NEAR(dj.mass(i, j).a, dd.mass(i, j), 1e-14);
    }
  }
}

}  // namespace
}  // namespace adrc

namespace adrc {
namespace {

TEST(MobileManipulatorModel, FastBodyFrameDynamicsEqualsTheReferenceDefinition) {
  std::mt19937_64 rng(8);
  ModelParams p;
  p.viscous = {0.1, 0.2, 0.3, 0.4};
  for (int trial = 0; trial < 500; ++trial) {
    const Vec5<double> q = RandomQ(rng);
    const Eigen::Vector4d v = RandomV(rng);
    const Vec2<double> force(1.5, -2.5);
    Vec4<double> force_torque;
    const ReducedDynamics<double> fast = ComputeReducedDynamics(p, q, v, &force, &force_torque);
    const ReducedDynamics<double> ref = ComputeReducedDynamicsReference(p, q, v);
    EXPECT_LT((fast.mass - ref.mass).norm(), 1e-12);
    EXPECT_LT((fast.bias - ref.bias).norm(), 1e-12 * (1.0 + ref.bias.norm()));
    EXPECT_LT((force_torque - EndEffectorForceToJointTorque(TaskJacobian(p, q), force)).norm(),
              1e-12);
    const TaskKinematics<double> kin = ComputeTaskKinematics(p, q, v);
    EXPECT_LT((kin.position - TaskPosition(p, q)).norm(), 1e-14);
  }
}

// J and J̇ v of ComputeTaskKinematics against their definitions, differentiated exactly by
// Jets: J = ∂X/∂q · S(q) with X from TaskPosition, and J̇ v = ∂(J(q) v)/∂q · S(q) v.
TEST(MobileManipulatorModel, TaskKinematicsEqualsTheDerivativesOfTheTaskPosition) {
  using Jet = ceres::Jet<double, 5>;
  std::mt19937_64 rng(9);
  const ModelParams p;
  const ModelParameters<Jet> pj = p.Cast<Jet>();
  for (int trial = 0; trial < 200; ++trial) {
    const Vec5<double> q = RandomQ(rng);
    const Eigen::Vector4d v = RandomV(rng);
    Vec5<Jet> qj;
    for (int i = 0; i < 5; ++i) qj[i] = Jet(q[i], i);
    const Vec4<Jet> x = TaskPosition(pj, qj);
    const Vec4<Jet> jv =
        ComputeTaskKinematics(pj, qj, v.cast<Jet>().eval()).jacobian * v.cast<Jet>();
    Eigen::Matrix<double, 4, 5> dx_dq, djv_dq;
    for (int r = 0; r < 4; ++r) {
      dx_dq.row(r) = x[r].v.transpose();
      djv_dq.row(r) = jv[r].v.transpose();
    }
    const Mat54<double> S = VelocityMap(p, q);
    const TaskKinematics<double> kin = ComputeTaskKinematics(p, q, v);
    EXPECT_LT((kin.jacobian - dx_dq * S).norm(), 1e-14);
    EXPECT_LT((kin.jacobian_rate_times_v - djv_dq * (S * v)).norm(),
              1e-12 * (1.0 + v.squaredNorm()));
    EXPECT_EQ(TaskJacobian(p, q), kin.jacobian);
    EXPECT_EQ(TaskJacobianRateTimesV(p, q, v), kin.jacobian_rate_times_v);
  }
}

}  // namespace
}  // namespace adrc
