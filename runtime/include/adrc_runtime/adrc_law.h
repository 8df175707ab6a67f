#pragma once
// The observer and the feedback laws of one channel: the one implementation, shared by the
// runtime (double: controller_step.cc) and the workbench (double and Lanes<K>, one run per lane:
// src/control/adrc_law.h, extended_state_observer.h, fal.h, fuzzy_gain_scheduler.h,
// linear_adrc_controller.cc, computed_torque_controller.h). Per channel i, units of the
// channel ([m], [m/s], [m/s²]):
//
//   ESO (current estimator, UpdateEsoState):
//     p = A_d z + B_d u⁻,  z = p + L_d ([X_i, Ẋ_i] − [p1, p2]),
//     A_d = [1 h h²/2; 0 1 h; 0 0 1],  B_d = b0 [h²/2, h, 0]ᵀ,  L_d (3×2) (EsoCoefficientsOf)
//   fal (Han, paper eq. 13, FalOf):  fal(ξ, θ, δ) = |ξ|^θ sgn ξ if |ξ| > δ, else ξ δ^(θ−1),
//     |ξ|^θ by FastPower (fast_power.h), δ^(θ−1) precomputed
//   fuzzy look-up (paper eq. 14, EvaluateFuzzySchedule): x = clamp(ke e1, −1, 1),
//     y = clamp(kec e2, −1, 1); in the cell [c_i, c_i+1] × [c_k, c_k+1] holding (x, y),
//     u = (x − c_i) / (c_i+1 − c_i), v likewise, and
//     Δb = (1−u)(1−v) T[i][k] + u(1−v) T[i+1][k] + (1−u) v T[i][k+1] + u v T[i+1][k+1]
//     with T the consequent table scaled by kb1 (Δb1) or kb2 (Δb2) (the exact inference of the
//     7-term, 49-rule zero-order Sugeno system reduces to this bilinear interpolation)
//   fuzzy-adrc / adrc (StepAdrcChannel):
//     e1 = X_d,i − z1,  e2 = Ẋ_d,i − z2,
//     b1, b2 = max(0, b'1 + Δb1), max(0, b'2 + Δb2)  where fuzzy, else b'1, b'2,
//     u_i = b1 fal(e1, θ1, δ1) + b2 fal(e2, θ2, δ2) − z3  (+ Ẍ_d,i where feed-forward is on)
//   ladrc (LadrcLaw):   u_i = (kp (X_d,i − z1) + kd (Ẋ_d,i − z2) + Ẍ_d,i − z3) / b0
//   ctc-pd (CtcPdLaw):  u_i = Ẍ_d,i + kp (X_d,i − X_i) + kd (Ẋ_d,i − Ẋ_i)
//
// On Lanes<K> the branches are masks (lane_ops.h) and the cell look-up has its own overload
// (LookUpFuzzyCell, found by argument-dependent lookup in src/control/fuzzy_gain_scheduler.h).
//
// C++17, standard library only.

#include <algorithm>
#include <cmath>

#include "adrc_runtime/fast_power.h"
#include "adrc_runtime/lane_ops.h"

namespace adrc_runtime {

/// L_d (3×2), b0 and h [s] of one observer.
template <typename T>
struct EsoCoefficientsOf {
  T gain[3][2] = {};
  T b0 = T(1.0);
  T h = T(1e-3);
};

/// One period of the current estimator on z = [z1, z2, z3]: predict with the input applied
/// over the last period, correct with (y, ẏ).
template <typename T>
void UpdateEsoState(const EsoCoefficientsOf<T>& c, T y, T ydot, T u_previous, T z[3]) {
  const T h = c.h;
  const T p1 = z[0] + h * z[1] + T(0.5) * h * h * (z[2] + c.b0 * u_previous);
  const T p2 = z[1] + h * (z[2] + c.b0 * u_previous);
  const T p3 = z[2];
  const T r1 = y - p1, r2 = ydot - p2;
  z[0] = p1 + c.gain[0][0] * r1 + c.gain[0][1] * r2;
  z[1] = p2 + c.gain[1][0] * r1 + c.gain[1][1] * r2;
  z[2] = p3 + c.gain[2][0] * r1 + c.gain[2][1] * r2;
}

/// fal(ξ) with its slope δ^(θ−1) given: the linear branch for every lane, |ξ|^θ by FastPower
/// where a lane is outside δ.
template <typename T>
T FalOf(T xi, T theta, T delta, T linear_slope) {
  using std::abs;
  const T a = abs(xi);
  const MaskOf<T> inside = a <= delta;
  const T linear = xi * linear_slope;
  if (AllLanes(inside)) return linear;
  const T m = FastPower(Select(inside, T(1.0), a), theta);  // the lanes inside: 1^θ, unused
  return Select(inside, linear, Select(xi > T(0.0), m, -m));
}

/// The precomputed schedule of one channel: the input scales, the centres c_j and inverse cell
/// widths, and the consequent table scaled by kb1, kb2 (entry [7 i + k] of rule (i, k): one
/// flat array, so that a cell's four corners are at offsets 0, 1, 7 and 8 of its first).
template <typename T>
struct FuzzyScheduleOf {
  T ke = T(0.0), kec = T(0.0);
  T centre[7] = {};
  T inv_width[6] = {};  ///< 1 / (c_{j+1} − c_j)
  T delta_b1[7 * 7] = {};
  T delta_b2[7 * 7] = {};
};

/// What the bilinear interpolation needs of the cell holding (x, y): its lower corner, inverse
/// widths and the four corner values of both tables.
template <typename T>
struct FuzzyCellOf {
  T cx, wx, cy, wy;
  T a00, a10, a01, a11;  ///< Δb1 at (i, k), (i+1, k), (i, k+1), (i+1, k+1)
  T b00, b10, b01, b11;  ///< Δb2
};

/// clamp(x, −1, 1) as std::clamp: (x < −1) ? −1 : (1 < x) ? 1 : x (NaN stays NaN).
template <typename T>
T ClampUnit(T x) {
  return Select(x < T(-1.0), T(-1.0), Select(T(1.0) < x, T(1.0), x));
}

/// Index c of the cell [c_c, c_{c+1}] holding x ∈ [−1, 1], c in 0…5, on double.
template <typename T>
int FuzzyCellIndexOf(const FuzzyScheduleOf<T>& s, const T& x) {
  return static_cast<int>(x > s.centre[1]) + static_cast<int>(x > s.centre[2]) +
         static_cast<int>(x > s.centre[3]) + static_cast<int>(x > s.centre[4]) +
         static_cast<int>(x > s.centre[5]);
}

/// The cell of (x, y) ∈ [−1, 1]², on double (Lanes<K>: the overload beside Lanes).
template <typename T>
FuzzyCellOf<T> LookUpFuzzyCell(const FuzzyScheduleOf<T>& s, const T& x, const T& y) {
  const int i = FuzzyCellIndexOf(s, x);
  const int k = FuzzyCellIndexOf(s, y);
  const int c = 7 * i + k;
  return {s.centre[i],   s.inv_width[i],    s.centre[k],       s.inv_width[k],
          s.delta_b1[c], s.delta_b1[c + 7], s.delta_b1[c + 1], s.delta_b1[c + 8],
          s.delta_b2[c], s.delta_b2[c + 7], s.delta_b2[c + 1], s.delta_b2[c + 8]};
}

/// Δb1, Δb2 for the position error e and the velocity error edot (the header comment), in
/// the body of its caller: StepAdrcChannel takes it so on double (the runtime called the
/// function out of line once per channel, 4 % of a Step()), not on Lanes<8>, where the
/// inlined body is 7 % slower (register pressure; BM_AdrcLawLanes, paired).
template <typename T>
[[gnu::always_inline]] inline void EvaluateFuzzyScheduleInline(const FuzzyScheduleOf<T>& s, T e,
                                                               T edot, T* delta_b1, T* delta_b2) {
  const T x = ClampUnit(s.ke * e);
  const T y = ClampUnit(s.kec * edot);
  const FuzzyCellOf<T> k = LookUpFuzzyCell(s, x, y);
  // μ of the upper term of the cell; the lower term has 1 − u (partition of unity).
  const T u = (x - k.cx) * k.wx;
  const T v = (y - k.cy) * k.wy;
  const T w00 = (T(1.0) - u) * (T(1.0) - v);
  const T w10 = u * (T(1.0) - v);
  const T w01 = (T(1.0) - u) * v;
  const T w11 = u * v;
  *delta_b1 = w00 * k.a00 + w10 * k.a10 + w01 * k.a01 + w11 * k.a11;
  *delta_b2 = w00 * k.b00 + w10 * k.b10 + w01 * k.b01 + w11 * k.b11;
}

/// The same, inlined where the compiler chooses.
template <typename T>
void EvaluateFuzzySchedule(const FuzzyScheduleOf<T>& s, T e, T edot, T* delta_b1, T* delta_b2) {
  EvaluateFuzzyScheduleInline(s, e, edot, delta_b1, delta_b2);
}

/// One channel's gains of the fuzzy-adrc / adrc law: its observer, fal's (θ, δ, δ^(θ−1)) for
/// e1 and e2, b'1, b'2 and the fuzzy schedule.
template <typename T>
struct AdrcLawChannelOf {
  EsoCoefficientsOf<T> eso;
  T theta1 = T(0.5), delta1 = T(0.01), slope1 = T(1.0);
  T theta2 = T(0.5), delta2 = T(0.01), slope2 = T(1.0);
  T b1 = T(0.0), b2 = T(0.0);
  FuzzyScheduleOf<T> fuzzy;
};

/// Whether the fuzzy correction and the feed-forward are on (per lane), and whether any lane
/// has them (so that a law without them skips their work).
template <typename T>
struct AdrcLawModeOf {
  MaskOf<T> fuzzy;
  MaskOf<T> feedforward;
  bool any_fuzzy;
  bool any_feedforward;
};

/// One period of the fuzzy-adrc / adrc law on one channel (the header comment): updates z with
/// the measured (y, ẏ) and the task acceleration u⁻ applied over the last period, returns u_i
/// and the gains used in b1_used, b2_used. (position, velocity, acceleration) = (X_d,i, Ẋ_d,i,
/// Ẍ_d,i). Always inlined into its caller's loop over the channels, as the law's body was before
/// it was shared: its by-value lane arguments then stay in registers.
template <typename T>
[[gnu::always_inline]] inline T StepAdrcChannel(const AdrcLawChannelOf<T>& c,
                                                const AdrcLawModeOf<T>& mode, T y, T ydot,
                                                T u_previous, T position, T velocity,
                                                T acceleration, T z[3], T* b1_used, T* b2_used) {
  using std::max;
  UpdateEsoState(c.eso, y, ydot, u_previous, z);
  const T e1 = position - z[0];
  const T e2 = velocity - z[1];
  T b1 = c.b1, b2 = c.b2;
  if (mode.any_fuzzy) {
    T db1, db2;
    if constexpr (kLaneCount<T> == 1) {
      EvaluateFuzzyScheduleInline(c.fuzzy, e1, e2, &db1, &db2);
    } else {
      EvaluateFuzzySchedule(c.fuzzy, e1, e2, &db1, &db2);
    }
    b1 = Select(mode.fuzzy, max(T(0.0), b1 + db1), b1);
    b2 = Select(mode.fuzzy, max(T(0.0), b2 + db2), b2);
  }
  T u = b1 * FalOf(e1, c.theta1, c.delta1, c.slope1) +
        b2 * FalOf(e2, c.theta2, c.delta2, c.slope2) - z[2];
  if (mode.any_feedforward) u = Select(mode.feedforward, u + acceleration, u);
  *b1_used = b1;
  *b2_used = b2;
  return u;
}

/// The linear ADRC law of one channel on its observer's z (kp = ω_c², kd = 2 ω_c).
template <typename T>
T LadrcLaw(T kp, T kd, T b0, T position, T velocity, T acceleration, const T z[3]) {
  return (kp * (position - z[0]) + kd * (velocity - z[1]) + acceleration - z[2]) / b0;
}

/// The computed-torque PD law of one channel at the measured (X_i, Ẋ_i).
template <typename T>
T CtcPdLaw(T kp, T kd, T position, T velocity, T acceleration, T x, T xdot) {
  return acceleration + kp * (position - x) + kd * (velocity - xdot);
}

}  // namespace adrc_runtime
