#pragma once
// One control period of the fuzzy-adrc / adrc law (FuzzyAdrcController, whose header comment
// has the equations 8–14) as one template on the scalar T: double for one run, Lanes<K> for K
// runs of the batched loop (one run per lane, each with its own gains). The operations and
// their order are the same for both, so lane i gets the bits of run i alone.
//
// Per channel i, at the nominal point of the measured (q, v) (LinearizationPointOf<T>), by
// adrc_runtime::StepAdrcChannel (adrc_runtime/adrc_law.h, which the deployed controller runs):
//   z_i ← ESO update with (X_i, Ẋ_i) and u_applied,i of the last period   (UpdateEsoState)
//   e1 = X_d,i − z1,  e2 = Ẋ_d,i − z2
//   b1, b2 = max(0, b'1 + Δb1(e1, e2)), max(0, b'2 + Δb2(e1, e2))  where fuzzy, else b'1, b'2
//   u_i = b1 fal(e1, θ1, δ1) + b2 fal(e2, θ2, δ2) − z3  (+ Ẍ_d,i where feed-forward is on)
// then τ = Mr J^#(u − J̇ v) + h, clipped (LinearizationTorqueOf), and u_applied for the next
// period. Branches are masks (fuzzy or not, feed-forward or not, per lane); fal's powers and
// the damped inverse are computed lane by lane where a lane needs them.
// Dimensions: 4 channels; z ∈ R^{4×3}; u, τ ∈ R⁴.

#include <array>

#include "src/control/controller_gains.h"
#include "src/control/extended_state_observer.h"
#include "src/control/fal.h"
#include "src/control/feedback_linearization.h"
#include "src/control/fuzzy_gain_scheduler.h"

namespace adrc {

/// One channel's gains: its observer, fal's (θ, δ, δ^(θ−1)) for e1 and e2, b'1, b'2 and the
/// fuzzy schedule (adrc_runtime/adrc_law.h, shared with the deployed controller).
using adrc_runtime::AdrcLawChannelOf;

/// The gains of one controller (double) or of K (Lanes<K>, lane i = run i's controller).
template <typename T>
struct AdrcLawOf {
  std::array<AdrcLawChannelOf<T>, 4> channels;
  TorqueLawOf<T> torque;
  MaskOf<T> fuzzy{};        ///< fuzzy-adrc (true) or adrc (false)
  MaskOf<T> feedforward{};  ///< add Ẍ_d to u
};
using AdrcLaw = AdrcLawOf<double>;

/// What the law carries from one period to the next.
template <typename T>
struct AdrcLawStateOf {
  T z[4][3] = {};  ///< z1, z2, z3 per channel
  Vec4<T> u_applied =
      Vec4<T>::Constant(T(0.0));  ///< the task acceleration applied over the last period
};

template <typename T>
struct AdrcLawOutputOf {
  Vec4<T> torque;  ///< after limits [N·m]
  Vec4<T> u;       ///< the law's task acceleration [m/s²]
  Vec4<T> b1, b2;  ///< the feedback gains used
  MaskOf<T> saturated{};
};

/// The gains of `config`'s fuzzy-adrc (use_fuzzy) or adrc law, as FuzzyAdrcController uses them.
AdrcLaw MakeAdrcLaw(const ControllerConfig& config, bool use_fuzzy);

/// The state at the first measurement: z1 = X_i, z2 = Ẋ_i, z3 = 0, no input applied yet.
template <typename T>
void ResetAdrcLawState(const LinearizationPointOf<T>& point, AdrcLawStateOf<T>* state) {
  for (int i = 0; i < 4; ++i) {
    state->z[i][0] = point.task_position[i];
    state->z[i][1] = point.task_velocity[i];
    state->z[i][2] = T(0.0);
    state->u_applied[i] = T(0.0);
  }
}

/// One control period (the header comment) with the reference (X_d, Ẋ_d, Ẍ_d). `Out` has the
/// members of AdrcLawOutputOf<T> (ControllerOutput has them too, for T = double).
template <typename T, typename Out>
void StepAdrcLaw(const AdrcLawOf<T>& law, const LinearizationPointOf<T>& point,
                 const Vec4<T>& position, const Vec4<T>& velocity, const Vec4<T>& acceleration,
                 AdrcLawStateOf<T>* state, Out* out) {
  const adrc_runtime::AdrcLawModeOf<T> mode{law.fuzzy, law.feedforward, AnyLane(law.fuzzy),
                                            AnyLane(law.feedforward)};
  for (int i = 0; i < 4; ++i) {
    // The observer sees the task acceleration actually applied over the last period (after
    // torque limits and near-singular damping), not the one the law asked for.
    T b1, b2;
    out->u[i] = adrc_runtime::StepAdrcChannel(law.channels[static_cast<std::size_t>(i)], mode,
                                              point.task_position[i], point.task_velocity[i],
                                              state->u_applied[i], position[i], velocity[i],
                                              acceleration[i], state->z[i], &b1, &b2);
    out->b1[i] = b1;
    out->b2[i] = b2;
  }
  const LinearizationResultOf<T> lin = LinearizationTorqueOf(law.torque, point, out->u);
  state->u_applied = lin.u_applied;
  out->torque = lin.torque;
  out->saturated = lin.saturated;
}

}  // namespace adrc
