#pragma once
// Desired task trajectories X_d(t) = [x_a, y_a, x_c, y_c](t) with analytic first and second
// derivatives.
//
// Linear-plus-sine family (the paper's eq. 15 is one member), per channel i:
//   X_d,i(t) = offset_i + slope_i t + amplitude_i sin(frequency_i t + phase_i)
// Paper:   x_ad = 0.5 t, y_ad = 0.3 sin(0.2 t), x_cd = 0.5 t, y_cd = 0.
// Sampled: knots (t_k, X_k) from a CSV file, interpolated per channel by a natural cubic spline
// (C² so that Ẍ_d exists); held constant (zero velocity) outside [t_0, t_N].
//
// Smooth start (our option, off in the paper): with T = smooth_start > 0 [s] the reference is
// time-warped, X_d^s(t) = X_d(s(t)), so that it leaves rest instead of asking for a step in
// velocity at t = 0. The warp's rate is the quintic blend from 0 to 1 (τ = t/T):
//   ṡ(t) = 10τ³ − 15τ⁴ + 6τ⁵,     s̈(t) = 30τ²(1 − τ)² / T,     s(t) = T (2.5τ⁴ − 3τ⁵ + τ⁶)
// for 0 ≤ t < T, and s(t) = t − T/2, ṡ = 1, s̈ = 0 for t ≥ T (s = ṡ = s̈ = 0 for t < 0). Then
//   Ẋ_d^s = X_d'(s) ṡ,   Ẍ_d^s = X_d''(s) ṡ² + X_d'(s) s̈.
// s is C³ at T (ṡ = 1, s̈ = 0 and the jerk of s vanish there), so X, Ẋ, Ẍ are continuous; at
// t = 0 Ẋ_d^s = Ẍ_d^s = 0. After the blend the reference runs T/2 behind the unwarped one:
// X_d^s(t) = X_d(t − T/2) for t ≥ T. smooth_start = 0 evaluates X_d(t) itself (same bits).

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
  double smooth_start = 0.0;     ///< T [s] of the smooth start; 0 = off (the paper)

  /// X_d^s, Ẋ_d^s, Ẍ_d^s at time t [s] (X_d itself when smooth_start = 0). Allocation-free.
  TaskSample Evaluate(double t) const;
  /// The unwarped X_d, Ẋ_d, Ẍ_d at time t (smooth_start ignored). Allocation-free.
  TaskSample EvaluateUnwarped(double t) const;
};

/// The smooth start's time warp at t [s] for T = `duration` > 0 [s]: s [s], ṡ [-], s̈ [1/s].
struct TimeWarp {
  double s = 0.0;
  double rate = 0.0;
  double acceleration = 0.0;
};
TimeWarp SmoothStartWarp(double t, double duration);

/// The paper's eq. (15).
TaskTrajectory PaperTrajectory();

}  // namespace adrc
