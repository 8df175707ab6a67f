#pragma once
// Ceres helpers shared by the equation-error (equation_error.cc) and output-error
// (output_error.cc) stages: padded parameter blocks, the robust loss of a LossSpec, one solve
// with its summary, dense evaluation and the tangent-space covariance of one parameter block.
// Include only from .cc files: it pulls in Ceres.

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <memory>
#include <string>

#include "optim/identification/identification_options.h"
#include "optim/identification/identification_result.h"

namespace adrc::identification_internal {

/// Parameter blocks are padded to one of these sizes so that a handful of AutoDiffCostFunction
/// instantiations cover every parameter count; the padding is held constant (SubsetManifold).
inline int PaddedSize(int p) {
  for (int n : {4, 8, 12, 16, 20}) {
    if (p <= n) return n;
  }
  return 20;
}

/// Ceres' loss for a spec on residual blocks of `block_size` components (nullptr for none):
/// the threshold K applies to the RMS over the block's components.
std::unique_ptr<ceres::LossFunction> MakeLoss(const LossSpec& spec, int block_size);

/// Runs the solver and fills a summary.
CeresRunSummary SolveProblem(ceres::Problem* problem, ceres::Solver::Options options,
                             const std::string& stage, int num_parameters);

/// Default solver options of the identifier.
ceres::Solver::Options DefaultSolverOptions(int max_iterations, int threads);

/// The Jacobian (tangent space) and residuals of a problem, without the loss function.
void EvaluateDense(ceres::Problem* problem, int threads, Eigen::MatrixXd* jacobian,
                   Eigen::VectorXd* residuals);

/// The covariance (tangent space, size × size) of the parameter block `x` of `problem`; NaN
/// everywhere, and false returned, when ceres::Covariance fails.
bool BlockCovariance(ceres::Problem* problem, const double* x, int size,
                     const ceres::Covariance::Options& options, Eigen::MatrixXd* covariance);

}  // namespace adrc::identification_internal
