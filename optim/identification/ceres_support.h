#pragma once
// Internal helpers shared by the equation-error and output-error stages (include only from
// .cc files: it pulls in Ceres).

#include <ceres/ceres.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "optim/identification/identifier.h"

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

/// Output-error refinement of an equation-error result (output_error.cc).
void RefineByOutputError(const IdentificationLog& log, const IdentificationOptions& options,
                         IdentificationResult* result);

/// Fills result->fit / predicted_torque from result->estimate (equation-error statistics).
void ComputeEquationFit(const IdentificationOptions& options,
                        const std::array<double, 7>& whitening_std, IdentificationResult* result);

}  // namespace adrc::identification_internal
