#include "optim/identification/ceres_support.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace adrc::identification_internal {

std::unique_ptr<ceres::LossFunction> MakeLoss(const LossSpec& spec, int block_size) {
  const double a = spec.scale * std::sqrt(static_cast<double>(block_size));
  switch (spec.kind) {
    case LossKind::kNone:
      return nullptr;
    case LossKind::kHuber:
      return std::make_unique<ceres::HuberLoss>(a);
    case LossKind::kCauchy:
      return std::make_unique<ceres::CauchyLoss>(a);
  }
  return nullptr;
}

ceres::Solver::Options DefaultSolverOptions(int max_iterations, int threads) {
  ceres::Solver::Options o;
  o.linear_solver_type = ceres::DENSE_QR;
  o.max_num_iterations = max_iterations;
  o.num_threads = std::max(1, threads);
  o.function_tolerance = 1e-12;
  o.gradient_tolerance = 1e-14;
  o.parameter_tolerance = 1e-12;
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  return o;
}

CeresRunSummary SolveProblem(ceres::Problem* problem, ceres::Solver::Options options,
                             const std::string& stage, int num_parameters) {
  ceres::Solver::Summary summary;
  ceres::Solve(options, problem, &summary);
  CeresRunSummary s;
  s.stage = stage;
  s.termination = ceres::TerminationTypeToString(summary.termination_type);
  s.message = summary.message;
  s.iterations = static_cast<int>(summary.iterations.size()) - 1;
  s.initial_cost = summary.initial_cost;
  s.final_cost = summary.final_cost;
  s.seconds = summary.total_time_in_seconds;
  s.num_residual_blocks = summary.num_residual_blocks;
  s.num_residuals = summary.num_residuals;
  s.num_parameters = num_parameters;
  s.usable = summary.IsSolutionUsable();
  return s;
}

void EvaluateDense(ceres::Problem* problem, int threads, Eigen::MatrixXd* jacobian,
                   Eigen::VectorXd* residuals) {
  ceres::Problem::EvaluateOptions eo;
  eo.apply_loss_function = false;
  eo.num_threads = std::max(1, threads);
  double cost = 0.0;
  std::vector<double> r;
  ceres::CRSMatrix crs;
  problem->Evaluate(eo, &cost, &r, nullptr, jacobian != nullptr ? &crs : nullptr);
  if (residuals != nullptr)
    *residuals = Eigen::Map<const Eigen::VectorXd>(r.data(), static_cast<Eigen::Index>(r.size()));
  if (jacobian != nullptr) {
    *jacobian = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
    for (int i = 0; i < crs.num_rows; ++i) {
      for (int k = crs.rows[static_cast<std::size_t>(i)];
           k < crs.rows[static_cast<std::size_t>(i) + 1]; ++k) {
        (*jacobian)(i, crs.cols[static_cast<std::size_t>(k)]) =
            crs.values[static_cast<std::size_t>(k)];
      }
    }
  }
}

bool BlockCovariance(ceres::Problem* problem, const double* x, int size,
                     const ceres::Covariance::Options& options, Eigen::MatrixXd* covariance) {
  ceres::Covariance estimator(options);
  const std::vector<std::pair<const double*, const double*>> blocks = {{x, x}};
  *covariance = Eigen::MatrixXd::Constant(size, size, std::numeric_limits<double>::quiet_NaN());
  if (!estimator.Compute(blocks, problem)) return false;
  estimator.GetCovarianceMatrixInTangentSpace({x}, covariance->data());
  return true;
}

}  // namespace adrc::identification_internal
