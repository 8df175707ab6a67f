#include "src/control/linear_adrc_controller.h"

#include <limits>

#include "adrc_runtime/adrc_law.h"

namespace adrc {

namespace {

// Observers with their three discrete poles at e^{−ω_o h}, input gain b0.
PerChannel<ExtendedStateObserver> BandwidthObservers(const ControllerConfig& config) {
  PerChannel<ExtendedStateObserver> observers;
  for (std::size_t i = 0; i < observers.size(); ++i) {
    const LadrcChannelGains& g = config.ladrc[i];
    observers[i] =
        ExtendedStateObserver(ExtendedStateObserver::BandwidthGain(g.omega_o, config.sample_time),
                              g.b0, config.sample_time);
  }
  return observers;
}

}  // namespace

LinearAdrcController::LinearAdrcController(const ControllerConfig& config,
                                           const ModelParams& nominal)
    : observers_(nominal, config.linearization, BandwidthObservers(config)) {
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    const LadrcChannelGains& g = config.ladrc[i];
    Channel& c = channels_[i];
    c.kp = g.omega_c * g.omega_c;
    c.kd = 2.0 * g.omega_c;
    c.b0 = g.b0;
  }
}

void LinearAdrcController::Reset(const ControllerInput& first) { observers_.Reset(first); }

void LinearAdrcController::Compute(const ControllerInput& in, ControllerOutput* out) {
  // The LADRC input u is the task acceleration sent to the linearization; the observer sees
  // the one actually applied (after limits), scaled by b0 inside the observer.
  observers_.Observe(in);
  ApplyLaw(in, out);
}

void LinearAdrcController::ComputeAt(const ControllerInput& in, const LinearizationPoint& point,
                                     ControllerOutput* out) {
  observers_.ObserveAt(in, point);
  ApplyLaw(in, out);
}

void LinearAdrcController::ApplyLaw(const ControllerInput& in, ControllerOutput* out) {
  Eigen::Vector4d u;
  for (int i = 0; i < kChannels; ++i) {
    const Channel& c = channels_[static_cast<std::size_t>(i)];
    const Eigen::Vector3d& z = observers_.state(i);
    u[i] = adrc_runtime::LadrcLaw(c.kp, c.kd, c.b0, in.reference.position[i],
                                  in.reference.velocity[i], in.reference.acceleration[i], z.data());
  }
  observers_.Actuate(u, out);
  out->b1.setConstant(std::numeric_limits<double>::quiet_NaN());
  out->b2.setConstant(std::numeric_limits<double>::quiet_NaN());
}

}  // namespace adrc
