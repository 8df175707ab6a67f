#pragma once
// `--gains FILE` (repeatable) of compare and robustness: each gain-set file replaces the
// configuration of the one controller of its kind.

#include <optional>
#include <string>
#include <vector>

#include "src/io/inputs/gain_set_json.h"
#include "src/sim/scenario.h"

namespace adrc::cli {

/// Per controller of `kinds`, the gain set of `files` made for it (checked against `base`), or
/// nothing. Throws InputError for a second gain set of one controller, or a gain set of a
/// controller not in `kinds` ("…, which is not among " + `controllers`). Prints one warning
/// line per gain set tuned on other hardware than base's (WarnIfTunedOnOtherHardware).
std::vector<std::optional<GainSet>> LoadGainFiles(const std::vector<std::string>& files,
                                                  const std::vector<ControllerKind>& kinds,
                                                  const Scenario& base,
                                                  const std::string& controllers);

/// Prints TunedOnOtherHardwareWarning(gains, hardware) to stderr, if any (one line).
void WarnIfTunedOnOtherHardware(const GainSet& gains, const PlantHardware& hardware);

}  // namespace adrc::cli
