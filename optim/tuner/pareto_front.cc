#include "optim/tuner/pareto_front.h"

#include <algorithm>
#include <cmath>

namespace adrc {

namespace {

constexpr double kEqualTolerance = 1e-9;

bool Less(double a, double b) { return a < b - kEqualTolerance * std::abs(b); }

bool Dominates(const FrontPoint& p, const FrontPoint& q) {
  return !Less(q.objective, p.objective) && !Less(q.metric, p.metric) &&
         (Less(p.objective, q.objective) || Less(p.metric, q.metric));
}

}  // namespace

std::optional<std::size_t> MarkFront(std::vector<FrontPoint>* points) {
  std::vector<FrontPoint>& p = *points;
  std::vector<std::size_t> front;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p[i].knee = false;
    p[i].dominated =
        std::any_of(p.begin(), p.end(), [&](const FrontPoint& q) { return Dominates(q, p[i]); });
    if (!p[i].dominated) front.push_back(i);
  }
  if (front.size() < 3) return std::nullopt;
  const auto by = [&](double FrontPoint::*f) {
    return *std::min_element(front.begin(), front.end(),
                             [&](std::size_t a, std::size_t b) { return p[a].*f < p[b].*f; });
  };
  const std::size_t a = by(&FrontPoint::objective), b = by(&FrontPoint::metric);
  const double j_range = p[b].objective - p[a].objective, m_range = p[a].metric - p[b].metric;
  if (!(j_range > 0 && m_range > 0)) return std::nullopt;
  // In normalized coordinates the extremes are (0, 1) and (1, 0): distance ∝ |J' + m' − 1|.
  std::optional<std::size_t> knee;
  double best = 1e-12;
  for (std::size_t i : front) {
    const double jn = (p[i].objective - p[a].objective) / j_range;
    const double mn = (p[i].metric - p[b].metric) / m_range;
    const double d = std::abs(jn + mn - 1.0) / std::sqrt(2.0);
    if (d > best) {
      best = d;
      knee = i;
    }
  }
  if (knee) p[*knee].knee = true;
  return knee;
}

double SweepEpsilon(double m0, double m_lo, int k, int points) {
  if (!(m_lo < m0) || !(m_lo > 0)) m_lo = 0.5 * m0;
  return m0 * std::pow(m_lo / m0, static_cast<double>(k) / static_cast<double>(points - 1));
}

}  // namespace adrc
