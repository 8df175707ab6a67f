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

namespace adrc {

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
    const double x = std::clamp(ke_ * e, -1.0, 1.0);
    const double y = std::clamp(kec_ * edot, -1.0, 1.0);
    const int i = Cell(x);
    const int k = Cell(y);
    // μ of the upper term of the cell; the lower term has 1 − u (partition of unity).
    const double u = (x - centre_[i]) * inv_width_[i];
    const double v = (y - centre_[k]) * inv_width_[k];
    const double w00 = (1.0 - u) * (1.0 - v);
    const double w10 = u * (1.0 - v);
    const double w01 = (1.0 - u) * v;
    const double w11 = u * v;
    const Consequent& r00 = table_[i][k];
    const Consequent& r10 = table_[i + 1][k];
    const Consequent& r01 = table_[i][k + 1];
    const Consequent& r11 = table_[i + 1][k + 1];
    *delta_b1 = w00 * r00.b1 + w10 * r10.b1 + w01 * r01.b1 + w11 * r11.b1;
    *delta_b2 = w00 * r00.b2 + w10 * r10.b2 + w01 * r01.b2 + w11 * r11.b2;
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

  /// sgn(j)·(|j|/3)^shape for j in −3…3: the centre / singleton formula.
  static double TermValue(int j, double shape);

 private:
  struct Consequent {
    double b1;  // kb1 · o_{R1[i][k]}
    double b2;  // kb2 · o_{R2[i][k]}
  };

  // Index c of the cell [centre_[c], centre_[c+1]] holding x ∈ [−1, 1], c in 0…5 (branch-free).
  int Cell(double x) const {
    return static_cast<int>(x > centre_[1]) + static_cast<int>(x > centre_[2]) +
           static_cast<int>(x > centre_[3]) + static_cast<int>(x > centre_[4]) +
           static_cast<int>(x > centre_[5]);
  }

  double ke_ = 0.0;
  double kec_ = 0.0;
  std::array<double, 7> centre_{};
  std::array<double, 6> inv_width_{};  // 1 / (c_{j+1} − c_j)
  std::array<std::array<Consequent, 7>, 7> table_{};
  std::array<double, 7> singleton_{};
  FuzzyChannelParams params_;
  FuzzyRules rules_{};
};

}  // namespace adrc
