#include "src/control/feedback_linearization.h"

#include <algorithm>
#include <cmath>

#include "src/model/instruction_set.h"
#include "src/model/small_linear_solve.h"

namespace adrc {

double SmallestSingularValue(const Eigen::Matrix4d& J) { return SmallestSingularValueOf(J); }

Eigen::Vector4d DampedTaskAcceleration(const Eigen::Matrix4d& J, const Eigen::Vector4d& b,
                                       double sigma_min, double threshold, double max_damping) {
  adrc_runtime::Matrix4Of<double> j;
  adrc_runtime::Vector4Of<double> rhs, vdot;
  for (int r = 0; r < 4; ++r) {
    rhs[r] = b[r];
    for (int c = 0; c < 4; ++c) j(r, c) = J(r, c);
  }
  adrc_runtime::DampedTaskAcceleration(j, rhs, sigma_min, threshold, max_damping, &vdot);
  return Eigen::Vector4d(vdot[0], vdot[1], vdot[2], vdot[3]);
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
