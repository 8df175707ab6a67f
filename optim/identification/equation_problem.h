#pragma once
// The Ceres problem of the equation-error method (identifier.h, steps 2 and 4): the
// per-equation residuals r_k(x) = W (A_k x + c_k) over the free parameters x = θ / s, either as
// affine cost functions from a regressor computed once by autodiff (when the residual is affine
// in x: masses, inertias, friction) or as autodiff cost functions at every iteration (e.g.
// kinematic parameters). Include only from .cc files: it pulls in Ceres.

#include <ceres/ceres.h>

#include <array>
#include <memory>
#include <vector>

#include "optim/identification/identification_model.h"
#include "optim/identification/identification_options.h"
#include "optim/identification/identification_parameters.h"

namespace adrc::identification_internal {

// What every equation-error cost function reads.
struct EquationContext {
  IdentifiedParameters<double> fixed;  // values of the parameters that are not free
  std::vector<int> free;               // parameter indices
  std::vector<double> scale;           // θ = scale · x
  std::array<double, 7> weight{};      // per residual component
  const EquationData* data = nullptr;
  double coulomb_velocity = 0.01;
  bool kinematics = false;
  int components() const { return kinematics ? 7 : 4; }
};

// The regressor r_k(x) = A_k x + c_k of every equation (unweighted), from Ceres autodiff at x0;
// `affine` tells whether the residual really is affine in x (checked at a second point on a
// sample of equations). Without kinematic residuals the Jacobian of each log interval is
// computed once and the equations' rows are their kernel-weighted sums (exact when affine), so
// overlapping windows (small strides) cost no more autodiff than disjoint ones.
struct Regressor {
  int m = 0, p = 0;
  std::vector<double> A;  // per equation m × p, row-major
  std::vector<double> c;  // per equation m
  bool affine = false;
};

Regressor ComputeRegressor(const std::vector<EquationSample>& eq, const EquationContext& ctx,
                           const std::vector<double>& x0, int threads);

// The regressor of a subset of the columns, the others held at x_fixed (all columns' values).
Regressor SubsetRegressor(const Regressor& full, const std::vector<int>& cols,
                          const std::vector<double>& x_all);

// A Ceres problem over the free parameters of `ctx`: affine costs from `regressor` (for exactly
// these free parameters) when given, autodiff costs otherwise.
class EquationProblem {
 public:
  EquationProblem(const std::vector<EquationSample>& equations, const EquationContext& ctx,
                  const Regressor* regressor, const std::vector<double>& x0,
                  const std::vector<double>& lower, const LossSpec& loss);

  ceres::Problem* problem() { return problem_.get(); }
  double* x() { return x_.data(); }
  const std::vector<double>& values() const { return x_; }
  const ceres::LossFunction* loss() const { return loss_.get(); }

  /// Parameters with the current x.
  IdentifiedParameters<double> Parameters() const {
    return WithFreeParameters(ctx_.fixed, ctx_.free, ctx_.scale, x_.data());
  }

 private:
  EquationContext ctx_;  // cost functions point here: the object must not move
  Regressor regressor_;
  std::vector<double> x_;
  std::unique_ptr<ceres::LossFunction> loss_;
  std::unique_ptr<ceres::Problem> problem_;
};

}  // namespace adrc::identification_internal
