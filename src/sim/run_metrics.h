#pragma once
// Tracking metrics accumulated during a run, sampled at every control step k (t_k = k h_c) on
// the true plant state, e = X_d(t_k) − X(q(t_k)), by the rectangle rule over the control period:
//   ITAE = Σ t_k |e_k| h_c,  IAE = Σ |e_k| h_c,  ISE = Σ e_k² h_c,
//   RMS = sqrt(ISE / T),  max |e| = max_k |e_k|,  effort = Σ |τ_k|² h_c  (τ held over the period).
// Per channel [x_a, y_a, x_c, y_c]; "sum" is the sum over channels (max: the largest).
// "window": the same sums over the evaluation window t_k ≥ t_s only (steady tracking apart from
// the start-up; ITAE there still weighs by t_k, RMS is over the window's length).
// effort and peak_torque are of the command τ_c; what the drives applied is in `deployment`.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

#include "src/sim/deployment_metrics.h"

namespace adrc {

struct ChannelMetrics {
  double itae = 0.0;     ///< [m·s²]
  double iae = 0.0;      ///< [m·s]
  double ise = 0.0;      ///< [m²·s]
  double rms = 0.0;      ///< [m]
  double max_abs = 0.0;  ///< [m]
};

struct RunMetrics {
  std::array<ChannelMetrics, 4> channel;
  ChannelMetrics sum;
  double control_effort = 0.0;  ///< ∫|τ|² dt [N²·m²·s]
  double peak_torque = 0.0;     ///< max_k max_i |τ_i| [N·m]
  double jacobian_sigma_min = std::numeric_limits<double>::infinity();  ///< min over the run
  double duration = 0.0;      ///< simulated time covered [s]
  double window_start = 0.0;  ///< t_s [s]
  ChannelMetrics window;      ///< channel sums over t ≥ t_s
  DeploymentMetrics deployment;
};

/// m->sum from the four channels: ITAE, IAE and ISE summed in channel order, the largest max |e|,
/// RMS from the summed ISE. (Also used to rebuild a run's metrics from its record.)
inline void ComputeChannelSum(RunMetrics* m) {
  m->sum = ChannelMetrics{};
  for (const ChannelMetrics& c : m->channel) {
    m->sum.itae += c.itae;
    m->sum.iae += c.iae;
    m->sum.ise += c.ise;
    m->sum.max_abs = std::max(m->sum.max_abs, c.max_abs);
  }
  m->sum.rms = m->duration > 0 ? std::sqrt(m->sum.ise / m->duration) : 0.0;
}

/// Accumulates RunMetrics step by step; no allocation.
class MetricsAccumulator {
 public:
  MetricsAccumulator(double control_period, double window_start)
      : h_(control_period), window_start_(window_start) {
    m_.window_start = window_start;
  }
  void Add(double t, const Eigen::Vector4d& error, const Eigen::Vector4d& torque,
           double sigma_min) {
    const bool in_window = t >= window_start_;
    for (int i = 0; i < 4; ++i) {
      const double a = std::abs(error[i]);
      ChannelMetrics& c = m_.channel[static_cast<std::size_t>(i)];
      c.itae += t * a * h_;
      c.iae += a * h_;
      c.ise += a * a * h_;
      if (a > c.max_abs) c.max_abs = a;
      if (in_window) {
        m_.window.itae += t * a * h_;
        m_.window.iae += a * h_;
        m_.window.ise += a * a * h_;
        m_.window.max_abs = std::max(m_.window.max_abs, a);
      }
    }
    m_.control_effort += torque.squaredNorm() * h_;
    const double peak = torque.cwiseAbs().maxCoeff();
    if (peak > m_.peak_torque) m_.peak_torque = peak;
    if (sigma_min < m_.jacobian_sigma_min) m_.jacobian_sigma_min = sigma_min;
    m_.duration = t + h_;
  }
  /// Finalizes RMS and the channel sums.
  RunMetrics Finish() const {
    RunMetrics out = m_;
    for (auto& c : out.channel) c.rms = out.duration > 0 ? std::sqrt(c.ise / out.duration) : 0.0;
    ComputeChannelSum(&out);
    const double window = out.duration - window_start_;
    out.window.rms = window > 0 ? std::sqrt(out.window.ise / window) : 0.0;
    return out;
  }

 private:
  double h_;
  double window_start_;
  RunMetrics m_;
};

}  // namespace adrc
