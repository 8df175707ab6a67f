#include "src/cli/gain_files.h"

#include <cstdio>

#include "src/common/input_error.h"
#include "src/io/inputs/hardware_provenance.h"

namespace adrc::cli {

void WarnIfTunedOnOtherHardware(const GainSet& gains, const PlantHardware& hardware) {
  const std::string warning = TunedOnOtherHardwareWarning(gains, hardware);
  if (!warning.empty()) std::fprintf(stderr, "%s\n", warning.c_str());
}

std::vector<std::optional<GainSet>> LoadGainFiles(const std::vector<std::string>& files,
                                                  const std::vector<ControllerKind>& kinds,
                                                  const Scenario& base,
                                                  const std::string& controllers) {
  std::vector<std::optional<GainSet>> gain_sets(kinds.size());
  for (const std::string& file : files) {
    const GainSet g = LoadGainSetFile(file);
    bool used = false;
    for (std::size_t c = 0; c < kinds.size(); ++c) {
      if (kinds[c] != g.controller.kind) continue;
      if (gain_sets[c]) {
        throw InputError("--gains " + file + ": a second gain set for " +
                         std::string(ControllerName(kinds[c])));
      }
      Scenario check = base;
      ApplyGainSet(g, kinds[c], &check);  // validates against this scenario
      gain_sets[c] = g;
      used = true;
      WarnIfTunedOnOtherHardware(g, base.hardware);
    }
    if (!used) {
      throw InputError("--gains " + file + ": gain set for " +
                       std::string(ControllerName(g.controller.kind)) + ", which is not among " +
                       controllers);
    }
  }
  return gain_sets;
}

}  // namespace adrc::cli
