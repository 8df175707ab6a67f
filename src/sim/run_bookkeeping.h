#pragma once
// What each control step and each plant step add to a run's metrics (run_metrics.h,
// deployment_metrics.h have the definitions), and whether the control step ends the run
// (failure_criteria.h, the divergence bound). Templated on the scalar: one run (double) and K
// runs in lockstep (Lanes<K>, lane i = run i; run_bookkeeping_lanes.h) execute the same
// operations in the same order, so lane i has the bits of the run alone. Branches are selects;
// counts are held as doubles (exact below 2⁵³).
//
// Per control step k at t_k, with e = X_d(t_k) − X(q(t_k)), the command τ_c, its saturation
// flags s_i, the heading φ and its rate φ̇:
//   tracking:   ITAE_i += t_k |e_i| h_c, IAE_i += |e_i| h_c, ISE_i += |e_i|² h_c, max |e_i|
//               (the window's sums also, over channels in order, when t_k ≥ t_s);
//               effort += |τ_c|² h_c, peak |τ_c|, min σ_min
//   deployment: peak |τ_c,i|, saturated counts and the current saturated stretch, φ − φ(0)
// Per plant step with the applied torque τ_a: peaks (after t_s too), Σ τ_a² h_p and the total
// variation Σ |Δτ_a|.
//
// The stop code of a control step (0: the run goes on):
//   1 diverged (max |e_i| > divergence bound), 2 tracking error, 3 saturation, 4 heading.

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <limits>

#include "src/model/mobile_manipulator.h"
#include "src/model/simd_lanes.h"
#include "src/sim/run_metrics.h"

namespace adrc {

/// The run's step lengths, window start and stop bounds [s, s, s, m, m, s, rad].
template <typename T>
struct RunConstantsOf {
  T control_period = T(0.0);
  T plant_step = T(0.0);
  T window_start = T(0.0);
  T divergence_bound = T(0.0);
  T tracking_error = T(0.0);
  T saturation_time = T(0.0);
  T heading_change = T(0.0);
};

template <typename T>
struct ChannelSumsOf {
  T itae = T(0.0), iae = T(0.0), ise = T(0.0), max_abs = T(0.0);
};

/// The running sums of one run (see the header).
template <typename T>
struct RunSumsOf {
  // Tracking.
  std::array<ChannelSumsOf<T>, 4> channel;
  ChannelSumsOf<T> window;
  T control_effort = T(0.0), peak_torque = T(0.0);
  T sigma_min = T(std::numeric_limits<double>::infinity());
  T duration = T(0.0);
  // Deployment.
  T steps = T(0.0), plant_steps = T(0.0);
  T control_time = T(-std::numeric_limits<double>::infinity());  ///< t of the last step
  T phi0 = T(0.0), heading_change = T(0.0), heading_excursion = T(0.0);
  T peak_heading_rate = T(0.0);
  T saturated_steps = T(0.0), longest_saturated_steps = T(0.0);
  std::array<T, 4> saturated_count{}, peak_demanded{}, peak_applied{}, peak_after_start{},
      sum_squares{}, total_variation{}, last_applied{};
};

/// f(a_field, b_field) for every scalar field of two sums (of any two scalar types), in one
/// fixed order: the lanes' set and extract.
template <typename A, typename B, typename F>
void ForEachField(A& a, B& b, F f) {
  for (std::size_t i = 0; i <= 4; ++i) {
    auto& ca = i < 4 ? a.channel[i] : a.window;
    auto& cb = i < 4 ? b.channel[i] : b.window;
    f(ca.itae, cb.itae), f(ca.iae, cb.iae), f(ca.ise, cb.ise), f(ca.max_abs, cb.max_abs);
  }
  f(a.control_effort, b.control_effort), f(a.peak_torque, b.peak_torque);
  f(a.sigma_min, b.sigma_min), f(a.duration, b.duration), f(a.steps, b.steps);
  f(a.plant_steps, b.plant_steps), f(a.control_time, b.control_time), f(a.phi0, b.phi0);
  f(a.heading_change, b.heading_change), f(a.heading_excursion, b.heading_excursion);
  f(a.peak_heading_rate, b.peak_heading_rate), f(a.saturated_steps, b.saturated_steps);
  f(a.longest_saturated_steps, b.longest_saturated_steps);
  for (std::size_t i = 0; i < 4; ++i) {
    f(a.saturated_count[i], b.saturated_count[i]), f(a.peak_demanded[i], b.peak_demanded[i]);
    f(a.peak_applied[i], b.peak_applied[i]), f(a.peak_after_start[i], b.peak_after_start[i]);
    f(a.sum_squares[i], b.sum_squares[i]), f(a.total_variation[i], b.total_variation[i]);
    f(a.last_applied[i], b.last_applied[i]);
  }
}

/// The tracking sums of control step t (see the header).
template <typename T>
void AddTracking(const RunConstantsOf<T>& c, T t, const Vec4<T>& error, const Vec4<T>& torque,
                 T sigma_min, RunSumsOf<T>* s) {
  using std::abs;
  using std::max;
  const T h = c.control_period;
  const auto in_window = t >= c.window_start;
  for (std::size_t i = 0; i < 4; ++i) {
    const T a = abs(error[static_cast<int>(i)]);
    ChannelSumsOf<T>& ch = s->channel[i];
    ch.itae += t * a * h;
    ch.iae += a * h;
    ch.ise += a * a * h;
    ch.max_abs = Select(a > ch.max_abs, a, ch.max_abs);
    ChannelSumsOf<T>& w = s->window;
    w.itae = Select(in_window, w.itae + t * a * h, w.itae);
    w.iae = Select(in_window, w.iae + a * h, w.iae);
    w.ise = Select(in_window, w.ise + a * a * h, w.ise);
    w.max_abs = Select(in_window, max(w.max_abs, a), w.max_abs);
  }
  // |τ|² in the order of Eigen's vectorized squaredNorm, which the single run used: pairs.
  const T sq = (torque[0] * torque[0] + torque[2] * torque[2]) +
               (torque[1] * torque[1] + torque[3] * torque[3]);
  s->control_effort += sq * h;
  const T peak = max(max(abs(torque[0]), abs(torque[1])), max(abs(torque[2]), abs(torque[3])));
  s->peak_torque = Select(peak > s->peak_torque, peak, s->peak_torque);
  s->sigma_min = Select(sigma_min < s->sigma_min, sigma_min, s->sigma_min);
  s->duration = t + h;
}

/// The deployment sums of control step t: the command, its saturation flags, φ and φ̇.
template <typename T>
void AddDeploymentControl(T t, const Vec4<T>& command, const std::array<MaskOf<T>, 4>& saturated,
                          T phi, T phi_rate, RunSumsOf<T>* s) {
  using std::abs;
  using std::max;
  const T one(1.0), zero(0.0);
  std::array<T, 4> flag;  // 1 where saturated (no mask arithmetic: see simd_lanes.h)
  for (std::size_t i = 0; i < 4; ++i) {
    s->peak_demanded[i] = max(s->peak_demanded[i], abs(command[static_cast<int>(i)]));
    flag[i] = Select(saturated[i], one, zero);
    s->saturated_count[i] += flag[i];
  }
  const T any = max(max(flag[0], flag[1]), max(flag[2], flag[3]));
  s->saturated_steps = Select(any > zero, s->saturated_steps + one, zero);
  s->longest_saturated_steps = max(s->longest_saturated_steps, s->saturated_steps);
  s->phi0 = Select(s->steps == zero, phi, s->phi0);
  s->heading_change = abs(phi - s->phi0);
  s->heading_excursion = max(s->heading_excursion, s->heading_change);
  s->peak_heading_rate = max(s->peak_heading_rate, abs(phi_rate));
  s->steps += one;
  s->control_time = t;
}

/// The deployment sums of one plant step with the applied torque τ_a.
template <typename T>
void AddAppliedTorque(const RunConstantsOf<T>& c, const Vec4<T>& applied, RunSumsOf<T>* s) {
  using std::abs;
  using std::max;
  const auto after_start = s->control_time >= c.window_start;
  const auto first = s->plant_steps == T(0.0);
  for (std::size_t i = 0; i < 4; ++i) {
    const T a = applied[static_cast<int>(i)];
    const T magnitude = abs(a);
    s->peak_applied[i] = max(s->peak_applied[i], magnitude);
    s->peak_after_start[i] =
        Select(after_start, max(s->peak_after_start[i], magnitude), s->peak_after_start[i]);
    s->sum_squares[i] += a * a * c.plant_step;
    const T last = Select(first, a, s->last_applied[i]);  // the switch-on from 0 does not count
    s->total_variation[i] += abs(a - last);
    s->last_applied[i] = a;
  }
  s->plant_steps += T(1.0);
}

/// The stop code of the control step just added (see the header; checked in that order).
template <typename T>
T StopCode(const RunConstantsOf<T>& c, const Vec4<T>& error, const RunSumsOf<T>& s) {
  using std::abs;
  using std::max;
  const T worst = max(max(abs(error[0]), abs(error[1])), max(abs(error[2]), abs(error[3])));
  T code = Select(s.heading_change > c.heading_change, T(4.0), T(0.0));
  code = Select(s.saturated_steps * c.control_period > c.saturation_time, T(3.0), code);
  code = Select(worst > c.tracking_error, T(2.0), code);
  return Select(worst > c.divergence_bound, T(1.0), code);
}

/// The run's metrics from its sums.
RunMetrics FinishRunMetrics(const RunConstantsOf<double>& c, const RunSumsOf<double>& s);

}  // namespace adrc
