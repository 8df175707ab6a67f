#pragma once
// Fuzzy correction of the NLSEF feedback gains on one channel (paper eq. 14):
//   b1 = b'1 + Δb1(e, ė),   b2 = b'2 + Δb2(e, ė),
// with e = e1 (position error) and ė = e2 (velocity error). Exact inference:
//
//   Normalized inputs   ê = clamp(ke·e, −1, 1),   ê̇ = clamp(kec·ė, −1, 1).
//   Input terms         7 per input, NB NM NS ZO PS PM PB, index j = −3…3 (array index j + 3),
//                       centres c_j = sgn(j)·(|j|/3)^α, α = input_shape
//                       (c_−3 = −1, c_0 = 0, c_3 = 1; α > 1 packs the terms near zero).
//   Membership          term j is the triangle (c_{j−1}, c_j, c_{j+1}); NB is a left shoulder
//                       (μ = 1 for x ≤ −1), PB a right shoulder (μ = 1 for x ≥ 1). The terms
//                       are a partition of unity: Σ_j μ_j(x) = 1, at most 2 adjacent terms are
//                       non-zero per input, so at most 4 rules fire.
//   Rules               rule (i, k), i = e term 0…6 (NB…PB), k = ė term 0…6, has consequent
//                       term R[i][k] ∈ {−3…3} per output (FuzzyRules::delta_b1 / delta_b2).
//   Consequents         zero-order Takagi–Sugeno singletons o_m = sgn(m)·(|m|/3)^β,
//                       β = output_shape (o_−3 = −1, o_0 = 0, o_3 = 1).
//   Inference           w_ik = μ_i(ê)·μ_k(ê̇) (product t-norm),
//                       out = Σ w_ik o_{R[i][k]} / Σ w_ik   (weighted average),
//                       Δb1 = kb1·out1,  Δb2 = kb2·out2.
//
// Consequences: |Δb1| ≤ kb1, |Δb2| ≤ kb2; Δb is continuous and piecewise bilinear in (ê, ê̇)
// (on each cell [c_j, c_{j+1}] × [c_k, c_{k+1}] of the grid it is the bilinear interpolation of
// the four corner singletons), constant outside the clamp. Since Σ w_ik = (Σ μ_i)(Σ μ_k) = 1,
// the weighted average is computed as the weighted sum (equal up to rounding, ≤ a few ulps).
// A NaN input gives NaN outputs. DefaultFuzzyRules() (the paper-style tables, derived in
// docs/fuzzy-rules.md) is even: R(−e, −ė) = R(e, ė), so Δb(−e, −ė) = Δb(e, ė).
//
// Default rule tables (rows e = NB…PB, columns ė = NB…PB):
//   Δb1 (proportional)              Δb2 (damping)
//   NB: PB PB PB PB PM PS ZO         NB: ZO NS NS NM NS ZO PS
//   NM: PB PB PM PM PS ZO NS         NM: ZO ZO NS NS ZO PS PM
//   NS: PM PS PS ZO NS NS NM         NS: PS PS ZO ZO PS PM PB
//   ZO: ZO ZO ZO ZO ZO ZO ZO         ZO: PM PS ZO ZO ZO PS PM
//   PS: NM NS NS ZO PS PS PM         PS: PB PM PS ZO ZO PS PS
//   PM: NS ZO PS PM PM PB PB         PM: PM PS ZO NS NS ZO ZO
//   PB: ZO PS PM PB PB PB PB         PB: PS ZO NS NM NS NS ZO
// Δb1: large |e| → increase, more when the error grows (e·ė > 0), less or negative when it is
// already shrinking (e·ė < 0, avoid overshoot); zero row at e = ZO. Δb2: brake (increase) when
// the error shrinks fast, most strongly close to the target; modestly negative when |e| is large
// and ė small so the proportional part acts; zero near the origin.
//
// Evaluate() is the hot path: header-inline, no allocation, no virtual call, no pow/exp (the
// centres, inverse cell widths and the scaled consequent table are precomputed by Configure()).

#include <algorithm>
#include <array>
#include <string_view>

#include "adrc_runtime/adrc_law.h"
#include "src/control/controller_gains.h"
#include "src/model/simd_lanes.h"

namespace adrc {

/// The precomputed schedule of one channel, on double or Lanes<K> (one run per lane): the
/// input scales, the centres c_j and inverse cell widths, and the consequent table scaled by
/// kb1, kb2 (entry [7 i + k] of rule (i, k)); EvaluateFuzzySchedule, Δb1, Δb2 for the position
/// error e and the velocity error edot (see the header comment): the runtime's
/// (adrc_runtime/adrc_law.h), which the deployed controller runs too.
using adrc_runtime::EvaluateFuzzySchedule;
using adrc_runtime::FuzzyCellOf;
using adrc_runtime::FuzzyScheduleOf;

/// The cell of (x, y) on Lanes<K> for EvaluateFuzzySchedule (found by argument-dependent
/// lookup): each input's cell by the five comparisons on the lanes, counted per lane, and its
/// four corner consequents looked up with one entry per lane (GatherLanes). Always inlined: a
/// returned cell of 12 Lanes<K> left out of line goes through memory, and each reload of it
/// waits on its stores (the stall GatherLanes exists to avoid).
template <int K>
[[gnu::always_inline]] inline FuzzyCellOf<Lanes<K>> LookUpFuzzyCell(
    const FuzzyScheduleOf<Lanes<K>>& s, const Lanes<K>& x, const Lanes<K>& y) {
  using T = Lanes<K>;
  const auto cells_of = [&](const T& value, int* cells) {
    const auto minus_count = (value > s.centre[1]).bits + (value > s.centre[2]).bits +
                             (value > s.centre[3]).bits + (value > s.centre[4]).bits +
                             (value > s.centre[5]).bits;  // true is −1 per lane
    for (int l = 0; l < K; ++l) cells[l] = static_cast<int>(-minus_count[l]);
  };
  // The look-ups, one entry per lane, put together in registers (GatherLanes).
  int ix[K], iy[K], c[K];
  cells_of(x, ix);
  cells_of(y, iy);
  for (int l = 0; l < K; ++l) c[l] = 7 * ix[l] + iy[l];
  const auto at = [](const T* table, const int* index, int offset) {
    return GatherLanes<K>([=](int l) -> const T& { return table[index[l] + offset]; });
  };
  return {at(s.centre, ix, 0),    at(s.inv_width, ix, 0), at(s.centre, iy, 0),
          at(s.inv_width, iy, 0), at(s.delta_b1, c, 0),   at(s.delta_b1, c, 7),
          at(s.delta_b1, c, 1),   at(s.delta_b1, c, 8),   at(s.delta_b2, c, 0),
          at(s.delta_b2, c, 7),   at(s.delta_b2, c, 1),   at(s.delta_b2, c, 8)};
}

/// Linguistic term names, index 0…6 = term −3…3.
inline constexpr std::array<std::string_view, 7> kFuzzyTermNames = {"NB", "NM", "NS", "ZO",
                                                                    "PS", "PM", "PB"};

class FuzzyGainScheduler {
 public:
  /// Default FuzzyChannelParams and DefaultFuzzyRules().
  FuzzyGainScheduler();
  /// Preconditions (as checked by ValidateControllerConfig): ke, kec, input_shape,
  /// output_shape > 0 and finite; kb1, kb2 finite; rule entries in −3…3 (entries outside are
  /// clamped to −3…3 defensively).
  FuzzyGainScheduler(const FuzzyChannelParams& params, const FuzzyRules& rules);
  void Configure(const FuzzyChannelParams& params, const FuzzyRules& rules);

  /// Δb1, Δb2 for position error e and velocity error edot (see the header comment).
  void Evaluate(double e, double edot, double* delta_b1, double* delta_b2) const {
    EvaluateFuzzySchedule(schedule_, e, edot, delta_b1, delta_b2);
  }

  /// Membership of every input term (index 0…6 = NB…PB) at the normalized input x (clamped to
  /// [−1, 1]); for tests and plots, not the hot path.
  std::array<double, 7> Memberships(double x) const;

  const FuzzyChannelParams& params() const { return params_; }
  const FuzzyRules& rules() const { return rules_; }
  /// c_j for j = −3…3 at index j + 3 (normalized units).
  const std::array<double, 7>& centres() const { return centre_; }
  /// o_m for m = −3…3 at index m + 3 (unscaled, in [−1, 1]).
  const std::array<double, 7>& singletons() const { return singleton_; }
  /// The precomputed schedule Evaluate() runs on.
  const FuzzyScheduleOf<double>& schedule() const { return schedule_; }

  /// sgn(j)·(|j|/3)^shape for j in −3…3: the centre / singleton formula.
  static double TermValue(int j, double shape);

 private:
  FuzzyScheduleOf<double> schedule_;
  std::array<double, 7> centre_{};
  std::array<double, 7> singleton_{};
  FuzzyChannelParams params_;
  FuzzyRules rules_{};
};

}  // namespace adrc
