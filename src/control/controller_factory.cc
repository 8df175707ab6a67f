#include "src/control/computed_torque_controller.h"
#include "src/control/controller.h"
#include "src/control/fuzzy_adrc_controller.h"
#include "src/control/linear_adrc_controller.h"

namespace adrc {

std::unique_ptr<Controller> MakeController(const ControllerConfig& config,
                                           const ModelParams& nominal) {
  switch (config.kind) {
    case ControllerKind::kFuzzyAdrc:
      return std::make_unique<FuzzyAdrcController>(config, nominal, /*use_fuzzy=*/true);
    case ControllerKind::kAdrc:
      return std::make_unique<FuzzyAdrcController>(config, nominal, /*use_fuzzy=*/false);
    case ControllerKind::kLadrc:
      return std::make_unique<LinearAdrcController>(config, nominal);
    case ControllerKind::kCtcPd:
      return std::make_unique<ComputedTorqueController>(config, nominal);
  }
  return nullptr;
}

}  // namespace adrc
