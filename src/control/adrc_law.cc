#include "src/control/adrc_law.h"

#include "adrc_runtime/law_coefficients.h"

namespace adrc {

AdrcLaw MakeAdrcLaw(const ControllerConfig& config, bool use_fuzzy) {
  AdrcLaw law;
  for (std::size_t i = 0; i < law.channels.size(); ++i) {
    law.channels[i] = adrc_runtime::MakeAdrcLawChannel(
        config.adrc.eso[i], config.adrc.feedback[i], config.adrc.fuzzy[i],
        config.adrc.rules.delta_b1, config.adrc.rules.delta_b2, config.sample_time);
  }
  law.torque = MakeTorqueLaw(config.linearization);
  law.fuzzy = use_fuzzy;
  law.feedforward = config.feedforward;
  return law;
}

}  // namespace adrc
