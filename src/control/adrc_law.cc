#include "src/control/adrc_law.h"

#include <cmath>

namespace adrc {

AdrcLaw MakeAdrcLaw(const ControllerConfig& config, bool use_fuzzy) {
  AdrcLaw law;
  for (std::size_t i = 0; i < law.channels.size(); ++i) {
    AdrcLawChannelOf<double>& c = law.channels[i];
    const EsoGains& g = config.adrc.eso[i];
    // The paper's ESO (11), b0 = 1.
    c.eso =
        ExtendedStateObserver(ExtendedStateObserver::PaperGain(g.gamma1, g.gamma2, g.gamma3, g.eta1,
                                                               g.eta2, config.sample_time),
                              1.0, config.sample_time)
            .coefficients();
    const NonlinearFeedbackGains& f = config.adrc.feedback[i];
    const FalFunction fal1(f.theta1, f.delta1), fal2(f.theta2, f.delta2);
    c.theta1 = fal1.theta;
    c.delta1 = fal1.delta;
    c.slope1 = fal1.linear_slope;
    c.theta2 = fal2.theta;
    c.delta2 = fal2.delta;
    c.slope2 = fal2.linear_slope;
    c.b1 = f.b1;
    c.b2 = f.b2;
    c.fuzzy = FuzzyGainScheduler(config.adrc.fuzzy[i], config.adrc.rules).schedule();
  }
  law.torque = MakeTorqueLaw(config.linearization);
  law.fuzzy = use_fuzzy;
  law.feedforward = config.feedforward;
  return law;
}

}  // namespace adrc
