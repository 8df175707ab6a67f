#include "src/cli/perturb_from.h"

#include <memory>

#include "src/common/input_error.h"
#include "src/io/inputs/identified_distribution_json.h"

namespace adrc::cli {

void AddPerturbFromOption(CLI::App* cmd, std::optional<std::string>* file) {
  cmd->add_option("--perturb-from", *file,
                  "Draw the plants' parameters from an identification (identified.json of adrc "
                  "identify): its estimate and covariance, the unidentifiable ones uniform +-20 % "
                  "(docs/robustness.md); --perturb may add hardware and disturbance items");
}

void ApplyPerturbFrom(const std::string& file, bool perturb_given, const std::string& perturb_text,
                      PerturbationSpec* spec) {
  if (perturb_given && !spec->parameters.empty()) {
    throw InputError("--perturb " + perturb_text + ": with --perturb-from " + file +
                     " the plant parameters come from the identification; --perturb may give "
                     "only hardware and disturbance items (torque_limit=…, latency=…, "
                     "amplitude=…, hold=…), not \"" +
                     spec->parameters.front().name + "\"");
  }
  spec->parameters.clear();
  spec->identified =
      std::make_shared<const IdentifiedPlantDistribution>(LoadIdentifiedDistribution(file));
}

}  // namespace adrc::cli
