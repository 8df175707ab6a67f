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

#include "src/control/controller_gains.h"
#include "src/model/simd_lanes.h"

namespace adrc {

/// The precomputed schedule of one channel, on double or Lanes<K> (one run per lane): the
/// input scales, the centres c_j and inverse cell widths, and the consequent table scaled by
/// kb1, kb2 (entry [7 i + k] of rule (i, k): one flat array, so that a cell's four corners are
/// at offsets 0, 1, 7 and 8 of its first).
template <typename T>
struct FuzzyScheduleOf {
  T ke = T(0.0), kec = T(0.0);
  T centre[7] = {};
  T inv_width[6] = {};  ///< 1 / (c_{j+1} − c_j)
  T delta_b1[7 * 7] = {};
  T delta_b2[7 * 7] = {};
};

namespace fuzzy_detail {

/// clamp(x, −1, 1) as std::clamp: (x < −1) ? −1 : (1 < x) ? 1 : x (NaN stays NaN).
template <typename T>
T ClampUnit(T x) {
  return Select(x < T(-1.0), T(-1.0), Select(T(1.0) < x, T(1.0), x));
}

/// Index c of the cell [c_c, c_{c+1}] holding x ∈ [−1, 1] in lane l, c in 0…5.
template <typename T>
int CellOf(const FuzzyScheduleOf<T>& s, const T& x, int l) {
  const double xl = LaneValue(x, l);
  return static_cast<int>(xl > LaneValue(s.centre[1], l)) +
         static_cast<int>(xl > LaneValue(s.centre[2], l)) +
         static_cast<int>(xl > LaneValue(s.centre[3], l)) +
         static_cast<int>(xl > LaneValue(s.centre[4], l)) +
         static_cast<int>(xl > LaneValue(s.centre[5], l));
}

/// CellOf for every lane: the five comparisons on T, counted per lane.
template <typename T>
void CellsOf(const FuzzyScheduleOf<T>& s, const T& x, int* cells) {
  if constexpr (kLaneCount<T> == 1) {
    cells[0] = CellOf(s, x, 0);
  } else {
    const auto minus_count = (x > s.centre[1]).bits + (x > s.centre[2]).bits +
                             (x > s.centre[3]).bits + (x > s.centre[4]).bits +
                             (x > s.centre[5]).bits;  // true is −1 per lane
    for (int l = 0; l < kLaneCount<T>; ++l) cells[l] = static_cast<int>(-minus_count[l]);
  }
}

}  // namespace fuzzy_detail

/// Δb1, Δb2 for position error e and velocity error edot (see the header comment): the cell
/// of each input and its four corner consequents are looked up with one entry per lane
/// (GatherLanes), the bilinear weights and sums run on T in the scalar order.
template <typename T>
inline void EvaluateFuzzySchedule(const FuzzyScheduleOf<T>& s, T e, T edot, T* delta_b1,
                                  T* delta_b2) {
  const T x = fuzzy_detail::ClampUnit(s.ke * e);
  const T y = fuzzy_detail::ClampUnit(s.kec * edot);
  T cx, wx, cy, wy, a00, a10, a01, a11, b00, b10, b01, b11;
  if constexpr (kLaneCount<T> == 1) {
    const int i = fuzzy_detail::CellOf(s, x, 0);
    const int k = fuzzy_detail::CellOf(s, y, 0);
    const int c = 7 * i + k;
    cx = s.centre[i], wx = s.inv_width[i], cy = s.centre[k], wy = s.inv_width[k];
    a00 = s.delta_b1[c], a10 = s.delta_b1[c + 7], a01 = s.delta_b1[c + 1], a11 = s.delta_b1[c + 8];
    b00 = s.delta_b2[c], b10 = s.delta_b2[c + 7], b01 = s.delta_b2[c + 1], b11 = s.delta_b2[c + 8];
  } else {
    // The look-ups, one entry per lane, put together in registers (GatherLanes).
    constexpr int L = kLaneCount<T>;
    int ix[L], iy[L], c[L];
    fuzzy_detail::CellsOf(s, x, ix);
    fuzzy_detail::CellsOf(s, y, iy);
    for (int l = 0; l < L; ++l) c[l] = 7 * ix[l] + iy[l];
    const auto at = [](const T* table, const int* index, int offset) {
      return GatherLanes<L>([=](int l) -> const T& { return table[index[l] + offset]; });
    };
    cx = at(s.centre, ix, 0), wx = at(s.inv_width, ix, 0);
    cy = at(s.centre, iy, 0), wy = at(s.inv_width, iy, 0);
    a00 = at(s.delta_b1, c, 0), a10 = at(s.delta_b1, c, 7);
    a01 = at(s.delta_b1, c, 1), a11 = at(s.delta_b1, c, 8);
    b00 = at(s.delta_b2, c, 0), b10 = at(s.delta_b2, c, 7);
    b01 = at(s.delta_b2, c, 1), b11 = at(s.delta_b2, c, 8);
  }
  // μ of the upper term of the cell; the lower term has 1 − u (partition of unity).
  const T u = (x - cx) * wx;
  const T v = (y - cy) * wy;
  const T w00 = (T(1.0) - u) * (T(1.0) - v);
  const T w10 = u * (T(1.0) - v);
  const T w01 = (T(1.0) - u) * v;
  const T w11 = u * v;
  *delta_b1 = w00 * a00 + w10 * a10 + w01 * a01 + w11 * a11;
  *delta_b2 = w00 * b00 + w10 * b10 + w01 * b01 + w11 * b11;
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
