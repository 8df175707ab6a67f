#include "src/control/feedback_linearization.h"

#include <algorithm>
#include <cmath>

#include "src/model/instruction_set.h"
#include "src/model/small_linear_solve.h"

namespace adrc {

double SmallestSingularValue(const Eigen::Matrix4d& J) { return SmallestSingularValueOf(J); }

[[gnu::noinline]] Eigen::Vector4d DampedTaskAcceleration(const Eigen::Matrix4d& J,
                                                         const Eigen::Vector4d& b, double sigma_min,
                                                         double threshold, double max_damping) {
  const double ratio = sigma_min / threshold;
  const double damping2 = max_damping * max_damping * (1.0 - ratio * ratio);
  Eigen::Matrix4d JJt = J * J.transpose();
  JJt.diagonal().array() += damping2;
  Eigen::Vector4d vdot;
  vdot.noalias() = J.transpose() * JJt.llt().solve(b);
  return vdot;
}

TorqueLawOf<double> MakeTorqueLaw(const FeedbackLinearizationOptions& options) {
  TorqueLawOf<double> law;
  for (int i = 0; i < 4; ++i)
    law.torque_limit[i] = options.torque_limit[static_cast<std::size_t>(i)];
  law.dls_threshold = options.dls_threshold;
  law.dls_max_damping = options.dls_max_damping;
  return law;
}

FeedbackLinearization::FeedbackLinearization(const ModelParams& nominal,
                                             const FeedbackLinearizationOptions& options)
    : model_(nominal), constants_(nominal), torque_law_(MakeTorqueLaw(options)) {}

// The kinematics, the dynamics and σ_min inlined into one body compiled for this CPU's
// instruction set (the same operations in the same order, so the same bits).
void FeedbackLinearization::Prepare(const Vec5<double>& q, const Eigen::Vector4d& v,
                                    LinearizationPoint* point) const {
  RunForInstructionSet(ThisCpuInstructionSet(),
                       [&] { PrepareLinearizationPoint(model_, constants_, q, v, point); });
}

}  // namespace adrc
