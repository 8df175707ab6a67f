#include "src/control/feedback_linearization.h"

#include <algorithm>
#include <cmath>

#include "src/model/instruction_set.h"
#include "src/model/small_linear_solve.h"

namespace adrc {

double SmallestSingularValue(const Eigen::Matrix4d& J) { return SmallestSingularValueOf(J); }

Eigen::Vector4d SolveTaskJacobian(const Eigen::Matrix4d& J, const Eigen::Vector4d& b) {
  // J = [Pa A; P 0] (rows x_a, y_a, x_c, y_c; columns wheels, joints): the platform point C
  // depends on the wheels only, so J x = b splits into two 2×2 solves (Cramer's rule).
  const double det_p = J(2, 0) * J(3, 1) - J(2, 1) * J(3, 0);
  const double w0 = (b[2] * J(3, 1) - J(2, 1) * b[3]) / det_p;
  const double w1 = (J(2, 0) * b[3] - b[2] * J(3, 0)) / det_p;
  const double r0 = b[0] - J(0, 0) * w0 - J(0, 1) * w1;
  const double r1 = b[1] - J(1, 0) * w0 - J(1, 1) * w1;
  const double det_a = J(0, 2) * J(1, 3) - J(0, 3) * J(1, 2);
  return Eigen::Vector4d(w0, w1, (r0 * J(1, 3) - J(0, 3) * r1) / det_a,
                         (J(0, 2) * r1 - r0 * J(1, 2)) / det_a);
}

// The kinematics, the dynamics and σ_min inlined into one body compiled for this CPU's
// instruction set (the same operations in the same order, so the same bits).
void FeedbackLinearization::Prepare(const Vec5<double>& q, const Eigen::Vector4d& v,
                                    LinearizationPoint* point) const {
  RunForInstructionSet(ThisCpuInstructionSet(),
                       [&] { PrepareLinearizationPoint(model_, constants_, q, v, point); });
}

LinearizationResult FeedbackLinearization::Torque(const LinearizationPoint& point,
                                                  const Eigen::Vector4d& u) const {
  const Eigen::Matrix4d& J = point.jacobian;
  const Eigen::Vector4d rhs = u - point.jacobian_rate_times_v;
  Eigen::Vector4d vdot;
  const double eps = options_.dls_threshold;
  if (point.sigma_min < eps) {
    const double ratio = point.sigma_min / eps;
    const double damping2 =
        options_.dls_max_damping * options_.dls_max_damping * (1.0 - ratio * ratio);
    Eigen::Matrix4d JJt = J * J.transpose();
    JJt.diagonal().array() += damping2;
    vdot.noalias() = J.transpose() * JJt.llt().solve(rhs);
  } else {
    vdot = SolveTaskJacobian(J, rhs);
  }
  LinearizationResult out;
  out.torque.noalias() = point.dynamics.mass * vdot;
  out.torque += point.dynamics.bias;
  for (int i = 0; i < 4; ++i) {
    const double lim = options_.torque_limit[static_cast<std::size_t>(i)];
    if (out.torque[i] > lim) {
      out.torque[i] = lim;
      out.saturated = true;
    } else if (out.torque[i] < -lim) {
      out.torque[i] = -lim;
      out.saturated = true;
    }
  }
  if (out.saturated)
    vdot = SolveSpd4<double>(point.dynamics.mass, out.torque - point.dynamics.bias);
  out.u_applied.noalias() = J * vdot;
  out.u_applied += point.jacobian_rate_times_v;
  return out;
}

}  // namespace adrc
