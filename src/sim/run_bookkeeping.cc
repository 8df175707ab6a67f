#include "src/sim/run_bookkeeping.h"

namespace adrc {

namespace {

double RootMeanSquare(double sum_squares, double duration) {
  return duration > 0 ? std::sqrt(sum_squares / duration) : 0.0;
}

ChannelMetrics ChannelMetricsOf(const ChannelSumsOf<double>& s) {
  ChannelMetrics m;
  m.itae = s.itae;
  m.iae = s.iae;
  m.ise = s.ise;
  m.max_abs = s.max_abs;
  return m;
}

DeploymentMetrics FinishDeployment(const RunConstantsOf<double>& c, const RunSumsOf<double>& s) {
  DeploymentMetrics out;
  const double duration = s.plant_steps * c.plant_step;
  for (std::size_t i = 0; i < 4; ++i) {
    ActuatorMetrics& a = out.actuator[i];
    a.saturation_fraction = s.steps > 0 ? s.saturated_count[i] / s.steps : 0;
    a.peak_demanded = s.peak_demanded[i];
    a.peak_applied = s.peak_applied[i];
    a.peak_applied_after_start = s.peak_after_start[i];
    a.rms_applied = RootMeanSquare(s.sum_squares[i], duration);
    a.total_variation = s.total_variation[i];
  }
  out.longest_saturation = s.longest_saturated_steps * c.control_period;
  out.heading_excursion = s.heading_excursion;
  out.peak_heading_rate = s.peak_heading_rate;
  return out;
}

}  // namespace

RunMetrics FinishRunMetrics(const RunConstantsOf<double>& c, const RunSumsOf<double>& s) {
  RunMetrics out;
  for (std::size_t i = 0; i < 4; ++i) {
    out.channel[i] = ChannelMetricsOf(s.channel[i]);
    out.channel[i].rms = RootMeanSquare(s.channel[i].ise, s.duration);
  }
  out.control_effort = s.control_effort;
  out.peak_torque = s.peak_torque;
  out.jacobian_sigma_min = s.sigma_min;
  out.duration = s.duration;
  out.window_start = c.window_start;
  ComputeChannelSum(&out);
  out.window = ChannelMetricsOf(s.window);
  out.window.rms = RootMeanSquare(s.window.ise, s.duration - c.window_start);
  out.deployment = FinishDeployment(c, s);
  return out;
}

}  // namespace adrc
