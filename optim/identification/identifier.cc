#include "optim/identification/identifier.h"

#include <ceres/ceres.h>
#include <ceres/dynamic_autodiff_cost_function.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "optim/identification/ceres_support.h"
#include "optim/identification/identification_model.h"
#include "src/common/closest_match.h"
#include "src/common/input_error.h"
#include "src/common/number_format.h"
#include "src/sim/counter_random.h"

namespace adrc {

const char* IdentificationMethodName(IdentificationMethod method) {
  return method == IdentificationMethod::kEquationError ? "equation-error" : "output-error";
}

IdentificationMethod ParseIdentificationMethod(const std::string& name) {
  if (name == "equation-error") return IdentificationMethod::kEquationError;
  if (name == "output-error") return IdentificationMethod::kOutputError;
  std::string msg = "--method = \"" + name + "\": unknown method";
  const std::string near = ClosestMatch(name, {"equation-error", "output-error"});
  if (!near.empty()) msg += " (did you mean \"" + near + "\"?)";
  throw InputError(msg + "; allowed: equation-error, output-error");
}

std::string LossSpec::ToString() const {
  switch (kind) {
    case LossKind::kNone:
      return "none";
    case LossKind::kHuber:
      return "huber:" + FormatNumber(scale);
    case LossKind::kCauchy:
      return "cauchy:" + FormatNumber(scale);
  }
  return "none";
}

LossSpec ParseLossSpec(const std::string& text) {
  LossSpec spec;
  if (text == "none") return spec;
  const std::size_t colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  const char* forms =
      "; allowed: none, huber:K, cauchy:K (K > 0, in units of the whitened "
      "residual, e.g. huber:1.5)";
  if (kind == "huber") {
    spec.kind = LossKind::kHuber;
  } else if (kind == "cauchy") {
    spec.kind = LossKind::kCauchy;
  } else {
    std::string msg = "--loss = \"" + text + "\": unknown loss";
    const std::string near = ClosestMatch(kind, {"none", "huber", "cauchy"});
    if (!near.empty()) msg += " (did you mean \"" + near + "\"?)";
    throw InputError(msg + forms);
  }
  if (colon == std::string::npos) {
    throw InputError("--loss = \"" + text + "\": the scale K is missing" + forms);
  }
  const std::string k = text.substr(colon + 1);
  char* end = nullptr;
  spec.scale = std::strtod(k.c_str(), &end);
  if (k.empty() || end != k.c_str() + k.size() || !std::isfinite(spec.scale) || !(spec.scale > 0)) {
    throw InputError("--loss = \"" + text + "\": K = \"" + k + "\" must be a number > 0" + forms);
  }
  return spec;
}

std::vector<int> DefaultIdentificationParameters() {
  return ParseIdentificationParameterList("default");
}

std::vector<Vec4<double>> EquationErrorResiduals(const EquationData& data,
                                                 const IdentifiedParameters<double>& params) {
  std::vector<Vec4<double>> out;
  out.reserve(data.equations.size());
  for (const EquationSample& e : data.equations) out.push_back(DynamicsResidual(params, data, e));
  return out;
}

namespace identification_internal {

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

}  // namespace identification_internal

namespace {

using identification_internal::DefaultSolverOptions;
using identification_internal::EvaluateDense;
using identification_internal::MakeLoss;
using identification_internal::SolveProblem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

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

// The equation-error residual of one equation, for ceres::DynamicAutoDiffCostFunction: every
// derivative is a ceres::Jet through the templated model (4 derivatives per pass).
struct EquationFunctor {
  const EquationSample* sample;
  const EquationContext* ctx;

  template <typename T>
  bool operator()(T const* const* parameters, T* r) const {
    const IdentifiedParameters<T> p =
        WithFreeParameters(ctx->fixed, ctx->free, ctx->scale, parameters[0]);
    const Vec4<T> d = DynamicsResidual(p, *ctx->data, *sample);
    for (int i = 0; i < 4; ++i) r[i] = d[i] * T(ctx->weight[static_cast<std::size_t>(i)]);
    if (ctx->kinematics) {
      const Eigen::Matrix<T, 3, 1> k = KinematicsResidual(p.model, *ctx->data, *sample);
      for (int i = 0; i < 3; ++i) r[4 + i] = k[i] * T(ctx->weight[static_cast<std::size_t>(4 + i)]);
    }
    return true;
  }
};

ceres::CostFunction* MakeAutodiffEquationCost(const EquationSample* s, const EquationContext* ctx) {
  auto* cost =
      new ceres::DynamicAutoDiffCostFunction<EquationFunctor, 4>(new EquationFunctor{s, ctx});
  cost->AddParameterBlock(static_cast<int>(ctx->free.size()));
  cost->SetNumResiduals(ctx->components());
  return cost;
}

// One interval's model torque Mr a + h − J_aᵀF + F_c ⊙ tanh(v/v_ε), for the per-interval
// regressor (ceres::DynamicAutoDiffCostFunction, 4 derivatives per pass).
struct IntervalFunctor {
  const IntervalSample* sample;
  const EquationContext* ctx;

  template <typename T>
  bool operator()(T const* const* parameters, T* r) const {
    const IdentifiedParameters<T> p =
        WithFreeParameters(ctx->fixed, ctx->free, ctx->scale, parameters[0]);
    const Vec4<T> t = IntervalModelTorque(p, *sample);
    for (int i = 0; i < 4; ++i) {
      r[i] = t[i] + p.coulomb[static_cast<std::size_t>(i)] * T(sample->coulomb_sign[i]);
    }
    return true;
  }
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
                           const std::vector<double>& x0, int threads) {
  Regressor reg;
  reg.m = ctx.components();
  reg.p = static_cast<int>(ctx.free.size());
  const std::size_t m = static_cast<std::size_t>(reg.m), p = static_cast<std::size_t>(reg.p);
  reg.A.assign(eq.size() * m * p, 0.0);
  reg.c.assign(eq.size() * m, 0.0);
  tbb::task_arena arena(std::max(1, threads));
  if (!ctx.kinematics) {
    const EquationData& data = *ctx.data;
    const std::size_t n = data.intervals.size();
    std::vector<char> used(n, 0);
    for (const EquationSample& e : eq) {
      for (int j = 0; j < e.count; ++j) used[e.first + static_cast<std::size_t>(j)] = 1;
    }
    std::vector<double> phi(n * 4 * p, 0.0), phi0(n * 4, 0.0);
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256),
                        [&](const tbb::blocked_range<std::size_t>& range) {
                          double r[4];
                          for (std::size_t i = range.begin(); i < range.end(); ++i) {
                            if (!used[i]) continue;
                            ceres::DynamicAutoDiffCostFunction<IntervalFunctor, 4> cost(
                                new IntervalFunctor{&data.intervals[i], &ctx});
                            cost.AddParameterBlock(reg.p);
                            cost.SetNumResiduals(4);
                            const double* params[1] = {x0.data()};
                            double* jac[1] = {phi.data() + i * 4 * p};
                            cost.Evaluate(params, r, jac);
                            for (std::size_t c = 0; c < 4; ++c) {
                              double ax = 0.0;
                              for (std::size_t j = 0; j < p; ++j)
                                ax += phi[(i * 4 + c) * p + j] * x0[j];
                              phi0[i * 4 + c] = r[c] - ax;
                            }
                          }
                        });
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, eq.size(), 64),
                        [&](const tbb::blocked_range<std::size_t>& range) {
                          for (std::size_t k = range.begin(); k < range.end(); ++k) {
                            const EquationSample& e = eq[k];
                            double* A = reg.A.data() + k * 4 * p;
                            double* c = reg.c.data() + k * 4;
                            for (int j = 0; j < e.count; ++j) {
                              const double w =
                                  data.weights[e.weight_offset + static_cast<std::size_t>(j)];
                              const std::size_t i = e.first + static_cast<std::size_t>(j);
                              for (std::size_t a = 0; a < 4 * p; ++a)
                                A[a] += w * phi[i * 4 * p + a];
                              for (std::size_t a = 0; a < 4; ++a) c[a] += w * phi0[i * 4 + a];
                            }
                            for (int a = 0; a < 4; ++a) c[a] -= e.tau[a];
                          }
                        });
    });
  } else {
    auto work = [&](std::size_t begin, std::size_t end) {
      std::unique_ptr<ceres::CostFunction> cost;
      std::vector<double> r(m);
      for (std::size_t k = begin; k < end; ++k) {
        cost.reset(MakeAutodiffEquationCost(&eq[k], &ctx));
        const double* params[1] = {x0.data()};
        double* jac[1] = {reg.A.data() + k * m * p};
        cost->Evaluate(params, r.data(), jac);
        for (std::size_t i = 0; i < m; ++i) {
          double ax = 0.0;
          for (std::size_t j = 0; j < p; ++j) ax += reg.A[(k * m + i) * p + j] * x0[j];
          reg.c[k * m + i] = r[i] - ax;
        }
      }
    };
    arena.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<std::size_t>(0, eq.size(), 64),
          [&](const tbb::blocked_range<std::size_t>& range) { work(range.begin(), range.end()); });
    });
  }
  // Affine check at x1 on up to 16 equations.
  std::vector<double> x1(p);
  for (std::size_t j = 0; j < p; ++j) {
    x1[j] = x0[j] + 0.1 * (1.0 + std::abs(x0[j])) * ((j % 2) ? 1.0 : -1.0) *
                        (1.0 + 0.07 * static_cast<double>(j));
  }
  reg.affine = true;
  const std::size_t checks = std::min<std::size_t>(16, eq.size());
  std::vector<double> r(m);
  for (std::size_t t = 0; t < checks && reg.affine; ++t) {
    const std::size_t k = t * (eq.size() - 1) / std::max<std::size_t>(1, checks - 1);
    std::unique_ptr<ceres::CostFunction> cost(MakeAutodiffEquationCost(&eq[k], &ctx));
    const double* params[1] = {x1.data()};
    cost->Evaluate(params, r.data(), nullptr);
    for (std::size_t i = 0; i < m; ++i) {
      double pred = reg.c[k * m + i], mag = std::abs(reg.c[k * m + i]);
      for (std::size_t j = 0; j < p; ++j) {
        pred += reg.A[(k * m + i) * p + j] * x1[j];
        mag += std::abs(reg.A[(k * m + i) * p + j] * x1[j]);
      }
      if (!(std::abs(pred - r[i]) <= 1e-8 * mag + 1e-300)) reg.affine = false;
    }
  }
  return reg;
}

// The regressor of a subset of the columns, the others held at x_fixed (all columns' values).
Regressor SubsetRegressor(const Regressor& full, const std::vector<int>& cols,
                          const std::vector<double>& x_all) {
  Regressor out;
  out.m = full.m;
  out.p = static_cast<int>(cols.size());
  out.affine = full.affine;
  const std::size_t m = static_cast<std::size_t>(full.m), p = static_cast<std::size_t>(full.p);
  const std::size_t n = full.c.size() / m;
  std::vector<char> in(p, 0);
  for (int c : cols) in[static_cast<std::size_t>(c)] = 1;
  out.A.resize(n * m * cols.size());
  out.c = full.c;
  for (std::size_t row = 0; row < n * m; ++row) {
    for (std::size_t b = 0; b < cols.size(); ++b) {
      out.A[row * cols.size() + b] = full.A[row * p + static_cast<std::size_t>(cols[b])];
    }
    for (std::size_t j = 0; j < p; ++j) {
      if (!in[j]) out.c[row] += full.A[row * p + j] * x_all[j];
    }
  }
  return out;
}

// r = W (A x + c), J = W A: the exact residual and Jacobian of an affine equation.
class AffineCost final : public ceres::CostFunction {
 public:
  AffineCost(const double* A, const double* c, const std::array<double, 7>* weight, int m, int p)
      : A_(A), c_(c), weight_(weight), m_(m), p_(p) {
    set_num_residuals(m);
    mutable_parameter_block_sizes()->push_back(p);
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double* x = parameters[0];
    for (int i = 0; i < m_; ++i) {
      const double w = (*weight_)[static_cast<std::size_t>(i)];
      double r = c_[i];
      for (int j = 0; j < p_; ++j) r += A_[i * p_ + j] * x[j];
      residuals[i] = w * r;
      if (jacobians != nullptr && jacobians[0] != nullptr) {
        for (int j = 0; j < p_; ++j) jacobians[0][i * p_ + j] = w * A_[i * p_ + j];
      }
    }
    return true;
  }

 private:
  const double* A_;
  const double* c_;
  const std::array<double, 7>* weight_;
  int m_, p_;
};

// A Ceres problem over the free parameters of `ctx`: affine costs from `regressor` (for exactly
// these free parameters) when given, autodiff costs otherwise.
class EquationProblem {
 public:
  EquationProblem(const std::vector<EquationSample>& equations, const EquationContext& ctx,
                  const Regressor* regressor, const std::vector<double>& x0,
                  const std::vector<double>& lower, const LossSpec& loss)
      : ctx_(ctx), x_(x0) {
    const int p = static_cast<int>(ctx_.free.size());
    const int m = ctx_.components();
    if (regressor != nullptr) regressor_ = *regressor;
    loss_ = MakeLoss(loss, m);
    ceres::Problem::Options po;
    po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    po.enable_fast_removal = false;
    problem_ = std::make_unique<ceres::Problem>(po);
    problem_->AddParameterBlock(x_.data(), p);
    for (std::size_t k = 0; k < equations.size(); ++k) {
      ceres::CostFunction* cost =
          regressor != nullptr
              ? static_cast<ceres::CostFunction*>(new AffineCost(
                    regressor_.A.data() + k * static_cast<std::size_t>(m * p),
                    regressor_.c.data() + k * static_cast<std::size_t>(m), &ctx_.weight, m, p))
              : MakeAutodiffEquationCost(&equations[k], &ctx_);
      problem_->AddResidualBlock(cost, loss_.get(), x_.data());
    }
    for (int i = 0; i < p; ++i) {
      if (std::isfinite(lower[static_cast<std::size_t>(i)])) {
        problem_->SetParameterLowerBound(x_.data(), i, lower[static_cast<std::size_t>(i)]);
      }
    }
  }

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

double Rms(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return v.empty() ? 0.0 : std::sqrt(s / static_cast<double>(v.size()));
}

double RobustScale(std::vector<double> v) {
  if (v.empty()) return 0.0;
  for (double& x : v) x = std::abs(x);
  const auto mid = v.begin() + static_cast<long>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return 1.4826 * *mid;
}

std::string FormatCoefficient(double c) {
  std::ostringstream os;
  os.precision(4);
  os << c;
  return os.str();
}

std::string CombinationExpression(const std::vector<CombinationTerm>& terms) {
  std::string out;
  for (std::size_t k = 0; k < terms.size(); ++k) {
    const double c = terms[k].coefficient;
    const std::string name(kIdentificationParameterNames[static_cast<std::size_t>(terms[k].index)]);
    const bool unit = std::abs(std::abs(c) - 1.0) < 1e-3;
    if (k == 0) {
      out += unit ? (c < 0 ? "-" : "") + name : FormatCoefficient(c) + " " + name;
    } else {
      out += c < 0 ? " - " : " + ";
      out += unit ? name : FormatCoefficient(std::abs(c)) + " " + name;
    }
  }
  return out;
}

std::string Percent(double x) {
  if (!std::isfinite(x)) return "unbounded";
  std::ostringstream os;
  os.precision(3);
  os << 100.0 * x << " %";
  return os.str();
}

}  // namespace

namespace identification_internal {

void ComputeEquationFit(const IdentificationOptions& /*options*/,
                        const std::array<double, 7>& whitening_std, IdentificationResult* result) {
  const EquationData& data = result->equations.data;
  const std::vector<EquationSample>& eq = data.equations;
  const std::size_t n = eq.size();
  result->predicted_torque.clear();
  result->predicted_torque.reserve(n);
  const int components = result->kinematics ? 7 : 4;
  std::vector<std::vector<double>> res(static_cast<std::size_t>(components)),
      meas(static_cast<std::size_t>(components));
  for (const EquationSample& s : eq) {
    const Vec4<double> pred = PredictedTorque(result->estimate, data, s);
    result->predicted_torque.push_back(pred);
    for (int i = 0; i < 4; ++i) {
      res[static_cast<std::size_t>(i)].push_back(pred[i] - s.tau[i]);
      meas[static_cast<std::size_t>(i)].push_back(s.tau[i]);
    }
    if (result->kinematics) {
      const Eigen::Vector3d k = KinematicsResidual(result->estimate.model, data, s);
      for (int i = 0; i < 3; ++i) {
        res[static_cast<std::size_t>(4 + i)].push_back(-k[i]);
        meas[static_cast<std::size_t>(4 + i)].push_back(s.platform_rate[i]);
      }
    }
  }
  static const char* kNames[7] = {"tau_l", "tau_r", "tau_1", "tau_2", "xdot_c", "ydot_c", "phidot"};
  static const char* kUnits[7] = {"N m", "N m", "N m", "N m", "m/s", "m/s", "rad/s"};
  result->fit.clear();
  for (int c = 0; c < components; ++c) {
    const std::vector<double>& r = res[static_cast<std::size_t>(c)];
    const std::vector<double>& m = meas[static_cast<std::size_t>(c)];
    CoordinateFit f;
    f.name = kNames[c];
    f.unit = kUnits[c];
    f.count = r.size();
    double mean_m = 0.0, sum = 0.0, ss = 0.0, lag = 0.0;
    for (std::size_t k = 0; k < r.size(); ++k) {
      mean_m += m[k];
      sum += r[k];
      ss += r[k] * r[k];
      f.max_abs = std::max(f.max_abs, std::abs(r[k]));
    }
    mean_m /= static_cast<double>(std::max<std::size_t>(1, r.size()));
    f.mean = sum / static_cast<double>(std::max<std::size_t>(1, r.size()));
    f.rms = std::sqrt(ss / static_cast<double>(std::max<std::size_t>(1, r.size())));
    double tot = 0.0, var = 0.0;
    for (std::size_t k = 0; k < r.size(); ++k) {
      tot += (m[k] - mean_m) * (m[k] - mean_m);
      var += (r[k] - f.mean) * (r[k] - f.mean);
      if (k > 0) lag += (r[k] - f.mean) * (r[k - 1] - f.mean);
    }
    f.r2 = tot > 0.0 ? 1.0 - ss / tot : kNaN;
    f.lag1_autocorrelation = var > 0.0 ? lag / var : 0.0;
    f.whitening_std = whitening_std[static_cast<std::size_t>(c)];
    result->fit.push_back(f);
  }
}

}  // namespace identification_internal

IdentificationResult Identify(const IdentificationLog& log,
                              const IdentifiedParameters<double>& prior,
                              const IdentificationOptions& options) {
  const auto wall0 = std::chrono::steady_clock::now();
  IdentificationResult result;
  result.prior = prior;
  result.estimate = prior;
  result.method = options.method;
  const std::vector<int> requested =
      options.parameters.empty() ? DefaultIdentificationParameters() : options.parameters;
  for (int idx : requested) {
    if (idx < 0 || idx >= kNumIdentificationParameters || idx == kGravityIndex) {
      throw InputError("parameter index " + std::to_string(idx) + " cannot be identified");
    }
  }
  const int p = static_cast<int>(requested.size());
  bool kinematics = false;
  for (int idx : requested) kinematics = kinematics || IsKinematicParameter(idx);
  result.kinematics = kinematics;
  const int m = kinematics ? 7 : 4;

  // 1. Equations.
  result.equations = BuildEquationSamples(log, options.differentiator, options.coulomb_velocity);
  const std::vector<EquationSample>& eq = result.equations.data.equations;
  result.num_equations = eq.size();
  const std::size_t needed =
      std::max<std::size_t>(10, static_cast<std::size_t>((5 * p + m - 1) / m));
  if (eq.size() < needed) {
    throw InputError(log.source + ": too few samples: " + std::to_string(log.size()) +
                     " rows give " + std::to_string(eq.size()) + " equations (one every " +
                     std::to_string(result.equations.stride) + " samples, window " +
                     std::to_string(2 * result.equations.half_width + 1) +
                     " samples); identifying " + std::to_string(p) + " parameters needs at least " +
                     std::to_string(needed) +
                     " (supply a longer log, or a smaller --stride or --window)");
  }
  if (result.equations.stride < 2 * result.equations.half_width + 1) {
    result.warnings.push_back(
        "--stride " + std::to_string(result.equations.stride) + " is shorter than the window (" +
        std::to_string(2 * result.equations.half_width + 1) +
        " samples): neighbouring equations share data, their errors are correlated and the "
        "reported standard deviations are optimistic (by up to sqrt(window/stride))");
  }

  // Excitation of the motions, with the prior kinematics.
  {
    const double r = prior.model.r, b = prior.model.b;
    struct Acc {
      double v2 = 0, a2 = 0;
    } acc[4];
    for (const EquationSample& s : eq) {
      const double V = r * (s.v[0] + s.v[1]) / 2, w = r * (s.v[1] - s.v[0]) / (2 * b);
      const double Va = r * (s.vdot[0] + s.vdot[1]) / 2, wa = r * (s.vdot[1] - s.vdot[0]) / (2 * b);
      const double vel[4] = {V, w, s.v[2], s.v[3]}, accel[4] = {Va, wa, s.vdot[2], s.vdot[3]};
      for (int i = 0; i < 4; ++i) {
        acc[i].v2 += vel[i] * vel[i];
        acc[i].a2 += accel[i] * accel[i];
      }
    }
    const char* names[4] = {"platform forward speed", "platform yaw rate", "turret rate theta1_dot",
                            "pitch rate theta2_dot"};
    const char* units[4] = {"m/s", "rad/s", "rad/s", "rad/s"};
    // Noise level of each motion's smoothed velocity and acceleration (from the measurement
    // noise estimate of the wheel and joint rates and the kernel's noise gains): a motion
    // counts as excited when it stands out of its noise.
    const std::array<double, 7>& ns = result.equations.noise_std;
    const double wheels = std::hypot(ns[3], ns[4]);
    const double motion_noise[4] = {r / 2 * wheels, r / (2 * b) * wheels, ns[5], ns[6]};
    for (int i = 0; i < 4; ++i) {
      MotionExcitation e;
      e.name = names[i];
      e.unit = units[i];
      e.rms_velocity = std::sqrt(acc[i].v2 / static_cast<double>(eq.size()));
      e.rms_acceleration = std::sqrt(acc[i].a2 / static_cast<double>(eq.size()));
      e.moving = e.rms_velocity >
                     std::max(1e-9, 5.0 * motion_noise[i] * result.equations.value_noise_gain) ||
                 e.rms_acceleration >
                     std::max(1e-9, 5.0 * motion_noise[i] * result.equations.derivative_noise_gain);
      result.excitation.push_back(e);
    }
  }

  // Scales: |prior|, or for friction (prior 0) the mean diagonal inertia of the coordinate
  // times 1 s⁻¹ (viscous) or 1 s⁻² (Coulomb).
  Vec4<double> mean_inertia = Vec4<double>::Zero();
  for (const EquationSample& s : eq) {
    mean_inertia += ComputeReducedDynamics(prior.model, s.q, s.v).mass.diagonal();
  }
  mean_inertia /= static_cast<double>(eq.size());
  std::vector<double> scale(static_cast<std::size_t>(p)), lower(static_cast<std::size_t>(p));
  for (int j = 0; j < p; ++j) {
    const int idx = requested[static_cast<std::size_t>(j)];
    const double value = IdentificationParameterValue(prior, idx);
    double s = std::abs(value);
    if (!(s > 0.0)) {
      s = idx >= 12 ? mean_inertia[(idx - 12) % 4] : 1.0;
      if (!(s > 0.0)) s = 1.0;
    }
    scale[static_cast<std::size_t>(j)] = s;
    lower[static_cast<std::size_t>(j)] = IsStrictlyPositiveParameter(idx) ? 1e-6 : 0.0;
  }

  // Pass 1: everything free, coordinates normalized by the RMS of the measured quantity.
  EquationContext ctx1;
  ctx1.fixed = prior;
  ctx1.free = requested;
  ctx1.scale = scale;
  ctx1.data = &result.equations.data;
  ctx1.coulomb_velocity = options.coulomb_velocity;
  ctx1.kinematics = kinematics;
  {
    std::array<double, 7> ss{};
    for (const EquationSample& s : eq) {
      for (int i = 0; i < 4; ++i) ss[static_cast<std::size_t>(i)] += s.tau[i] * s.tau[i];
      for (int i = 0; i < 3; ++i)
        ss[static_cast<std::size_t>(4 + i)] += s.platform_rate[i] * s.platform_rate[i];
    }
    for (int i = 0; i < 7; ++i) {
      const double rms =
          std::sqrt(ss[static_cast<std::size_t>(i)] / static_cast<double>(eq.size()));
      ctx1.weight[static_cast<std::size_t>(i)] = rms > 0.0 ? 1.0 / rms : 1.0;
    }
  }
  std::vector<double> x0(static_cast<std::size_t>(p));
  for (int j = 0; j < p; ++j) {
    x0[static_cast<std::size_t>(j)] =
        std::max(lower[static_cast<std::size_t>(j)],
                 IdentificationParameterValue(prior, requested[static_cast<std::size_t>(j)]) /
                     scale[static_cast<std::size_t>(j)]);
  }
  EquationContext ctx_unweighted = ctx1;
  ctx_unweighted.weight.fill(1.0);
  const Regressor full = ComputeRegressor(eq, ctx_unweighted, x0, options.threads);
  result.affine_regressor = full.affine;
  EquationProblem pass1(eq, ctx1, full.affine ? &full : nullptr, x0, lower, LossSpec{});
  result.ceres.push_back(
      SolveProblem(pass1.problem(), DefaultSolverOptions(options.max_iterations, options.threads),
                   "equation-error pass 1 (all requested parameters, unwhitened)", p));

  // Whitening from the pass-1 residuals.
  Eigen::MatrixXd J;
  Eigen::VectorXd r1;
  EvaluateDense(pass1.problem(), options.threads, &J, &r1);
  std::array<double, 7> sigma{};
  {
    std::vector<std::vector<double>> comp(static_cast<std::size_t>(m));
    for (std::size_t k = 0; k < eq.size(); ++k) {
      for (int i = 0; i < m; ++i) {
        comp[static_cast<std::size_t>(i)].push_back(
            r1[static_cast<Eigen::Index>(k * static_cast<std::size_t>(m)) + i] /
            ctx1.weight[static_cast<std::size_t>(i)]);
      }
    }
    for (int i = 0; i < m; ++i) {
      const std::vector<double>& c = comp[static_cast<std::size_t>(i)];
      double s = options.loss.kind == LossKind::kNone ? Rms(c) : RobustScale(c);
      // Floors: relative (round-off of the measured quantity) and absolute (no torque is
      // measured better than 1e-6 N m, no rate better than 1e-9), so that exactly-fitting data
      // (noise-free, or a robot at rest) do not fake infinite information.
      const double floor =
          std::max(1e-12 / ctx1.weight[static_cast<std::size_t>(i)], i < 4 ? 1e-6 : 1e-9);
      if (!(s > floor)) s = std::max(Rms(c), floor);
      sigma[static_cast<std::size_t>(i)] = s;
    }
  }
  // Whitened, scaled Jacobian of all requested parameters at the pass-1 solution.
  for (Eigen::Index row = 0; row < J.rows(); ++row) {
    const std::size_t i = static_cast<std::size_t>(row % m);
    J.row(row) *= 1.0 / (ctx1.weight[i] * sigma[i]);
  }
  double sigma2_analysis = 0.0;
  for (Eigen::Index row = 0; row < r1.size(); ++row) {
    const std::size_t i = static_cast<std::size_t>(row % m);
    const double rw = r1[row] / (ctx1.weight[i] * sigma[i]);
    sigma2_analysis += rw * rw;
  }
  sigma2_analysis /= std::max<double>(1.0, static_cast<double>(r1.size()) - p);
  // The whitened residuals have unit variance by construction, except when σ_i sits on its
  // floor (a fit better than the floor: noise-free data) or outliers inflate the RMS of a
  // MAD-whitened fit; in both cases the floor / the robust scale is the noise level to judge by.
  sigma2_analysis = options.loss.kind == LossKind::kNone ? std::max(sigma2_analysis, 1.0) : 1.0;

  // Errors in variables: the same Jacobian from a copy of the log with fresh noise of the
  // estimated measurement-noise level on φ, θ1, θ2 and v; the difference is the noise part of
  // the regressor (identifiability.h, step 3b).
  Eigen::MatrixXd noise_jacobian;
  {
    IdentificationLog noisy = log;
    const std::array<double, 7>& ns = result.equations.noise_std;
    const std::uint64_t key = Mix64(0x6569762d6e6f6973ULL);  // "eiv-nois"
    std::uint64_t n = 0;
    for (LogSample& sample : noisy.samples) {
      for (int a = 0; a < 3; ++a)
        sample.q[2 + a] += ns[static_cast<std::size_t>(a)] * CounterNormal(key, n++);
      for (int i = 0; i < 4; ++i)
        sample.v[i] += ns[static_cast<std::size_t>(3 + i)] * CounterNormal(key, n++);
    }
    const EquationSampleSet perturbed =
        BuildEquationSamples(noisy, options.differentiator, options.coulomb_velocity);
    EquationContext ctxn = ctx1;
    ctxn.data = &perturbed.data;
    if (full.affine && perturbed.data.equations.size() == eq.size()) {
      ctxn.weight.fill(1.0);
      const Regressor rn =
          ComputeRegressor(perturbed.data.equations, ctxn, pass1.values(), options.threads);
      noise_jacobian.resize(static_cast<Eigen::Index>(eq.size()) * m, p);
      for (Eigen::Index row = 0; row < noise_jacobian.rows(); ++row) {
        const double w = ctx1.weight[static_cast<std::size_t>(row % m)];
        for (int j = 0; j < p; ++j) {
          noise_jacobian(row, j) =
              w * rn.A[static_cast<std::size_t>(row) * static_cast<std::size_t>(p) +
                       static_cast<std::size_t>(j)];
        }
      }
    } else {
      EquationProblem pn(perturbed.data.equations, ctxn, nullptr, pass1.values(), lower,
                         LossSpec{});
      EvaluateDense(pn.problem(), options.threads, &noise_jacobian, nullptr);
    }
    if (noise_jacobian.rows() == J.rows()) {
      for (Eigen::Index row = 0; row < noise_jacobian.rows(); ++row) {
        const std::size_t i = static_cast<std::size_t>(row % m);
        noise_jacobian.row(row) *= 1.0 / (ctx1.weight[i] * sigma[i]);
      }
      noise_jacobian -= J;
    } else {
      noise_jacobian.resize(0, 0);
    }
  }

  // Identifiability.
  result.identifiability =
      AnalyzeIdentifiability(J, sigma2_analysis, options.identifiability,
                             noise_jacobian.rows() == J.rows() ? &noise_jacobian : nullptr);
  const IdentifiabilityAnalysis& ia = result.identifiability;
  const IdentifiedParameters<double> pass1_params = pass1.Parameters();
  for (int j = 0; j < p; ++j) {
    ParameterEstimate e;
    e.index = requested[static_cast<std::size_t>(j)];
    e.name = std::string(kIdentificationParameterNames[static_cast<std::size_t>(e.index)]);
    e.prior = IdentificationParameterValue(prior, e.index);
    e.scale = scale[static_cast<std::size_t>(j)];
    e.estimate = e.prior;
    e.std = kNaN;
    result.parameters.push_back(e);
  }
  result.identified = ia.base;
  if (ia.base.empty()) {
    std::ostringstream os;
    os << log.source << ": no requested parameter is identifiable from this log (";
    for (const MotionExcitation& e : result.excitation) {
      os << e.name << ": rms " << FormatNumber(e.rms_velocity) << " " << e.unit << "; ";
    }
    os << "does the robot move?)";
    throw InputError(os.str());
  }
  for (std::size_t k = 0; k < ia.dependent.size(); ++k) {
    ParameterEstimate& e = result.parameters[static_cast<std::size_t>(ia.dependent[k])];
    e.status = EstimateStatus::kNotIdentifiable;
    std::ostringstream os;
    switch (ia.dependence[k]) {
      case DependenceKind::kNotExcited:
        os << "has no effect on the residuals of this log (not excited)";
        break;
      case DependenceKind::kLinearlyDependent: {
        std::vector<std::string> partners;
        for (std::size_t b = 0; b < ia.base.size(); ++b) {
          if (std::abs(ia.beta(static_cast<Eigen::Index>(b), static_cast<Eigen::Index>(k))) >
              1e-3) {
            partners.push_back(result.parameters[static_cast<std::size_t>(ia.base[b])].name);
          }
        }
        if (partners.empty()) {
          os << "is linearly dependent on the other parameters in this log";
        } else {
          os << "cannot be separated from ";
          for (std::size_t i = 0; i < partners.size(); ++i) os << (i ? ", " : "") << partners[i];
          os << " (only their combination acts on this log)";
        }
        break;
      }
      case DependenceKind::kNoiseDominated:
        os << "is not excited above the measurement noise: "
           << Percent(ia.noise_fraction[static_cast<std::size_t>(ia.dependent[k])])
           << " of its regressor is noise (errors in variables would shrink its estimate "
              "towards 0; the limit is "
           << Percent(options.identifiability.max_noise_fraction) << ")";
        break;
      case DependenceKind::kPoorlyExcited:
        os << "is poorly excited: identified together with the others its standard deviation "
              "would be "
           << Percent(ia.dependent_scaled_std[k]) << " of its scale " << FormatNumber(e.scale)
           << " (the limit is " << Percent(options.identifiability.max_scaled_std) << ")";
        break;
    }
    os << "; held at the prior value " << FormatNumber(e.prior);
    e.reason = os.str();
    result.warnings.push_back(e.name + " is not identifiable from this log: " + e.reason);
  }
  for (const MotionExcitation& e : result.excitation) {
    if (!e.moving) {
      result.warnings.push_back(
          "the log does not excite the " + e.name + " (rms " + FormatNumber(e.rms_velocity) + " " +
          e.unit + ", rms acceleration " + FormatNumber(e.rms_acceleration) + " " + e.unit + "/s)");
    }
  }
  if (options.strict) {
    // What the log failed to excite. Not counted: m1 next to m0, which no log can separate
    // (both masses act only at C; the model sees m0 + m1), so --strict works with the default
    // parameter list.
    bool has_m0 = false;
    for (const ParameterEstimate& e : result.parameters) has_m0 = has_m0 || e.name == "m0";
    std::ostringstream os;
    int failures = 0;
    for (std::size_t k = 0; k < ia.dependent.size(); ++k) {
      const ParameterEstimate& e = result.parameters[static_cast<std::size_t>(ia.dependent[k])];
      if (e.name == "m1" && has_m0 && ia.dependence[k] == DependenceKind::kLinearlyDependent) {
        continue;
      }
      os << (failures++ ? "; " : "") << e.name << " " << e.reason;
    }
    if (failures > 0) throw InputError(log.source + ": --strict: " + os.str());
  }

  // Pass 2: base parameters free, dependent ones at their prior values, whitened, robust.
  EquationContext ctx2;
  ctx2.fixed = prior;
  ctx2.data = &result.equations.data;
  ctx2.coulomb_velocity = options.coulomb_velocity;
  ctx2.kinematics = kinematics;
  for (int i = 0; i < 7; ++i)
    ctx2.weight[static_cast<std::size_t>(i)] =
        1.0 / std::max(sigma[static_cast<std::size_t>(i)], 1e-300);
  std::vector<double> x2, lower2;
  for (int col : ia.base) {
    ctx2.free.push_back(requested[static_cast<std::size_t>(col)]);
    ctx2.scale.push_back(scale[static_cast<std::size_t>(col)]);
    x2.push_back(pass1.values()[static_cast<std::size_t>(col)]);
    lower2.push_back(lower[static_cast<std::size_t>(col)]);
  }
  const int pb = static_cast<int>(ctx2.free.size());
  Regressor subset;
  if (full.affine) {
    std::vector<double> x_all(static_cast<std::size_t>(p));
    for (int j = 0; j < p; ++j) {
      x_all[static_cast<std::size_t>(j)] =
          IdentificationParameterValue(prior, requested[static_cast<std::size_t>(j)]) /
          scale[static_cast<std::size_t>(j)];
    }
    subset = SubsetRegressor(full, ia.base, x_all);
  }
  EquationProblem pass2(eq, ctx2, full.affine ? &subset : nullptr, x2, lower2, options.loss);
  result.ceres.push_back(
      SolveProblem(pass2.problem(), DefaultSolverOptions(options.max_iterations, options.threads),
                   "equation-error pass 2 (identifiable parameters, whitened, loss " +
                       options.loss.ToString() + ")",
                   pb));
  result.estimate = pass2.Parameters();
  (void)pass1_params;

  // Residual variance factor with the robust weights ρ'(s).
  Eigen::VectorXd r2;
  EvaluateDense(pass2.problem(), options.threads, nullptr, &r2);
  double num = 0.0, den = 0.0;
  for (std::size_t k = 0; k < eq.size(); ++k) {
    const double s =
        r2.segment(static_cast<Eigen::Index>(k * static_cast<std::size_t>(m)), m).squaredNorm();
    double w = 1.0;
    if (pass2.loss() != nullptr) {
      double rho[3];
      pass2.loss()->Evaluate(s, rho);
      w = rho[1];
    }
    if (w < 0.5) ++result.num_downweighted;
    num += w * s;
    den += w * m;
  }
  result.residual_variance_factor = num / std::max(1.0, den - pb);

  // Covariance (pseudo-inverse, rank-deficiency safe) scaled by σ̂².
  {
    ceres::Covariance::Options co;
    co.algorithm_type = ceres::DENSE_SVD;
    co.null_space_rank = -1;
    co.min_reciprocal_condition_number = 1e-14;
    co.num_threads = std::max(1, options.threads);
    co.apply_loss_function = true;
    ceres::Covariance covariance(co);
    std::vector<std::pair<const double*, const double*>> blocks = {{pass2.x(), pass2.x()}};
    Eigen::MatrixXd cov = Eigen::MatrixXd::Constant(pb, pb, kNaN);
    if (covariance.Compute(blocks, pass2.problem())) {
      covariance.GetCovarianceMatrixInTangentSpace({pass2.x()}, cov.data());
    } else {
      result.warnings.push_back("ceres::Covariance failed; standard deviations are unavailable");
    }
    result.covariance_iid_unscaled = cov;
    result.covariance = Eigen::MatrixXd(pb, pb);
    for (int a = 0; a < pb; ++a) {
      for (int b = 0; b < pb; ++b) {
        result.covariance(a, b) = result.residual_variance_factor * cov(a, b) *
                                  ctx2.scale[static_cast<std::size_t>(a)] *
                                  ctx2.scale[static_cast<std::size_t>(b)];
      }
    }
    result.correlation = Eigen::MatrixXd(pb, pb);
    for (int a = 0; a < pb; ++a) {
      for (int b = 0; b < pb; ++b) {
        const double d = std::sqrt(result.covariance(a, a) * result.covariance(b, b));
        result.correlation(a, b) = d > 0.0 ? result.covariance(a, b) / d : (a == b ? 1.0 : 0.0);
      }
    }
  }
  for (int b = 0; b < pb; ++b) {
    ParameterEstimate& e =
        result.parameters[static_cast<std::size_t>(ia.base[static_cast<std::size_t>(b)])];
    e.estimate = IdentificationParameterValue(result.estimate, e.index);
    e.std = std::sqrt(std::max(0.0, result.covariance(b, b)));
    e.at_bound = pass2.values()[static_cast<std::size_t>(b)] <=
                 lower2[static_cast<std::size_t>(b)] * (1.0 + 1e-9) + 1e-15;
    if (e.at_bound) {
      result.warnings.push_back(
          e.name + " = " + FormatNumber(e.estimate) +
          " sits on its lower bound (the unconstrained fit would go below it: the true "
          "value is at or near the bound, or the model is wrong); its std is not meaningful");
    }
  }

  for (int b : ia.base) {
    const double f = ia.noise_fraction[static_cast<std::size_t>(b)];
    if (f > 0.005) {
      result.warnings.push_back(
          result.parameters[static_cast<std::size_t>(b)].name + ": about " + Percent(f) +
          " of its regressor is measurement noise; the estimate may be biased towards 0 by about "
          "as much (errors in variables); a longer --window reduces it");
    }
  }

  // Combinations the base estimates stand for.
  for (std::size_t b = 0; b < ia.base.size(); ++b) {
    IdentifiedCombination c;
    const ParameterEstimate& eb = result.parameters[static_cast<std::size_t>(ia.base[b])];
    c.terms.push_back({eb.index, 1.0});
    c.value = eb.estimate;
    for (std::size_t k = 0; k < ia.dependent.size(); ++k) {
      const double beta = ia.beta(static_cast<Eigen::Index>(b), static_cast<Eigen::Index>(k));
      if (!(std::abs(beta) > 1e-3)) continue;
      const ParameterEstimate& ed = result.parameters[static_cast<std::size_t>(ia.dependent[k])];
      const double coef = beta * eb.scale / ed.scale;
      c.terms.push_back({ed.index, coef});
      c.value += coef * ed.prior;
    }
    if (c.terms.size() < 2) continue;
    c.expression = CombinationExpression(c.terms);
    c.std = eb.std;
    result.combinations.push_back(c);
  }

  identification_internal::ComputeEquationFit(options, sigma, &result);
  for (const CoordinateFit& f : result.fit) {
    // (Not for residuals at the round-off level of noise-free data.)
    if (std::abs(f.lag1_autocorrelation) > 0.5 && std::isfinite(f.r2) && 1.0 - f.r2 > 1e-10) {
      result.warnings.push_back(
          "the equation errors of " + f.name + " are correlated (lag-1 autocorrelation " +
          FormatNumber(std::round(f.lag1_autocorrelation * 1000) / 1000) +
          "): model error or unmodelled dynamics; the standard deviations may be optimistic");
    }
  }
  for (const CeresRunSummary& s : result.ceres) {
    if (!s.usable) result.warnings.push_back("Ceres (" + s.stage + "): " + s.message);
  }

  if (options.method == IdentificationMethod::kOutputError) {
    identification_internal::RefineByOutputError(log, options, &result);
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return result;
}

}  // namespace adrc
