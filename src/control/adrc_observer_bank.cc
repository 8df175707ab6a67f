#include "src/control/adrc_observer_bank.h"

namespace adrc {

void AdrcObserverBank::Reset(const ControllerInput& first) {
  linearization_.Prepare(first.q, first.v, &point_);
  for (int i = 0; i < kChannels; ++i) {
    observers_[static_cast<std::size_t>(i)].Reset(point_.task_position[i], point_.task_velocity[i]);
  }
  last_u_applied_.setZero();
}

void AdrcObserverBank::Observe(const ControllerInput& in) {
  linearization_.Prepare(in.q, in.v, &point_);
  UpdateObservers();
}

void AdrcObserverBank::ObserveAt(const ControllerInput&, const LinearizationPoint& point) {
  point_ = point;
  UpdateObservers();
}

void AdrcObserverBank::UpdateObservers() {
  for (int i = 0; i < kChannels; ++i) {
    // The observer sees the task acceleration actually applied over the last period (after
    // torque limits and near-singular damping), not the one the law asked for.
    observers_[static_cast<std::size_t>(i)].Update(point_.task_position[i], point_.task_velocity[i],
                                                   last_u_applied_[i]);
  }
}

void AdrcObserverBank::Actuate(const Eigen::Vector4d& u, ControllerOutput* out) {
  const LinearizationResult lin = linearization_.Torque(point_, u);
  last_u_applied_ = lin.u_applied;
  out->torque = lin.torque;
  out->u = u;
  out->saturated = lin.saturated;
  out->jacobian_sigma_min = point_.sigma_min;
  for (int i = 0; i < kChannels; ++i) out->eso_state.row(i) = state(i).transpose();
}

}  // namespace adrc
