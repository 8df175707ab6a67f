#include "optim/identification/output_error.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>

#include "optim/identification/ceres_support.h"
#include "optim/identification/coordinate_fit.h"
#include "optim/identification/covariance.h"
#include "optim/identification/equation_error.h"
#include "optim/identification/identification_model.h"
#include "src/common/input_error.h"
#include "src/common/number_format.h"

namespace adrc {

namespace {

using identification_internal::DefaultSolverOptions;
using identification_internal::MakeLoss;
using identification_internal::PaddedSize;
using identification_internal::SolveProblem;

struct OutputContext {
  IdentifiedParameters<double> fixed;
  std::vector<int> free;
  std::vector<double> scale;
  std::array<double, 7> weight{};
  double coulomb_velocity = 0.01;
  bool linear_hold = false;
  const IdentificationLog* log = nullptr;
  const std::vector<Vec5<double>>* q = nullptr;  // unwrapped configurations
};

// The measured reduced state of sample k.
ReducedState<double> Measured(const OutputContext& ctx, std::size_t k) {
  ReducedState<double> z;
  z << (*ctx.q)[k][2], (*ctx.q)[k][3], (*ctx.q)[k][4], ctx.log->samples[k].v;
  return z;
}

// Simulates samples [begin, end) from z0 and writes the weighted residuals.
template <typename T>
void SimulateSegment(const OutputContext& ctx, const IdentifiedParameters<T>& p,
                     const ReducedState<T>& z0, std::size_t begin, std::size_t end, T* r) {
  ReducedState<T> z = z0;
  const IdentificationLog& log = *ctx.log;
  for (std::size_t k = begin; k < end; ++k) {
    if (k > begin) {
      const LogSample& a = log.samples[k - 1];
      const LogSample& b = log.samples[k];
      const Vec4<double>& tau1 = ctx.linear_hold ? b.tau : a.tau;
      const Vec2<double>& f1 = ctx.linear_hold ? b.force : a.force;
      ReducedRk4Step(p, b.t - a.t, a.tau, tau1, a.force, f1, ctx.coulomb_velocity, &z);
    }
    const ReducedState<double> m = Measured(ctx, k);
    for (int c = 0; c < 7; ++c) {
      r[(k - begin) * 7 + static_cast<std::size_t>(c)] =
          (z[c] - T(m[c])) * T(ctx.weight[static_cast<std::size_t>(c)]);
    }
  }
}

template <int N>
struct SegmentFunctor {
  const OutputContext* ctx;
  std::size_t begin, end;

  template <typename T>
  bool operator()(const T* x, const T* z0, T* r) const {
    const IdentifiedParameters<T> p = WithFreeParameters(ctx->fixed, ctx->free, ctx->scale, x);
    ReducedState<T> z;
    for (int i = 0; i < 7; ++i) z[i] = z0[i];
    SimulateSegment(*ctx, p, z, begin, end, r);
    return true;
  }
};

template <int N>
ceres::CostFunction* MakeSegmentCost(const OutputContext* ctx, std::size_t b, std::size_t e) {
  return new ceres::AutoDiffCostFunction<SegmentFunctor<N>, ceres::DYNAMIC, N, 7>(
      new SegmentFunctor<N>{ctx, b, e}, static_cast<int>(7 * (e - b)));
}

ceres::CostFunction* MakeSegmentCost(int n, const OutputContext* ctx, std::size_t b,
                                     std::size_t e) {
  switch (n) {
    case 4:
      return MakeSegmentCost<4>(ctx, b, e);
    case 8:
      return MakeSegmentCost<8>(ctx, b, e);
    case 12:
      return MakeSegmentCost<12>(ctx, b, e);
    case 16:
      return MakeSegmentCost<16>(ctx, b, e);
    default:
      return MakeSegmentCost<20>(ctx, b, e);
  }
}

struct Segment {
  std::size_t begin, end;
};

std::vector<Segment> CutSegments(const IdentificationLog& log, double duration) {
  const std::size_t n = std::max<std::size_t>(
      3, static_cast<std::size_t>(std::lround(duration / log.median_step)) + 1);
  std::vector<Segment> out;
  for (std::size_t s = 0; s < log.segment_starts.size(); ++s) {
    const std::size_t b = log.SegmentBegin(s), e = log.SegmentEnd(s);
    if (e - b < 3) continue;
    for (std::size_t k = b; k < e; k += n) {
      const std::size_t end = std::min(e, k + n);
      if (end - k < std::max<std::size_t>(3, n / 2) && !out.empty() && out.back().end == k) {
        out.back().end = end;  // merge a short tail into the previous segment
      } else if (end - k >= 3) {
        out.push_back({k, end});
      }
    }
  }
  return out;
}

// The free base parameters of the refinement (the equation-error base set) with their lower
// bounds, the rest fixed at the equation-error estimate.
OutputContext MakeOutputContext(const IdentificationLog& log, const std::vector<Vec5<double>>& q,
                                const IdentificationOptions& options,
                                const IdentificationResult& result, std::vector<double>* lower) {
  OutputContext ctx;
  ctx.fixed = result.estimate;
  ctx.coulomb_velocity = options.coulomb_velocity;
  ctx.linear_hold = options.differentiator.hold == InputHold::kLinear;
  ctx.log = &log;
  ctx.q = &q;
  for (int col : result.identified) {
    const ParameterEstimate& e = result.parameters[static_cast<std::size_t>(col)];
    ctx.free.push_back(e.index);
    ctx.scale.push_back(e.scale);
    lower->push_back(IsStrictlyPositiveParameter(e.index) ? 1e-6 : 0.0);
  }
  return ctx;
}

// The standard deviation of each measured channel over the log (1 where it is constant).
std::array<double, 7> ChannelSpread(const OutputContext& ctx) {
  const std::size_t n = ctx.log->size();
  std::array<double, 7> spread{};
  Eigen::Matrix<double, 7, 1> mean = Eigen::Matrix<double, 7, 1>::Zero(), sq = mean;
  for (std::size_t k = 0; k < n; ++k) {
    const ReducedState<double> z = Measured(ctx, k);
    mean += z;
    sq += z.cwiseProduct(z);
  }
  mean /= static_cast<double>(n);
  sq /= static_cast<double>(n);
  for (int c = 0; c < 7; ++c) {
    spread[static_cast<std::size_t>(c)] = std::sqrt(std::max(0.0, sq[c] - mean[c] * mean[c]));
    if (!(spread[static_cast<std::size_t>(c)] > 0.0)) spread[static_cast<std::size_t>(c)] = 1.0;
  }
  return spread;
}

// Pass 2's weights: 1 / the RMS of the pass-1 residuals per channel (floored at 1e-12 of the
// channel's spread).
void RewhitenByResiduals(const std::vector<Segment>& segments, const std::vector<double>& x,
                         const std::vector<std::array<double, 7>>& z0,
                         const std::array<double, 7>& spread, OutputContext* ctx) {
  std::array<double, 7> ss{};
  std::size_t count = 0;
  const IdentifiedParameters<double> params =
      WithFreeParameters(ctx->fixed, ctx->free, ctx->scale, x.data());
  std::vector<double> r;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    r.assign(7 * (segments[s].end - segments[s].begin), 0.0);
    ReducedState<double> z;
    for (int c = 0; c < 7; ++c) z[c] = z0[s][static_cast<std::size_t>(c)];
    SimulateSegment(*ctx, params, z, segments[s].begin, segments[s].end, r.data());
    for (std::size_t k = 0; k < r.size(); ++k) {
      const double u = r[k] / ctx->weight[k % 7];
      ss[k % 7] += u * u;
    }
    count += r.size() / 7;
  }
  for (int c = 0; c < 7; ++c) {
    const double rms = std::sqrt(ss[static_cast<std::size_t>(c)] / static_cast<double>(count));
    ctx->weight[static_cast<std::size_t>(c)] =
        1.0 / std::max(rms, 1e-12 * spread[static_cast<std::size_t>(c)]);
  }
}

// The unknowns of the multiple-shooting problem: x (padded to n, scaled units) and z0 per
// segment.
struct ShootingUnknowns {
  std::vector<double> x;
  std::vector<double> lower;
  std::vector<std::array<double, 7>> z0;
  int p = 0;  // free parameters
  int n = 0;  // padded size of x
};

// One multiple-shooting pass (1: no loss; 2: options.loss and the covariance into *covariance,
// false when ceres::Covariance fails); returns the solve's summary.
CeresRunSummary SolveShootingPass(int pass, const OutputContext& ctx,
                                  const std::vector<Segment>& segments,
                                  const IdentificationOptions& options, ShootingUnknowns* u,
                                  Eigen::MatrixXd* covariance, bool* covariance_ok,
                                  std::size_t* num_residuals) {
  std::vector<std::unique_ptr<ceres::LossFunction>> losses;  // outlives `problem`
  ceres::Problem::Options po;
  po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  problem.AddParameterBlock(u->x.data(), u->n);
  if (u->n > u->p) {
    std::vector<int> constant;
    for (int i = u->p; i < u->n; ++i) constant.push_back(i);
    problem.SetManifold(u->x.data(), new ceres::SubsetManifold(u->n, constant));
  }
  for (int i = 0; i < u->p; ++i)
    problem.SetParameterLowerBound(u->x.data(), i, u->lower[static_cast<std::size_t>(i)]);
  auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
  *num_residuals = 0;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const int size = static_cast<int>(7 * (segments[s].end - segments[s].begin));
    ceres::LossFunction* l = nullptr;
    if (pass == 2) {
      std::unique_ptr<ceres::LossFunction> loss = MakeLoss(options.loss, size);
      if (loss) {
        l = loss.get();
        losses.push_back(std::move(loss));
      }
    }
    problem.AddResidualBlock(MakeSegmentCost(u->n, &ctx, segments[s].begin, segments[s].end), l,
                             u->x.data(), u->z0[s].data());
    ordering->AddElementToGroup(u->z0[s].data(), 0);
    *num_residuals += static_cast<std::size_t>(size);
  }
  ordering->AddElementToGroup(u->x.data(), 1);
  ceres::Solver::Options so =
      DefaultSolverOptions(options.output_error_iterations, options.threads);
  so.linear_solver_type = ceres::DENSE_SCHUR;
  so.linear_solver_ordering = ordering;
  so.function_tolerance = 1e-10;
  const CeresRunSummary summary = SolveProblem(
      &problem, so,
      pass == 1 ? "output-error pass 1 (" + std::to_string(segments.size()) +
                      " segments, whitened by the noise estimate)"
                : "output-error pass 2 (re-whitened, loss " + options.loss.ToString() + ")",
      u->p + 7 * static_cast<int>(segments.size()));
  if (pass == 2) {
    ceres::Covariance::Options co;
    co.algorithm_type = ceres::SPARSE_QR;
    co.num_threads = std::max(1, options.threads);
    *covariance_ok =
        identification_internal::BlockCovariance(&problem, u->x.data(), u->p, co, covariance);
  }
  return summary;
}

// The refined estimates of the base parameters and the combinations they stand for.
void RecordRefinedEstimates(const IdentifiedParameters<double>& params, const ShootingUnknowns& u,
                            IdentificationResult* result) {
  for (int b = 0; b < u.p; ++b) {
    ParameterEstimate& e =
        result
            ->parameters[static_cast<std::size_t>(result->identified[static_cast<std::size_t>(b)])];
    e.estimate = IdentificationParameterValue(params, e.index);
    e.std = std::sqrt(std::max(0.0, result->covariance(b, b)));
    e.at_bound = u.x[static_cast<std::size_t>(b)] <=
                 u.lower[static_cast<std::size_t>(b)] * (1.0 + 1e-9) + 1e-15;
  }
  for (IdentifiedCombination& c : result->combinations) {
    c.value = 0.0;
    for (const CombinationTerm& t : c.terms) {
      c.value += t.coefficient * (t.index == c.terms.front().index
                                      ? IdentificationParameterValue(params, t.index)
                                      : IdentificationParameterValue(result->prior, t.index));
    }
    for (const ParameterEstimate& e : result->parameters) {
      if (e.index == c.terms.front().index) c.std = e.std;
    }
  }
}

// Residual statistics per measured channel of the simulated segments at `params`.
std::vector<CoordinateFit> OutputFit(const OutputContext& ctx,
                                     const IdentifiedParameters<double>& params,
                                     const std::vector<Segment>& segments,
                                     const std::vector<std::array<double, 7>>& z0) {
  static const char* kNames[7] = {"phi", "theta1", "theta2", "v_wl", "v_wr", "v_j1", "v_j2"};
  static const char* kUnits[7] = {"rad", "rad", "rad", "rad/s", "rad/s", "rad/s", "rad/s"};
  std::array<std::vector<double>, 7> res, meas;
  std::vector<double> r;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    r.assign(7 * (segments[s].end - segments[s].begin), 0.0);
    ReducedState<double> z;
    for (int c = 0; c < 7; ++c) z[c] = z0[s][static_cast<std::size_t>(c)];
    SimulateSegment(ctx, params, z, segments[s].begin, segments[s].end, r.data());
    for (std::size_t k = 0; k < r.size(); ++k) {
      res[k % 7].push_back(r[k] / ctx.weight[k % 7]);
      meas[k % 7].push_back(
          Measured(ctx, segments[s].begin + k / 7)[static_cast<Eigen::Index>(k % 7)]);
    }
  }
  std::vector<CoordinateFit> fit;
  for (std::size_t c = 0; c < 7; ++c) {
    fit.push_back(SummarizeResiduals(kNames[c], kUnits[c], res[c], meas[c], 1.0 / ctx.weight[c]));
  }
  return fit;
}

// The starting point: x at the equation-error estimate, z0 at the measured state.
ShootingUnknowns StartingPoint(const OutputContext& ctx, const std::vector<Segment>& segments,
                               const IdentifiedParameters<double>& estimate,
                               std::vector<double> lower) {
  ShootingUnknowns u;
  u.p = static_cast<int>(ctx.free.size());
  u.n = PaddedSize(u.p);
  u.lower = std::move(lower);
  u.x.assign(static_cast<std::size_t>(u.n), 0.0);
  for (std::size_t i = 0; i < ctx.free.size(); ++i) {
    u.x[i] = IdentificationParameterValue(estimate, ctx.free[i]) / ctx.scale[i];
  }
  u.z0.resize(segments.size());
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const ReducedState<double> z = Measured(ctx, segments[s].begin);
    for (int c = 0; c < 7; ++c) u.z0[s][static_cast<std::size_t>(c)] = z[c];
  }
  return u;
}

}  // namespace

void RefineByOutputError(const IdentificationLog& log, const IdentificationOptions& options,
                         IdentificationResult* result) {
  const std::vector<Segment> segments = CutSegments(log, options.segment_duration);
  if (segments.empty()) {
    throw InputError(log.source + ": too few samples for output error (segments of " +
                     FormatNumber(options.segment_duration) + " s)");
  }
  result->output_error_segments = segments.size();
  bool unwrapped = false;
  const std::vector<Vec5<double>> q = UnwrappedConfigurations(log, &unwrapped);
  std::vector<double> lower;
  OutputContext ctx = MakeOutputContext(log, q, options, *result, &lower);
  // Channel scales: the measurement-noise estimate, floored at 1e-6 of the channel's spread.
  const std::array<double, 7> spread = ChannelSpread(ctx);
  for (std::size_t c = 0; c < 7; ++c) {
    ctx.weight[c] = 1.0 / std::max(result->equations.noise_std[c], 1e-6 * spread[c]);
  }
  ShootingUnknowns u = StartingPoint(ctx, segments, result->estimate, std::move(lower));
  Eigen::MatrixXd unscaled;
  bool covariance_ok = false;
  std::size_t num_residuals = 0;
  result->ceres.push_back(
      SolveShootingPass(1, ctx, segments, options, &u, &unscaled, &covariance_ok, &num_residuals));
  RewhitenByResiduals(segments, u.x, u.z0, spread, &ctx);
  result->ceres.push_back(
      SolveShootingPass(2, ctx, segments, options, &u, &unscaled, &covariance_ok, &num_residuals));
  const double sigma2 = 2.0 * result->ceres.back().final_cost /
                        std::max(1.0, static_cast<double>(num_residuals) - u.p -
                                          7.0 * static_cast<double>(segments.size()));
  if (!covariance_ok) {
    result->warnings.push_back(
        "output error: ceres::Covariance (SPARSE_QR) failed (rank-deficient problem); "
        "standard deviations unavailable");
  }
  const ParameterCovariance cov = ScaleCovariance(unscaled, sigma2, ctx.scale);
  result->residual_variance_factor = sigma2;
  result->covariance = cov.covariance;
  result->correlation = cov.correlation;

  const IdentifiedParameters<double> params =
      WithFreeParameters(ctx.fixed, ctx.free, ctx.scale, u.x.data());
  result->estimate = params;
  RecordRefinedEstimates(params, u, result);
  result->output_fit = OutputFit(ctx, params, segments, u.z0);
  // Torque fit at the refined estimate (same whitening as the equation-error pass 2).
  std::array<double, 7> ee_sigma{};
  for (std::size_t i = 0; i < result->fit.size(); ++i) ee_sigma[i] = result->fit[i].whitening_std;
  result->fit = EquationFit(result->equations.data, result->estimate, result->kinematics, ee_sigma,
                            &result->predicted_torque);
}

}  // namespace adrc
