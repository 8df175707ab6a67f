#pragma once
// A Pareto front of the tuning objective J (ITAE) against a deployment metric m
// (deployment_constraint.h): which points are dominated and which is the knee.
//
//   p dominates q   J_p ≤ J_q and m_p ≤ m_q, one of them strictly (figures within a relative
//                   1e-9 of each other count as equal: re-evaluating the same gains through
//                   their unit-cube round trip differs in the last bits)
//   knee            among the non-dominated points (at least 3), in coordinates normalized to
//                   [0, 1] by their ranges, J' = (J − J_min)/(J_max − J_min) and likewise m',
//                   the point farthest from the line through the two extremes (the point of
//                   least J and the point of least m); none when every point lies on it
// The figures are those of the training runs (what the sweep optimized).

#include <optional>
#include <vector>

namespace adrc {

struct FrontPoint {
  double objective = 0.0;  ///< J [m·s²]
  double metric = 0.0;     ///< m [the metric's unit]
  bool dominated = false;
  bool knee = false;
};

/// Sets `dominated` and `knee` of every point; returns the knee's index (if any).
std::optional<std::size_t> MarkFront(std::vector<FrontPoint>* points);

/// The ε of the sweep's point k = 1 … n − 1 (point 0 is unconstrained):
///   ε_k = m_0 · (m_lo / m_0)^(k / (n − 1))
/// geometric from the metric m_0 at the unconstrained optimum down to m_lo, the least metric
/// of a completed evaluation seen by point 0 (taken as m_0 / 2 when it is not below m_0).
double SweepEpsilon(double m_at_optimum, double m_lowest_seen, int k, int points);

}  // namespace adrc
