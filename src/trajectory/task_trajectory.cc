#include "src/trajectory/task_trajectory.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "src/common/number_format.h"

namespace adrc {

std::string SampledTrajectory::Prepare() {
  const std::size_t n = time.size();
  if (n != position.size()) return "time and position have different lengths";
  if (n < 2) return "a sampled trajectory needs at least 2 rows, got " + std::to_string(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(time[k]) || !position[k].allFinite()) {
      return "row " + std::to_string(k + 1) + ": non-finite value";
    }
    if (k > 0 && !(time[k] > time[k - 1])) {
      std::ostringstream os;
      os << "row " << k + 1 << ": time " << FormatNumber(time[k])
         << " is not greater than the previous " << FormatNumber(time[k - 1])
         << " (time must be strictly increasing)";
      return os.str();
    }
  }
  // Natural cubic spline (M_0 = M_{n-1} = 0), tridiagonal solve (Thomas algorithm).
  second_derivative.assign(n, Eigen::Vector4d::Zero());
  if (n == 2) return {};
  std::vector<double> c(n, 0.0);
  std::vector<Eigen::Vector4d> rhs(n, Eigen::Vector4d::Zero());
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double h0 = time[k] - time[k - 1], h1 = time[k + 1] - time[k];
    const double a = h0 / 6.0, b = (h0 + h1) / 3.0, cc = h1 / 6.0;
    Eigen::Vector4d r = (position[k + 1] - position[k]) / h1 - (position[k] - position[k - 1]) / h0;
    const double denom = b - a * c[k - 1];
    c[k] = cc / denom;
    rhs[k] = (r - a * rhs[k - 1]) / denom;
  }
  for (std::size_t k = n - 2; k >= 1; --k) {
    second_derivative[k] = rhs[k] - c[k] * second_derivative[k + 1];
  }
  return {};
}

TimeWarp SmoothStartWarp(double t, double duration) {
  TimeWarp w;
  if (t >= duration) {
    w.s = t - 0.5 * duration;
    w.rate = 1.0;
    return w;
  }
  if (t <= 0.0) return w;
  const double tau = t / duration;
  const double tau2 = tau * tau, tau3 = tau2 * tau;
  w.s = duration * tau * tau3 * (2.5 - 3.0 * tau + tau2);
  w.rate = tau3 * (10.0 - 15.0 * tau + 6.0 * tau2);
  w.acceleration = 30.0 * tau2 * (1.0 - tau) * (1.0 - tau) / duration;
  return w;
}

TaskSample TaskTrajectory::Evaluate(double t) const {
  if (!(smooth_start > 0.0)) return EvaluateUnwarped(t);
  const TimeWarp w = SmoothStartWarp(t, smooth_start);
  TaskSample s = EvaluateUnwarped(w.s);
  s.acceleration = s.acceleration * (w.rate * w.rate) + s.velocity * w.acceleration;
  s.velocity *= w.rate;
  return s;
}

TaskSample TaskTrajectory::EvaluateUnwarped(double t) const {
  TaskSample s;
  if (kind == Kind::kLinearPlusSine) {
    for (int i = 0; i < kChannels; ++i) {
      const SineChannel& c = sine[static_cast<std::size_t>(i)];
      s.position[i] = c.offset + c.slope * t;
      s.velocity[i] = c.slope;
      s.acceleration[i] = 0.0;
      if (c.amplitude != 0.0) {
        const double arg = c.frequency * t + c.phase;
        const double sn = std::sin(arg), cs = std::cos(arg);
        s.position[i] += c.amplitude * sn;
        s.velocity[i] += c.amplitude * c.frequency * cs;
        s.acceleration[i] = -c.amplitude * c.frequency * c.frequency * sn;
      }
    }
    return s;
  }
  const auto& T = sampled.time;
  const auto& P = sampled.position;
  const auto& M = sampled.second_derivative;
  if (t <= T.front()) {
    s.position = P.front();
    return s;
  }
  if (t >= T.back()) {
    s.position = P.back();
    return s;
  }
  const std::size_t k =
      static_cast<std::size_t>(std::upper_bound(T.begin(), T.end(), t) - T.begin()) - 1;
  const double h = T[k + 1] - T[k];
  const double a = (T[k + 1] - t) / h, b = (t - T[k]) / h;
  s.position = a * P[k] + b * P[k + 1] +
               ((a * a * a - a) * M[k] + (b * b * b - b) * M[k + 1]) * (h * h / 6.0);
  s.velocity = (P[k + 1] - P[k]) / h +
               ((1.0 - 3.0 * a * a) * M[k] + (3.0 * b * b - 1.0) * M[k + 1]) * (h / 6.0);
  s.acceleration = a * M[k] + b * M[k + 1];
  return s;
}

TaskTrajectory PaperTrajectory() {
  TaskTrajectory t;
  t.kind = TaskTrajectory::Kind::kLinearPlusSine;
  t.sine[0] = {0.0, 0.5, 0.0, 0.0, 0.0};
  t.sine[1] = {0.0, 0.0, 0.3, 0.2, 0.0};
  t.sine[2] = {0.0, 0.5, 0.0, 0.0, 0.0};
  t.sine[3] = {0.0, 0.0, 0.0, 0.0, 0.0};
  return t;
}

}  // namespace adrc
