#include "src/control/linear_adrc_controller.h"

#include <limits>

namespace adrc {

LinearAdrcController::LinearAdrcController(const ControllerConfig& config,
                                           const ModelParams& nominal)
    : linearization_(nominal, config.linearization) {
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    const LadrcChannelGains& g = config.ladrc[i];
    Channel& c = channels_[i];
    c.eso =
        ExtendedStateObserver(ExtendedStateObserver::BandwidthGain(g.omega_o, config.sample_time),
                              g.b0, config.sample_time);
    c.kp = g.omega_c * g.omega_c;
    c.kd = 2.0 * g.omega_c;
    c.b0 = g.b0;
  }
}

void LinearAdrcController::Reset(const ControllerInput& first) {
  linearization_.Prepare(first.q, first.v, &point_);
  for (int i = 0; i < 4; ++i) {
    channels_[static_cast<std::size_t>(i)].eso.Reset(point_.task_position[i],
                                                     point_.task_velocity[i]);
  }
  last_u_applied_.setZero();
}

void LinearAdrcController::Compute(const ControllerInput& in, ControllerOutput* out) {
  linearization_.Prepare(in.q, in.v, &point_);
  Eigen::Vector4d u;
  for (int i = 0; i < 4; ++i) {
    Channel& c = channels_[static_cast<std::size_t>(i)];
    // The LADRC input u is the task acceleration sent to the linearization; the observer
    // sees the one actually applied (after limits), scaled by b0 inside the observer.
    c.eso.Update(point_.task_position[i], point_.task_velocity[i], last_u_applied_[i]);
    const Eigen::Vector3d& z = c.eso.state();
    u[i] = (c.kp * (in.reference.position[i] - z[0]) + c.kd * (in.reference.velocity[i] - z[1]) +
            in.reference.acceleration[i] - z[2]) /
           c.b0;
    out->eso_state.row(i) = z.transpose();
  }
  const LinearizationResult lin = linearization_.Torque(point_, u);
  last_u_applied_ = lin.u_applied;
  out->torque = lin.torque;
  out->u = u;
  out->saturated = lin.saturated;
  out->jacobian_sigma_min = point_.sigma_min;
  out->b1.setConstant(std::numeric_limits<double>::quiet_NaN());
  out->b2.setConstant(std::numeric_limits<double>::quiet_NaN());
}

}  // namespace adrc
