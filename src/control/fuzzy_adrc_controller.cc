#include "src/control/fuzzy_adrc_controller.h"

#include <algorithm>

namespace adrc {

namespace {

// The paper's ESO (11) per channel, b0 = 1.
PerChannel<ExtendedStateObserver> PaperObservers(const ControllerConfig& config) {
  PerChannel<ExtendedStateObserver> observers;
  for (std::size_t i = 0; i < observers.size(); ++i) {
    const EsoGains& g = config.adrc.eso[i];
    observers[i] =
        ExtendedStateObserver(ExtendedStateObserver::PaperGain(g.gamma1, g.gamma2, g.gamma3, g.eta1,
                                                               g.eta2, config.sample_time),
                              1.0, config.sample_time);
  }
  return observers;
}

}  // namespace

FuzzyAdrcController::FuzzyAdrcController(const ControllerConfig& config, const ModelParams& nominal,
                                         bool use_fuzzy)
    : observers_(nominal, config.linearization, PaperObservers(config)),
      use_fuzzy_(use_fuzzy),
      feedforward_(config.feedforward) {
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    const NonlinearFeedbackGains& f = config.adrc.feedback[i];
    Channel& c = channels_[i];
    c.fal1 = FalFunction(f.theta1, f.delta1);
    c.fal2 = FalFunction(f.theta2, f.delta2);
    c.b1 = f.b1;
    c.b2 = f.b2;
    c.fuzzy = FuzzyGainScheduler(config.adrc.fuzzy[i], config.adrc.rules);
  }
}

void FuzzyAdrcController::Reset(const ControllerInput& first) { observers_.Reset(first); }

void FuzzyAdrcController::Compute(const ControllerInput& in, ControllerOutput* out) {
  observers_.Observe(in);
  ApplyLaw(in, out);
}

void FuzzyAdrcController::ComputeAt(const ControllerInput& in, const LinearizationPoint& point,
                                    ControllerOutput* out) {
  observers_.ObserveAt(in, point);
  ApplyLaw(in, out);
}

void FuzzyAdrcController::ApplyLaw(const ControllerInput& in, ControllerOutput* out) {
  Eigen::Vector4d u;
  for (int i = 0; i < kChannels; ++i) {
    const Channel& c = channels_[static_cast<std::size_t>(i)];
    const Eigen::Vector3d& z = observers_.state(i);
    const double e1 = in.reference.position[i] - z[0];
    const double e2 = in.reference.velocity[i] - z[1];
    double b1 = c.b1, b2 = c.b2;
    if (use_fuzzy_) {
      double db1, db2;
      c.fuzzy.Evaluate(e1, e2, &db1, &db2);
      b1 = std::max(0.0, b1 + db1);
      b2 = std::max(0.0, b2 + db2);
    }
    u[i] = b1 * c.fal1(e1) + b2 * c.fal2(e2) - z[2];
    if (feedforward_) u[i] += in.reference.acceleration[i];  // the runtime adds it the same way
    out->b1[i] = b1;
    out->b2[i] = b2;
  }
  observers_.Actuate(u, out);
}

}  // namespace adrc
