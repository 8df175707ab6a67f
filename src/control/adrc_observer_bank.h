#pragma once
// The front and back end of the linear ADRC controller (ladrc; fuzzy-adrc and adrc run the
// same steps in StepAdrcLaw, adrc_law.h, which the batched loop also runs in lanes): the
// nominal model evaluated at the measured (q, v), one extended state observer per task
// channel, and the feedback linearization whose applied task acceleration the observers see
// one period later.
//
// Per control period k:
//   Observe:  point_k = nominal model at (q_k, v_k) (X, Ẋ = J v, J, J̇ v, Mr, h, σ_min);
//             z_i ← ESO_i update with (X_i, Ẋ_i) and u_applied,i from period k − 1
//   (the control law computes u from z and the reference)
//   Actuate:  τ = Mr J^#(u − J̇ v) + h, clipped (see FeedbackLinearization); remembers
//             u_applied for the next Observe.
// Reset starts every observer at the first measurement (z1 = X_i, z2 = Ẋ_i, z3 = 0) with no
// input applied yet.

#include <array>

#include "src/control/controller.h"
#include "src/control/extended_state_observer.h"
#include "src/control/feedback_linearization.h"
#include "src/model/task_space.h"

namespace adrc {

class AdrcObserverBank {
 public:
  AdrcObserverBank(const ModelParams& nominal, const FeedbackLinearizationOptions& options,
                   const PerChannel<ExtendedStateObserver>& observers)
      : linearization_(nominal, options), observers_(observers) {}

  void Reset(const ControllerInput& first);
  /// Prepares the nominal model at the measured (q, v) and updates every observer.
  void Observe(const ControllerInput& in);
  /// The same with the point already prepared at (in.q, in.v) (Controller::ComputeAt).
  void ObserveAt(const ControllerInput& in, const LinearizationPoint& point);
  const ModelParams& model() const { return linearization_.model(); }
  /// Observer state z = [z1, z2, z3] of channel i after the last Observe or Reset.
  const Eigen::Vector3d& state(int i) const {
    return observers_[static_cast<std::size_t>(i)].state();
  }
  /// The torque for the task acceleration u at the observed point; fills torque, u,
  /// saturated, jacobian_sigma_min and eso_state of `out` (b1, b2 are the law's).
  void Actuate(const Eigen::Vector4d& u, ControllerOutput* out);

 private:
  FeedbackLinearization linearization_;
  PerChannel<ExtendedStateObserver> observers_;
  void UpdateObservers();

  LinearizationPoint point_;
  Eigen::Vector4d last_u_applied_ = Eigen::Vector4d::Zero();
};

}  // namespace adrc
