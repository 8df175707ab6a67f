#pragma once
// --perturb-from FILE of `adrc robustness` and `adrc tune`: the plants' parameters drawn from an
// identification's estimate and covariance (src/batch/identified_distribution.h,
// docs/robustness.md "Plants from an identification"). It combines with the hardware and
// disturbance items of --perturb (torque_limit=20%, latency=…, amplitude=…, hold=…); plant
// parameter items given on the command line are refused with it, those of a default (the
// scenario's robustness section, tune's default masses=20%,inertias=20%) are replaced by it.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "src/batch/plant_perturbation.h"

namespace adrc::cli {

void AddPerturbFromOption(CLI::App* cmd, std::optional<std::string>* file);

/// Loads FILE (InputError naming the file, the JSON path, the value and what is allowed) and
/// makes it the source of `spec`'s plant parameters. `perturb_given`: spec's parameters came from
/// --perturb `perturb_text` (then refused), else they are dropped.
void ApplyPerturbFrom(const std::string& file, bool perturb_given, const std::string& perturb_text,
                      PerturbationSpec* spec);

}  // namespace adrc::cli
