// Output-error refinement (see identifier.h): segmented multiple shooting with every segment's
// reduced initial state estimated, RK4 through ceres::Jet.

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "optim/identification/ceres_support.h"
#include "optim/identification/identification_model.h"
#include "src/common/input_error.h"
#include "src/common/number_format.h"

namespace adrc::identification_internal {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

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

  OutputContext ctx;
  ctx.fixed = result->estimate;
  ctx.coulomb_velocity = options.coulomb_velocity;
  ctx.linear_hold = options.differentiator.hold == InputHold::kLinear;
  ctx.log = &log;
  ctx.q = &q;
  std::vector<double> lower;
  for (int col : result->identified) {
    const ParameterEstimate& e = result->parameters[static_cast<std::size_t>(col)];
    ctx.free.push_back(e.index);
    ctx.scale.push_back(e.scale);
    lower.push_back(IsStrictlyPositiveParameter(e.index) ? 1e-6 : 0.0);
  }
  const int p = static_cast<int>(ctx.free.size());
  const int n = PaddedSize(p);

  // Channel scales: the measurement-noise estimate, floored at 1e-6 of the channel's spread.
  std::array<double, 7> spread{};
  {
    Eigen::Matrix<double, 7, 1> mean = Eigen::Matrix<double, 7, 1>::Zero(), sq = mean;
    for (std::size_t k = 0; k < log.size(); ++k) {
      const ReducedState<double> z = Measured(ctx, k);
      mean += z;
      sq += z.cwiseProduct(z);
    }
    mean /= static_cast<double>(log.size());
    sq /= static_cast<double>(log.size());
    for (int c = 0; c < 7; ++c) {
      spread[static_cast<std::size_t>(c)] = std::sqrt(std::max(0.0, sq[c] - mean[c] * mean[c]));
      if (!(spread[static_cast<std::size_t>(c)] > 0.0)) spread[static_cast<std::size_t>(c)] = 1.0;
    }
  }
  for (int c = 0; c < 7; ++c) {
    const double s = std::max(result->equations.noise_std[static_cast<std::size_t>(c)],
                              1e-6 * spread[static_cast<std::size_t>(c)]);
    ctx.weight[static_cast<std::size_t>(c)] = 1.0 / s;
  }

  std::vector<double> x(static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < p; ++i) {
    x[static_cast<std::size_t>(i)] =
        IdentificationParameterValue(result->estimate, ctx.free[static_cast<std::size_t>(i)]) /
        ctx.scale[static_cast<std::size_t>(i)];
  }
  std::vector<std::array<double, 7>> z0(segments.size());
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const ReducedState<double> z = Measured(ctx, segments[s].begin);
    for (int c = 0; c < 7; ++c) z0[s][static_cast<std::size_t>(c)] = z[c];
  }

  std::array<double, 7> sigma{};
  double sigma2 = 1.0;
  std::size_t num_residuals = 0;
  for (int pass = 1; pass <= 2; ++pass) {
    if (pass == 2) {
      // Re-whiten with the pass-1 residual RMS per channel.
      std::array<double, 7> ss{};
      std::size_t count = 0;
      const IdentifiedParameters<double> params =
          WithFreeParameters(ctx.fixed, ctx.free, ctx.scale, x.data());
      std::vector<double> r;
      for (std::size_t s = 0; s < segments.size(); ++s) {
        r.assign(7 * (segments[s].end - segments[s].begin), 0.0);
        ReducedState<double> z;
        for (int c = 0; c < 7; ++c) z[c] = z0[s][static_cast<std::size_t>(c)];
        SimulateSegment(ctx, params, z, segments[s].begin, segments[s].end, r.data());
        for (std::size_t k = 0; k < r.size(); ++k) {
          const double u = r[k] / ctx.weight[k % 7];
          ss[k % 7] += u * u;
        }
        count += r.size() / 7;
      }
      for (int c = 0; c < 7; ++c) {
        const double rms = std::sqrt(ss[static_cast<std::size_t>(c)] / static_cast<double>(count));
        ctx.weight[static_cast<std::size_t>(c)] =
            1.0 / std::max(rms, 1e-12 * spread[static_cast<std::size_t>(c)]);
      }
    }
    std::vector<std::unique_ptr<ceres::LossFunction>> losses;  // outlives `problem`
    ceres::Problem::Options po;
    po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(po);
    problem.AddParameterBlock(x.data(), n);
    if (n > p) {
      std::vector<int> constant;
      for (int i = p; i < n; ++i) constant.push_back(i);
      problem.SetManifold(x.data(), new ceres::SubsetManifold(n, constant));
    }
    for (int i = 0; i < p; ++i)
      problem.SetParameterLowerBound(x.data(), i, lower[static_cast<std::size_t>(i)]);
    auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
    num_residuals = 0;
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
      problem.AddResidualBlock(MakeSegmentCost(n, &ctx, segments[s].begin, segments[s].end), l,
                               x.data(), z0[s].data());
      ordering->AddElementToGroup(z0[s].data(), 0);
      num_residuals += static_cast<std::size_t>(size);
    }
    ordering->AddElementToGroup(x.data(), 1);
    ceres::Solver::Options so =
        DefaultSolverOptions(options.output_error_iterations, options.threads);
    so.linear_solver_type = ceres::DENSE_SCHUR;
    so.linear_solver_ordering = ordering;
    so.function_tolerance = 1e-10;
    result->ceres.push_back(SolveProblem(
        &problem, so,
        pass == 1 ? "output-error pass 1 (" + std::to_string(segments.size()) +
                        " segments, whitened by the noise estimate)"
                  : "output-error pass 2 (re-whitened, loss " + options.loss.ToString() + ")",
        p + 7 * static_cast<int>(segments.size())));
    if (pass == 2) {
      sigma2 = 2.0 * result->ceres.back().final_cost /
               std::max(1.0, static_cast<double>(num_residuals) - p -
                                 7.0 * static_cast<double>(segments.size()));
      ceres::Covariance::Options co;
      co.algorithm_type = ceres::SPARSE_QR;
      co.num_threads = std::max(1, options.threads);
      ceres::Covariance covariance(co);
      Eigen::MatrixXd cov = Eigen::MatrixXd::Constant(p, p, kNaN);
      const std::vector<std::pair<const double*, const double*>> blocks = {{x.data(), x.data()}};
      if (covariance.Compute(blocks, &problem)) {
        covariance.GetCovarianceMatrixInTangentSpace({x.data()}, cov.data());
      } else {
        result->warnings.push_back(
            "output error: ceres::Covariance (SPARSE_QR) failed (rank-deficient problem); "
            "standard deviations unavailable");
      }
      result->covariance_iid_unscaled = cov;
      result->residual_variance_factor = sigma2;
      result->covariance = Eigen::MatrixXd(p, p);
      for (int a = 0; a < p; ++a) {
        for (int b = 0; b < p; ++b) {
          result->covariance(a, b) = sigma2 * cov(a, b) * ctx.scale[static_cast<std::size_t>(a)] *
                                     ctx.scale[static_cast<std::size_t>(b)];
        }
      }
    }
  }
  for (int c = 0; c < 7; ++c)
    sigma[static_cast<std::size_t>(c)] = 1.0 / ctx.weight[static_cast<std::size_t>(c)];

  // Results.
  const IdentifiedParameters<double> params =
      WithFreeParameters(ctx.fixed, ctx.free, ctx.scale, x.data());
  result->estimate = params;
  result->correlation = Eigen::MatrixXd(p, p);
  for (int a = 0; a < p; ++a) {
    for (int b = 0; b < p; ++b) {
      const double d = std::sqrt(result->covariance(a, a) * result->covariance(b, b));
      result->correlation(a, b) = d > 0.0 ? result->covariance(a, b) / d : (a == b ? 1.0 : 0.0);
    }
  }
  for (int b = 0; b < p; ++b) {
    ParameterEstimate& e =
        result
            ->parameters[static_cast<std::size_t>(result->identified[static_cast<std::size_t>(b)])];
    e.estimate = IdentificationParameterValue(params, e.index);
    e.std = std::sqrt(std::max(0.0, result->covariance(b, b)));
    e.at_bound =
        x[static_cast<std::size_t>(b)] <= lower[static_cast<std::size_t>(b)] * (1.0 + 1e-9) + 1e-15;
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

  // Output fit per channel.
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
  result->output_fit.clear();
  for (int c = 0; c < 7; ++c) {
    const auto& rv = res[static_cast<std::size_t>(c)];
    const auto& mv = meas[static_cast<std::size_t>(c)];
    CoordinateFit f;
    f.name = kNames[c];
    f.unit = kUnits[c];
    f.count = rv.size();
    double sum = 0, ss = 0, mean_m = 0;
    for (std::size_t k = 0; k < rv.size(); ++k) {
      sum += rv[k];
      ss += rv[k] * rv[k];
      mean_m += mv[k];
      f.max_abs = std::max(f.max_abs, std::abs(rv[k]));
    }
    const double cnt = static_cast<double>(std::max<std::size_t>(1, rv.size()));
    f.mean = sum / cnt;
    f.rms = std::sqrt(ss / cnt);
    mean_m /= cnt;
    double tot = 0, var = 0, lag = 0;
    for (std::size_t k = 0; k < rv.size(); ++k) {
      tot += (mv[k] - mean_m) * (mv[k] - mean_m);
      var += (rv[k] - f.mean) * (rv[k] - f.mean);
      if (k > 0) lag += (rv[k] - f.mean) * (rv[k - 1] - f.mean);
    }
    f.r2 = tot > 0 ? 1.0 - ss / tot : kNaN;
    f.lag1_autocorrelation = var > 0 ? lag / var : 0.0;
    f.whitening_std = sigma[static_cast<std::size_t>(c)];
    result->output_fit.push_back(f);
  }
  // Torque fit at the refined estimate (same whitening as the equation-error pass 2).
  std::array<double, 7> ee_sigma{};
  for (std::size_t i = 0; i < result->fit.size(); ++i) ee_sigma[i] = result->fit[i].whitening_std;
  ComputeEquationFit(options, ee_sigma, result);
}

}  // namespace adrc::identification_internal
