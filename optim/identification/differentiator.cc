#include "optim/identification/differentiator.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "src/common/input_error.h"
#include "src/common/number_format.h"

namespace adrc {

namespace {

using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;

double RobustStd(std::vector<double>* values) {
  if (values->empty()) return 0.0;
  const auto mid = values->begin() + static_cast<long>(values->size() / 2);
  std::nth_element(values->begin(), mid, values->end());
  return 1.4826 * *mid;
}

}  // namespace

void SavitzkyGolayWeights(const double* times, int half_width, int order, double* d,
                          double* smooth) {
  const int n = 2 * half_width + 1;
  const int m = order + 1;
  const double tc = times[half_width];
  double scale = 0.0;
  for (int i = 0; i < n; ++i) scale = std::max(scale, std::abs(times[i] - tc));
  SmallMatrix A = SmallMatrix::Zero(m, m);
  SmallVector phi(m);
  for (int i = 0; i < n; ++i) {
    const double s = (times[i] - tc) / scale;
    double p = 1.0;
    for (int a = 0; a < m; ++a, p *= s) phi[a] = p;
    A.noalias() += phi * phi.transpose();
  }
  // Rows 0 and 1 of A⁻¹ (A symmetric): solve A x = e0, A y = e1.
  const Eigen::LDLT<SmallMatrix> ldlt(A);
  SmallVector e0 = SmallVector::Zero(m), e1 = SmallVector::Zero(m);
  e0[0] = 1.0;
  e1[1] = 1.0;
  const SmallVector r0 = ldlt.solve(e0), r1 = ldlt.solve(e1);
  for (int i = 0; i < n; ++i) {
    const double s = (times[i] - tc) / scale;
    double p = 1.0;
    for (int a = 0; a < m; ++a, p *= s) phi[a] = p;
    d[i] = r1.dot(phi) / scale;
    if (smooth != nullptr) smooth[i] = r0.dot(phi);
  }
}

std::vector<Vec5<double>> UnwrappedConfigurations(const IdentificationLog& log, bool* unwrapped) {
  std::vector<Vec5<double>> q(log.size());
  if (unwrapped != nullptr) *unwrapped = false;
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  for (std::size_t seg = 0; seg < log.segment_starts.size(); ++seg) {
    const std::size_t b = log.SegmentBegin(seg), e = log.SegmentEnd(seg);
    double offset[3] = {0, 0, 0};
    for (std::size_t k = b; k < e; ++k) {
      q[k] = log.samples[k].q;
      for (int a = 0; a < 3; ++a) {
        if (k > b) {
          const double jump = log.samples[k].q[2 + a] - log.samples[k - 1].q[2 + a];
          if (std::abs(jump) > std::numbers::pi) {
            offset[a] -= kTwoPi * std::round(jump / kTwoPi);
            if (unwrapped != nullptr) *unwrapped = true;
          }
        }
        q[k][2 + a] += offset[a];
      }
    }
  }
  return q;
}

namespace {

void CheckDifferentiatorOptions(const DifferentiatorOptions& options) {
  if (options.order < 1 || options.order > 4) {
    throw InputError("--order = " + std::to_string(options.order) + ": must be in 1 … 4");
  }
  if (!(options.window > 0.0) || !std::isfinite(options.window)) {
    throw InputError("--window = " + FormatNumber(options.window) + ": must be > 0");
  }
  if (options.stride < 0) {
    throw InputError("--stride = " + std::to_string(options.stride) + ": must be >= 0");
  }
}

// The inputs on each interval: τ_j, F_j (world frame) under the options' hold.
struct IntervalInputs {
  std::vector<Vec4<double>> tau;
  std::vector<Vec2<double>> force;
};

// Interval table: interval i = [t_i, t_{i+1}] (valid when both samples are in one segment), the
// midpoint configuration and velocity, the mean rates and the inputs.
IntervalInputs BuildIntervals(const IdentificationLog& log, const std::vector<Vec5<double>>& q,
                              bool zoh, double coulomb_velocity, EquationData* data) {
  data->intervals.resize(log.size());
  IntervalInputs in{std::vector<Vec4<double>>(log.size(), Vec4<double>::Zero()),
                    std::vector<Vec2<double>>(log.size(), Vec2<double>::Zero())};
  for (std::size_t seg = 0; seg < log.segment_starts.size(); ++seg) {
    const std::size_t b = log.SegmentBegin(seg), e = log.SegmentEnd(seg);
    for (std::size_t i = b; i + 1 < e; ++i) {
      const LogSample& x0 = log.samples[i];
      const LogSample& x1 = log.samples[i + 1];
      const double dt = x1.t - x0.t;
      IntervalSample& s = data->intervals[i];
      s.q = 0.5 * (q[i] + q[i + 1]);
      s.v = 0.5 * (x0.v + x1.v);
      s.accel = (x1.v - x0.v) / dt;
      s.platform_rate = (q[i + 1].head<3>() - q[i].head<3>()) / dt;
      s.trig = ComputeTrig(s.q);
      for (int c = 0; c < 4; ++c) s.coulomb_sign[c] = std::tanh(s.v[c] / coulomb_velocity);
      in.tau[i] = zoh ? x0.tau : Vec4<double>(0.5 * (x0.tau + x1.tau));
      in.force[i] = zoh ? x0.force : Vec2<double>(0.5 * (x0.force + x1.force));
      const Vec2<double>& f = in.force[i];
      s.force_body << s.trig.cphi * f[0] + s.trig.sphi * f[1],
          -s.trig.sphi * f[0] + s.trig.cphi * f[1];
    }
  }
  return in;
}

// The window of an equation: its sample times and the Savitzky–Golay derivative weights d_i.
// The weights depend only on the time offsets t_i − t_L: they are kept while the offsets repeat.
struct WindowKernel {
  WindowKernel(int half_width, int order)
      : half_width(half_width),
        order(order),
        times(static_cast<std::size_t>(2 * half_width + 1)),
        d(times.size()),
        smooth(times.size()),
        offsets(times.size()) {}
  int half_width, order;
  std::vector<double> times, d, smooth, offsets;
  bool cached = false;
};

// Moves the window to the samples first … first + 2L; recomputes the weights only when the time
// offsets differ from the cached ones by more than 1e-9 median steps.
void MoveWindow(const IdentificationLog& log, std::size_t first, WindowKernel* w) {
  const int n = 2 * w->half_width + 1;
  const auto L = static_cast<std::size_t>(w->half_width);
  for (int i = 0; i < n; ++i) {
    w->times[static_cast<std::size_t>(i)] = log.samples[first + static_cast<std::size_t>(i)].t;
  }
  bool same = w->cached;
  for (int i = 0; i < n && same; ++i) {
    same = std::abs((w->times[static_cast<std::size_t>(i)] - w->times[L]) -
                    w->offsets[static_cast<std::size_t>(i)]) <= 1e-9 * log.median_step;
  }
  if (same) return;
  SavitzkyGolayWeights(w->times.data(), w->half_width, w->order, w->d.data(), w->smooth.data());
  for (int i = 0; i < n; ++i) {
    w->offsets[static_cast<std::size_t>(i)] = w->times[static_cast<std::size_t>(i)] - w->times[L];
  }
  w->cached = true;
}

// The equation centred at sample k: the interval weights w_j = −(Σ_{i≤j} d_i)(t_{j+1} − t_j)
// (appended to the weight table) and the kernel averages of the intervals.
EquationSample FilterEquation(std::size_t k, std::size_t first, const WindowKernel& w,
                              const IntervalInputs& inputs, EquationData* data) {
  const int n = static_cast<int>(w.times.size());
  EquationSample s;
  s.row = k;
  s.first = first;
  s.count = n - 1;
  s.weight_offset = data->weights.size();
  double cumulative = 0.0;
  for (int j = 0; j < n - 1; ++j) {
    const std::size_t a = first + static_cast<std::size_t>(j);
    cumulative += w.d[static_cast<std::size_t>(j)];
    const double wj = -cumulative * (w.times[static_cast<std::size_t>(j + 1)] -
                                     w.times[static_cast<std::size_t>(j)]);
    data->weights.push_back(wj);
    const IntervalSample& iv = data->intervals[a];
    s.q += wj * iv.q;
    s.v += wj * iv.v;
    s.vdot += wj * iv.accel;
    s.platform_rate += wj * iv.platform_rate;
    s.tau += wj * inputs.tau[a];
    s.force += wj * inputs.force[a];
    s.coulomb_basis += wj * iv.coulomb_sign;
  }
  return s;
}

// Adds the white-noise gains of one equation's kernel: on v̄ (the sample weights, half of each
// neighbouring interval's) and on v̇ (the d_i).
void AddNoiseGains(const EquationSample& s, const WindowKernel& w, const EquationData& data,
                   EquationSampleSet* out) {
  const int n = static_cast<int>(w.times.size());
  double gv = 0.0, gd = 0.0;
  for (int i = 0; i < n; ++i) {
    const double wl = i > 0 ? data.weights[s.weight_offset + static_cast<std::size_t>(i - 1)] : 0.0;
    const double wr = i < n - 1 ? data.weights[s.weight_offset + static_cast<std::size_t>(i)] : 0.0;
    gv += 0.25 * (wl + wr) * (wl + wr);
    gd += w.d[static_cast<std::size_t>(i)] * w.d[static_cast<std::size_t>(i)];
  }
  out->value_noise_gain += std::sqrt(gv);
  out->derivative_noise_gain += std::sqrt(gd);
}

// Every `stride` samples of every segment long enough for a window, one equation; returns the
// longest segment (for the message when there is none).
std::size_t BuildEquations(const IdentificationLog& log, const DifferentiatorOptions& options,
                           const IntervalInputs& inputs, EquationSampleSet* out) {
  const int L = out->half_width;
  const int n = 2 * L + 1;
  WindowKernel window(L, options.order);
  std::size_t longest = 0;
  for (std::size_t seg = 0; seg < log.segment_starts.size(); ++seg) {
    const std::size_t b = log.SegmentBegin(seg), e = log.SegmentEnd(seg);
    longest = std::max(longest, e - b);
    if (e - b < static_cast<std::size_t>(n)) continue;
    for (std::size_t k = b + static_cast<std::size_t>(L); k + static_cast<std::size_t>(L) < e;
         k += static_cast<std::size_t>(out->stride)) {
      const std::size_t first = k - static_cast<std::size_t>(L);
      MoveWindow(log, first, &window);
      EquationSample s = FilterEquation(k, first, window, inputs, &out->data);
      s.t = log.samples[k].t;
      AddNoiseGains(s, window, out->data, out);
      out->data.equations.push_back(s);
    }
  }
  return longest;
}

// White measurement noise from second differences, robustly: Δ²x_k = x_{k+1} − 2x_k + x_{k−1}
// has variance 6σ² for white noise and is O(ẍ Δt²) for the motion (at 1 kHz, far below any
// sensor noise), so σ̂ = 1.4826 · median |Δ²x| / √6 (the median ignores the occasional kink
// from a force or torque step). Irregular steps are allowed for: Δ² uses the ratio of the steps.
std::array<double, 7> MeasurementNoise(const IdentificationLog& log,
                                       const std::vector<Vec5<double>>& q) {
  std::array<std::vector<double>, 7> noise;
  for (std::size_t seg = 0; seg < log.segment_starts.size(); ++seg) {
    const std::size_t b = log.SegmentBegin(seg), e = log.SegmentEnd(seg);
    for (std::size_t k = b + 1; k + 1 < e; ++k) {
      const double h0 = log.samples[k].t - log.samples[k - 1].t;
      const double h1 = log.samples[k + 1].t - log.samples[k].t;
      // Exact for linear functions: x_{k+1} − x_k − (h1/h0)(x_k − x_{k−1}); for white noise its
      // variance is σ² (1 + (1 + ρ)² + ρ²), ρ = h1/h0.
      const double rho = h1 / h0;
      const double gain = std::sqrt(1.0 + (1.0 + rho) * (1.0 + rho) + rho * rho);
      for (int c = 0; c < 7; ++c) {
        const double x0 = c < 3 ? q[k - 1][2 + c] : log.samples[k - 1].v[c - 3];
        const double x1 = c < 3 ? q[k][2 + c] : log.samples[k].v[c - 3];
        const double x2 = c < 3 ? q[k + 1][2 + c] : log.samples[k + 1].v[c - 3];
        noise[static_cast<std::size_t>(c)].push_back(std::abs(x2 - x1 - rho * (x1 - x0)) / gain);
      }
    }
  }
  std::array<double, 7> out{};
  for (int c = 0; c < 7; ++c) {
    out[static_cast<std::size_t>(c)] = RobustStd(&noise[static_cast<std::size_t>(c)]);
  }
  return out;
}

}  // namespace

EquationSampleSet BuildEquationSamples(const IdentificationLog& log,
                                       const DifferentiatorOptions& options,
                                       double coulomb_velocity) {
  CheckDifferentiatorOptions(options);
  const double span = log.samples.empty() ? 0.0 : log.samples.back().t - log.samples.front().t;
  if (options.window > span) {
    throw InputError("--window = " + FormatNumber(options.window) + " s: longer than the log " +
                     log.source + " (its " + std::to_string(log.samples.size()) + " samples span " +
                     FormatNumber(span) + " s); allowed: (0, " + FormatNumber(span) +
                     "] s, typically a few hundredths of a second");
  }
  EquationSampleSet out;
  const int min_half = (options.order + 2) / 2;  // 2L + 1 ≥ order + 2
  const int L =
      std::max(min_half, static_cast<int>(std::lround(options.window / (2.0 * log.median_step))));
  out.half_width = L;
  out.stride = options.stride > 0 ? options.stride : 2 * L + 1;
  out.window_seconds = 2.0 * L * log.median_step;
  const int n = 2 * L + 1;

  const std::vector<Vec5<double>> q = UnwrappedConfigurations(log, &out.unwrapped);
  const IntervalInputs inputs = BuildIntervals(log, q, options.hold == InputHold::kZeroOrderHold,
                                               coulomb_velocity, &out.data);
  const std::size_t longest = BuildEquations(log, options, inputs, &out);
  if (out.data.equations.empty()) {
    throw InputError(log.source + ": too few samples: the differentiator window needs " +
                     std::to_string(n) + " consecutive samples (" +
                     FormatNumber(out.window_seconds) + " s at the median step " +
                     FormatNumber(log.median_step) + " s) and the longest contiguous run has " +
                     std::to_string(longest) + " (shorten --window or supply a longer log)");
  }
  out.noise_std = MeasurementNoise(log, q);
  out.value_noise_gain /= static_cast<double>(out.data.equations.size());
  out.derivative_noise_gain /= static_cast<double>(out.data.equations.size());
  return out;
}

}  // namespace adrc
