#pragma once
// Han's nonlinear gain function (paper eq. 13):
//   fal(ξ, θ, δ) = |ξ|^θ sgn(ξ)   if |ξ| > δ,
//                  ξ / δ^(1−θ)    if |ξ| ≤ δ,          0 < θ < 1, δ > 0.
// Odd, continuous at |ξ| = δ (both branches give δ^θ), linear with slope δ^(θ−1) near zero:
// a high gain for small errors, a lower one for large errors.

#include <cmath>

#include "adrc_runtime/adrc_law.h"
#include "src/model/fast_power_lanes.h"
#include "src/model/simd_lanes.h"

namespace adrc {

/// fal(ξ) with its slope δ^(θ−1) given, on double or Lanes<K> (one run per lane): the linear
/// branch for every lane, |ξ|^θ = exp(θ log|ξ|) by FastPower (fast_power.h: fdlibm's kernels,
/// no libm; on lanes fast_power_lanes.h) where a lane is outside δ, so each lane has the bits
/// of the double. The runtime's (adrc_runtime/adrc_law.h), which the deployed controller runs.
using adrc_runtime::FalOf;

/// Precomputed fal for fixed (θ, δ): the slope δ^(θ−1) is computed once.
struct FalFunction {
  double theta = 0.5;
  double delta = 0.01;
  double linear_slope = 1.0;  ///< δ^(θ−1)

  FalFunction() = default;
  FalFunction(double theta_in, double delta_in)
      : theta(theta_in), delta(delta_in), linear_slope(std::pow(delta_in, theta_in - 1.0)) {}

  double operator()(double xi) const { return FalOf(xi, theta, delta, linear_slope); }
};

/// fal(ξ, θ, δ) without precomputation (reference form of eq. 13).
inline double Fal(double xi, double theta, double delta) {
  const double a = std::abs(xi);
  if (a > delta) return std::copysign(std::pow(a, theta), xi);
  return xi / std::pow(delta, 1.0 - theta);
}

}  // namespace adrc
