#include "optim/identification/equation_error.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "optim/identification/ceres_support.h"
#include "optim/identification/coordinate_fit.h"
#include "src/sim/counter_random.h"

namespace adrc {

namespace {

using identification_internal::ComputeRegressor;
using identification_internal::DefaultSolverOptions;
using identification_internal::EquationContext;
using identification_internal::EquationProblem;
using identification_internal::EvaluateDense;
using identification_internal::Regressor;
using identification_internal::SolveProblem;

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

// Pass 1's weights: 1 / RMS of the measured torque (and platform rate) per coordinate.
std::array<double, 7> NormalizationWeights(const std::vector<EquationSample>& eq) {
  std::array<double, 7> ss{}, weight{};
  for (const EquationSample& s : eq) {
    for (int i = 0; i < 4; ++i) ss[static_cast<std::size_t>(i)] += s.tau[i] * s.tau[i];
    for (int i = 0; i < 3; ++i)
      ss[static_cast<std::size_t>(4 + i)] += s.platform_rate[i] * s.platform_rate[i];
  }
  for (int i = 0; i < 7; ++i) {
    const double rms = std::sqrt(ss[static_cast<std::size_t>(i)] / static_cast<double>(eq.size()));
    weight[static_cast<std::size_t>(i)] = rms > 0.0 ? 1.0 / rms : 1.0;
  }
  return weight;
}

// σ_i of the pass-1 residuals r1 (weighted by `weight`, m per equation): RMS without a robust
// loss, 1.4826 · MAD with one, floored.
std::array<double, 7> ResidualStd(const Eigen::VectorXd& r1, int m,
                                  const std::array<double, 7>& weight, const LossSpec& loss) {
  const std::size_t n = static_cast<std::size_t>(r1.size()) / static_cast<std::size_t>(m);
  std::vector<std::vector<double>> comp(static_cast<std::size_t>(m));
  for (std::size_t k = 0; k < n; ++k) {
    for (int i = 0; i < m; ++i) {
      comp[static_cast<std::size_t>(i)].push_back(
          r1[static_cast<Eigen::Index>(k * static_cast<std::size_t>(m)) + i] /
          weight[static_cast<std::size_t>(i)]);
    }
  }
  std::array<double, 7> sigma{};
  for (int i = 0; i < m; ++i) {
    const std::vector<double>& c = comp[static_cast<std::size_t>(i)];
    double s = loss.kind == LossKind::kNone ? Rms(c) : RobustScale(c);
    // Floors: relative (round-off of the measured quantity) and absolute (no torque is
    // measured better than 1e-6 N m, no rate better than 1e-9), so that exactly-fitting data
    // (noise-free, or a robot at rest) do not fake infinite information.
    const double floor = std::max(1e-12 / weight[static_cast<std::size_t>(i)], i < 4 ? 1e-6 : 1e-9);
    if (!(s > floor)) s = std::max(Rms(c), floor);
    sigma[static_cast<std::size_t>(i)] = s;
  }
  return sigma;
}

// Divides row i of J (coordinate i % m) by weight_i σ_i: weighted → whitened.
void WhitenRows(const std::array<double, 7>& weight, const std::array<double, 7>& sigma, int m,
                Eigen::MatrixXd* jacobian) {
  for (Eigen::Index row = 0; row < jacobian->rows(); ++row) {
    const std::size_t i = static_cast<std::size_t>(row % m);
    jacobian->row(row) *= 1.0 / (weight[i] * sigma[i]);
  }
}

// σ̂² of the whitened pass-1 residuals for the identifiability analysis.
double AnalysisVarianceFactor(const Eigen::VectorXd& r1, int m, int p,
                              const std::array<double, 7>& weight,
                              const std::array<double, 7>& sigma, const LossSpec& loss) {
  double sigma2 = 0.0;
  for (Eigen::Index row = 0; row < r1.size(); ++row) {
    const std::size_t i = static_cast<std::size_t>(row % m);
    const double rw = r1[row] / (weight[i] * sigma[i]);
    sigma2 += rw * rw;
  }
  sigma2 /= std::max<double>(1.0, static_cast<double>(r1.size()) - p);
  // The whitened residuals have unit variance by construction, except when σ_i sits on its
  // floor (a fit better than the floor: noise-free data) or outliers inflate the RMS of a
  // MAD-whitened fit; in both cases the floor / the robust scale is the noise level to judge by.
  return loss.kind == LossKind::kNone ? std::max(sigma2, 1.0) : 1.0;
}

// A copy of the log with fresh Gaussian noise of standard deviation `noise_std` on φ, θ1, θ2
// and the four rates (counter-based: the same copy every run).
IdentificationLog WithFreshNoise(const IdentificationLog& log,
                                 const std::array<double, 7>& noise_std) {
  IdentificationLog noisy = log;
  const std::uint64_t key = Mix64(0x6569762d6e6f6973ULL);  // "eiv-nois"
  std::uint64_t n = 0;
  for (LogSample& sample : noisy.samples) {
    for (int a = 0; a < 3; ++a)
      sample.q[2 + a] += noise_std[static_cast<std::size_t>(a)] * CounterNormal(key, n++);
    for (int i = 0; i < 4; ++i)
      sample.v[i] += noise_std[static_cast<std::size_t>(3 + i)] * CounterNormal(key, n++);
  }
  return noisy;
}

}  // namespace

ParameterScaling ScaleParameters(const EquationData& data,
                                 const IdentifiedParameters<double>& prior,
                                 const std::vector<int>& requested) {
  const std::vector<EquationSample>& eq = data.equations;
  Vec4<double> mean_inertia = Vec4<double>::Zero();
  for (const EquationSample& s : eq) {
    mean_inertia += ComputeReducedDynamics(prior.model, s.q, s.v).mass.diagonal();
  }
  mean_inertia /= static_cast<double>(eq.size());
  ParameterScaling out;
  out.indices = requested;
  for (int idx : requested) {
    double s = std::abs(IdentificationParameterValue(prior, idx));
    if (!(s > 0.0)) {
      s = idx >= 12 ? mean_inertia[(idx - 12) % 4] : 1.0;
      if (!(s > 0.0)) s = 1.0;
    }
    out.scale.push_back(s);
    out.lower.push_back(IsStrictlyPositiveParameter(idx) ? 1e-6 : 0.0);
  }
  return out;
}

EquationErrorPass1 SolveEquationErrorPass1(const EquationData& data,
                                           const IdentifiedParameters<double>& prior,
                                           const ParameterScaling& scaling, bool kinematics,
                                           const IdentificationOptions& options) {
  const std::vector<EquationSample>& eq = data.equations;
  const int p = static_cast<int>(scaling.indices.size());
  EquationErrorPass1 out;
  EquationContext& ctx = out.context;
  ctx.fixed = prior;
  ctx.free = scaling.indices;
  ctx.scale = scaling.scale;
  ctx.data = &data;
  ctx.coulomb_velocity = options.coulomb_velocity;
  ctx.kinematics = kinematics;
  ctx.weight = NormalizationWeights(eq);
  std::vector<double> x0(static_cast<std::size_t>(p));
  for (std::size_t j = 0; j < x0.size(); ++j) {
    x0[j] = std::max(scaling.lower[j],
                     IdentificationParameterValue(prior, scaling.indices[j]) / scaling.scale[j]);
  }
  EquationContext unweighted = ctx;
  unweighted.weight.fill(1.0);
  out.regressor = ComputeRegressor(eq, unweighted, x0, options.threads);
  EquationProblem pass1(eq, ctx, out.regressor.affine ? &out.regressor : nullptr, x0, scaling.lower,
                        LossSpec{});
  out.summary =
      SolveProblem(pass1.problem(), DefaultSolverOptions(options.max_iterations, options.threads),
                   "equation-error pass 1 (all requested parameters, unwhitened)", p);
  out.x = pass1.values();
  Eigen::VectorXd r1;
  EvaluateDense(pass1.problem(), options.threads, &out.jacobian, &r1);
  const int m = ctx.components();
  out.sigma = ResidualStd(r1, m, ctx.weight, options.loss);
  WhitenRows(ctx.weight, out.sigma, m, &out.jacobian);
  out.sigma2 = AnalysisVarianceFactor(r1, m, p, ctx.weight, out.sigma, options.loss);
  return out;
}

Eigen::MatrixXd NoiseJacobian(const IdentificationLog& log, const EquationSampleSet& equations,
                              const EquationErrorPass1& pass1, const ParameterScaling& scaling,
                              const IdentificationOptions& options) {
  const EquationSampleSet perturbed = BuildEquationSamples(
      WithFreshNoise(log, equations.noise_std), options.differentiator, options.coulomb_velocity);
  const std::size_t num_equations = equations.data.equations.size();
  const int m = pass1.context.components();
  const int p = static_cast<int>(scaling.indices.size());
  EquationContext ctx = pass1.context;
  ctx.data = &perturbed.data;
  Eigen::MatrixXd noise;
  if (pass1.regressor.affine && perturbed.data.equations.size() == num_equations) {
    ctx.weight.fill(1.0);
    const Regressor rn = ComputeRegressor(perturbed.data.equations, ctx, pass1.x, options.threads);
    noise.resize(static_cast<Eigen::Index>(num_equations) * m, p);
    for (Eigen::Index row = 0; row < noise.rows(); ++row) {
      const double w = pass1.context.weight[static_cast<std::size_t>(row % m)];
      for (int j = 0; j < p; ++j) {
        noise(row, j) = w * rn.A[static_cast<std::size_t>(row) * static_cast<std::size_t>(p) +
                                 static_cast<std::size_t>(j)];
      }
    }
  } else {
    EquationProblem pn(perturbed.data.equations, ctx, nullptr, pass1.x, scaling.lower, LossSpec{});
    EvaluateDense(pn.problem(), options.threads, &noise, nullptr);
  }
  if (noise.rows() != pass1.jacobian.rows()) return Eigen::MatrixXd();
  WhitenRows(pass1.context.weight, pass1.sigma, m, &noise);
  noise -= pass1.jacobian;
  return noise;
}

namespace {

// σ̂² = Σ_k ρ'(s_k) s_k / (Σ_k ρ'(s_k) m − p), s_k = ‖r_k‖² of the whitened residuals; counts
// the equations with ρ' < 0.5.
double RobustVarianceFactor(EquationProblem* problem, int m, int p, int threads,
                            std::size_t* downweighted) {
  Eigen::VectorXd r;
  EvaluateDense(problem->problem(), threads, nullptr, &r);
  const std::size_t n = static_cast<std::size_t>(r.size()) / static_cast<std::size_t>(m);
  double num = 0.0, den = 0.0;
  *downweighted = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double s =
        r.segment(static_cast<Eigen::Index>(k * static_cast<std::size_t>(m)), m).squaredNorm();
    double w = 1.0;
    if (problem->loss() != nullptr) {
      double rho[3];
      problem->loss()->Evaluate(s, rho);
      w = rho[1];
    }
    if (w < 0.5) ++*downweighted;
    num += w * s;
    den += w * m;
  }
  return num / std::max(1.0, den - p);
}

// Covariance of pass 2 (pseudo-inverse, rank-deficiency safe), with the loss applied.
bool PseudoInverseCovariance(EquationProblem* problem, int p, int threads,
                             Eigen::MatrixXd* unscaled) {
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  co.null_space_rank = -1;
  co.min_reciprocal_condition_number = 1e-14;
  co.num_threads = std::max(1, threads);
  co.apply_loss_function = true;
  return identification_internal::BlockCovariance(problem->problem(), problem->x(), p, co,
                                                  unscaled);
}

}  // namespace

EquationErrorPass2 SolveEquationErrorPass2(const EquationData& data,
                                           const IdentifiedParameters<double>& prior,
                                           const ParameterScaling& scaling,
                                           const EquationErrorPass1& pass1,
                                           const std::vector<int>& base,
                                           const IdentificationOptions& options) {
  EquationErrorPass2 out;
  EquationContext ctx = pass1.context;
  ctx.fixed = prior;
  ctx.data = &data;
  ctx.free.clear();
  ctx.scale.clear();
  for (int i = 0; i < 7; ++i) {
    ctx.weight[static_cast<std::size_t>(i)] =
        1.0 / std::max(pass1.sigma[static_cast<std::size_t>(i)], 1e-300);
  }
  for (int col : base) {
    const std::size_t c = static_cast<std::size_t>(col);
    ctx.free.push_back(scaling.indices[c]);
    ctx.scale.push_back(scaling.scale[c]);
    out.x.push_back(pass1.x[c]);
    out.lower.push_back(scaling.lower[c]);
  }
  const int pb = static_cast<int>(ctx.free.size());
  Regressor subset;
  if (pass1.regressor.affine) {
    std::vector<double> x_all;
    for (std::size_t j = 0; j < scaling.indices.size(); ++j) {
      x_all.push_back(IdentificationParameterValue(prior, scaling.indices[j]) / scaling.scale[j]);
    }
    subset = identification_internal::SubsetRegressor(pass1.regressor, base, x_all);
  }
  EquationProblem pass2(data.equations, ctx, pass1.regressor.affine ? &subset : nullptr, out.x,
                        out.lower, options.loss);
  out.summary =
      SolveProblem(pass2.problem(), DefaultSolverOptions(options.max_iterations, options.threads),
                   "equation-error pass 2 (identifiable parameters, whitened, loss " +
                       options.loss.ToString() + ")",
                   pb);
  out.estimate = pass2.Parameters();
  out.x = pass2.values();
  out.residual_variance_factor =
      RobustVarianceFactor(&pass2, ctx.components(), pb, options.threads, &out.num_downweighted);
  Eigen::MatrixXd unscaled;
  out.covariance_computed = PseudoInverseCovariance(&pass2, pb, options.threads, &unscaled);
  out.covariance = ScaleCovariance(unscaled, out.residual_variance_factor, ctx.scale);
  return out;
}

std::vector<CoordinateFit> EquationFit(const EquationData& data,
                                       const IdentifiedParameters<double>& estimate,
                                       bool kinematics, const std::array<double, 7>& whitening_std,
                                       std::vector<Vec4<double>>* predicted_torque) {
  const int components = kinematics ? 7 : 4;
  predicted_torque->clear();
  predicted_torque->reserve(data.equations.size());
  std::vector<std::vector<double>> res(static_cast<std::size_t>(components)),
      meas(static_cast<std::size_t>(components));
  for (const EquationSample& s : data.equations) {
    const Vec4<double> pred = PredictedTorque(estimate, data, s);
    predicted_torque->push_back(pred);
    for (int i = 0; i < 4; ++i) {
      res[static_cast<std::size_t>(i)].push_back(pred[i] - s.tau[i]);
      meas[static_cast<std::size_t>(i)].push_back(s.tau[i]);
    }
    if (kinematics) {
      const Eigen::Vector3d k = KinematicsResidual(estimate.model, data, s);
      for (int i = 0; i < 3; ++i) {
        res[static_cast<std::size_t>(4 + i)].push_back(-k[i]);
        meas[static_cast<std::size_t>(4 + i)].push_back(s.platform_rate[i]);
      }
    }
  }
  static const char* kNames[7] = {"tau_l", "tau_r", "tau_1", "tau_2", "xdot_c", "ydot_c", "phidot"};
  static const char* kUnits[7] = {"N m", "N m", "N m", "N m", "m/s", "m/s", "rad/s"};
  std::vector<CoordinateFit> fit;
  for (std::size_t c = 0; c < static_cast<std::size_t>(components); ++c) {
    fit.push_back(SummarizeResiduals(kNames[c], kUnits[c], res[c], meas[c], whitening_std[c]));
  }
  return fit;
}

std::vector<Vec4<double>> EquationErrorResiduals(const EquationData& data,
                                                 const IdentifiedParameters<double>& params) {
  std::vector<Vec4<double>> out;
  out.reserve(data.equations.size());
  for (const EquationSample& e : data.equations) out.push_back(DynamicsResidual(params, data, e));
  return out;
}

}  // namespace adrc
