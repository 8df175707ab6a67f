#pragma once
// Desired task trajectories X_d(t) = [x_a, y_a, x_c, y_c](t) with analytic first and second
// derivatives.
//
// Linear-plus-sine family (the paper's eq. 15 is one member), per channel i:
//   X_d,i(t) = offset_i + slope_i t + amplitude_i sin(frequency_i t + phase_i)
// Paper:   x_ad = 0.5 t, y_ad = 0.3 sin(0.2 t), x_cd = 0.5 t, y_cd = 0.
// Sampled: knots (t_k, X_k) from a CSV file, interpolated per channel by a natural cubic spline
// (C² so that Ẍ_d exists); held constant (zero velocity) outside [t_0, t_N].

#include <Eigen/Core>
#include <string>
#include <vector>

#include "src/model/task_space.h"
#include "src/trajectory/task_sample.h"

namespace adrc {

struct SineChannel {
  double offset = 0.0;     ///< [m]
  double slope = 0.0;      ///< [m/s]
  double amplitude = 0.0;  ///< [m]
  double frequency = 0.0;  ///< [rad/s]
  double phase = 0.0;      ///< [rad]
};

struct SampledTrajectory {
  std::vector<double> time;               ///< strictly increasing [s]
  std::vector<Eigen::Vector4d> position;  ///< X at each knot [m]
  // Filled by Prepare(): second derivatives of the natural spline at each knot.
  std::vector<Eigen::Vector4d> second_derivative;
  /// Computes the spline; returns an empty string or an error (too few knots, time not
  /// strictly increasing, non-finite values) naming the row.
  std::string Prepare();
};

struct TaskTrajectory {
  enum class Kind { kLinearPlusSine, kSampled };
  Kind kind = Kind::kLinearPlusSine;
  PerChannel<SineChannel> sine;  ///< used when kind == kLinearPlusSine
  SampledTrajectory sampled;     ///< used when kind == kSampled
  std::string source;            ///< CSV path for kSampled (for provenance)

  /// X_d, Ẋ_d, Ẍ_d at time t. Allocation-free.
  TaskSample Evaluate(double t) const;
};

/// The paper's eq. (15).
TaskTrajectory PaperTrajectory();

}  // namespace adrc
