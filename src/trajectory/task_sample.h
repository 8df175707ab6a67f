#pragma once
// One sample of the desired task trajectory, the reference every controller tracks.

#include <Eigen/Core>

namespace adrc {

/// Desired task trajectory at one instant: X_d, Ẋ_d, Ẍ_d (channel order [x_a, y_a, x_c, y_c]).
struct TaskSample {
  Eigen::Vector4d position = Eigen::Vector4d::Zero();
  Eigen::Vector4d velocity = Eigen::Vector4d::Zero();
  Eigen::Vector4d acceleration = Eigen::Vector4d::Zero();
};

}  // namespace adrc
