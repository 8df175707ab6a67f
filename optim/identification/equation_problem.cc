#include "optim/identification/equation_problem.h"

#include <ceres/dynamic_autodiff_cost_function.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "optim/identification/ceres_support.h"

namespace adrc::identification_internal {

namespace {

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

}  // namespace

namespace {

// The Jacobian φ_i (4 × p, row-major) and offset φ0_i of the model torque on every log interval
// that an equation uses, at x0.
void IntervalJacobians(const std::vector<EquationSample>& eq, const EquationContext& ctx,
                       const std::vector<double>& x0, std::vector<double>* phi,
                       std::vector<double>* phi0) {
  const EquationData& data = *ctx.data;
  const std::size_t n = data.intervals.size(), p = ctx.free.size();
  std::vector<char> used(n, 0);
  for (const EquationSample& e : eq) {
    for (int j = 0; j < e.count; ++j) used[e.first + static_cast<std::size_t>(j)] = 1;
  }
  phi->assign(n * 4 * p, 0.0);
  phi0->assign(n * 4, 0.0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      double r[4];
                      for (std::size_t i = range.begin(); i < range.end(); ++i) {
                        if (!used[i]) continue;
                        ceres::DynamicAutoDiffCostFunction<IntervalFunctor, 4> cost(
                            new IntervalFunctor{&data.intervals[i], &ctx});
                        cost.AddParameterBlock(static_cast<int>(p));
                        cost.SetNumResiduals(4);
                        const double* params[1] = {x0.data()};
                        double* jac[1] = {phi->data() + i * 4 * p};
                        cost.Evaluate(params, r, jac);
                        for (std::size_t c = 0; c < 4; ++c) {
                          double ax = 0.0;
                          for (std::size_t j = 0; j < p; ++j)
                            ax += (*phi)[(i * 4 + c) * p + j] * x0[j];
                          (*phi0)[i * 4 + c] = r[c] - ax;
                        }
                      }
                    });
}

// Without kinematic residuals: each equation's rows are the kernel-weighted sums of its
// intervals' Jacobians.
void KernelSumRegressor(const std::vector<EquationSample>& eq, const EquationContext& ctx,
                        const std::vector<double>& x0, Regressor* reg) {
  const EquationData& data = *ctx.data;
  const std::size_t p = static_cast<std::size_t>(reg->p);
  std::vector<double> phi, phi0;
  IntervalJacobians(eq, ctx, x0, &phi, &phi0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, eq.size(), 64),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t k = range.begin(); k < range.end(); ++k) {
                        const EquationSample& e = eq[k];
                        double* A = reg->A.data() + k * 4 * p;
                        double* c = reg->c.data() + k * 4;
                        for (int j = 0; j < e.count; ++j) {
                          const double w =
                              data.weights[e.weight_offset + static_cast<std::size_t>(j)];
                          const std::size_t i = e.first + static_cast<std::size_t>(j);
                          for (std::size_t a = 0; a < 4 * p; ++a) A[a] += w * phi[i * 4 * p + a];
                          for (std::size_t a = 0; a < 4; ++a) c[a] += w * phi0[i * 4 + a];
                        }
                        for (int a = 0; a < 4; ++a) c[a] -= e.tau[a];
                      }
                    });
}

// With kinematic residuals: autodiff of every whole equation at x0.
void PerEquationRegressor(const std::vector<EquationSample>& eq, const EquationContext& ctx,
                          const std::vector<double>& x0, Regressor* reg) {
  const std::size_t m = static_cast<std::size_t>(reg->m), p = static_cast<std::size_t>(reg->p);
  auto work = [&](std::size_t begin, std::size_t end) {
    std::unique_ptr<ceres::CostFunction> cost;
    std::vector<double> r(m);
    for (std::size_t k = begin; k < end; ++k) {
      cost.reset(MakeAutodiffEquationCost(&eq[k], &ctx));
      const double* params[1] = {x0.data()};
      double* jac[1] = {reg->A.data() + k * m * p};
      cost->Evaluate(params, r.data(), jac);
      for (std::size_t i = 0; i < m; ++i) {
        double ax = 0.0;
        for (std::size_t j = 0; j < p; ++j) ax += reg->A[(k * m + i) * p + j] * x0[j];
        reg->c[k * m + i] = r[i] - ax;
      }
    }
  };
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, eq.size(), 64),
      [&](const tbb::blocked_range<std::size_t>& range) { work(range.begin(), range.end()); });
}

// Whether the residual is affine in x: the regressor's prediction at a second point x1 matches
// autodiff on up to 16 equations to 1e-8 of the terms' magnitude.
bool IsAffine(const std::vector<EquationSample>& eq, const EquationContext& ctx,
              const std::vector<double>& x0, const Regressor& reg) {
  const std::size_t m = static_cast<std::size_t>(reg.m), p = static_cast<std::size_t>(reg.p);
  std::vector<double> x1(p);
  for (std::size_t j = 0; j < p; ++j) {
    x1[j] = x0[j] + 0.1 * (1.0 + std::abs(x0[j])) * ((j % 2) ? 1.0 : -1.0) *
                        (1.0 + 0.07 * static_cast<double>(j));
  }
  bool affine = true;
  const std::size_t checks = std::min<std::size_t>(16, eq.size());
  std::vector<double> r(m);
  for (std::size_t t = 0; t < checks && affine; ++t) {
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
      if (!(std::abs(pred - r[i]) <= 1e-8 * mag + 1e-300)) affine = false;
    }
  }
  return affine;
}

}  // namespace

Regressor ComputeRegressor(const std::vector<EquationSample>& eq, const EquationContext& ctx,
                           const std::vector<double>& x0, int threads) {
  Regressor reg;
  reg.m = ctx.components();
  reg.p = static_cast<int>(ctx.free.size());
  const std::size_t m = static_cast<std::size_t>(reg.m), p = static_cast<std::size_t>(reg.p);
  reg.A.assign(eq.size() * m * p, 0.0);
  reg.c.assign(eq.size() * m, 0.0);
  tbb::task_arena arena(std::max(1, threads));
  arena.execute([&] {
    if (!ctx.kinematics) {
      KernelSumRegressor(eq, ctx, x0, &reg);
    } else {
      PerEquationRegressor(eq, ctx, x0, &reg);
    }
  });
  reg.affine = IsAffine(eq, ctx, x0, reg);
  return reg;
}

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

EquationProblem::EquationProblem(const std::vector<EquationSample>& equations,
                                 const EquationContext& ctx, const Regressor* regressor,
                                 const std::vector<double>& x0, const std::vector<double>& lower,
                                 const LossSpec& loss)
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

}  // namespace adrc::identification_internal
