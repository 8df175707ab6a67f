#pragma once
// The hardware a gain set was tuned on, recorded in its provenance by `adrc tune`
// (docs/output-format.md#gain-sets):
//   "provenance": {"hardware": {"hash": HardwareHash, "summary": HardwareSummary,
//                               "torque_limit": [τ_l, τ_r, τ1, τ2] N·m (null = no limit),
//                               "known_to_controller": whether the controller clipped to them}}
// A gain set holds controller parameters only; the record lets `simulate`, `compare` and
// `robustness` warn when it runs on other hardware, and `adrc export` take the torque limits
// of the robot it was tuned for when no --scenario names the robot.

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "src/io/inputs/gain_set_json.h"

namespace adrc {

/// The provenance.hardware record of `hardware`.
nlohmann::json HardwareProvenanceJson(const PlantHardware& hardware);

/// "warning: <gains file> was tuned on other hardware (<its summary>); this scenario's plant has
/// <summary>" when the gain set's provenance.hardware.hash differs from HardwareHash(hardware);
/// empty when it is the same or the gain set has no hardware record.
std::string TunedOnOtherHardwareWarning(const GainSet& gains, const PlantHardware& hardware);

/// provenance.hardware.summary (else "hash <hash>", else "unknown hardware").
std::string ProvenanceHardwareSummary(const GainSet& gains);

/// provenance.hardware.torque_limit, if the gain set has one (none when the record says the
/// controller did not know them: it is deployed as it was tuned). Throws InputError naming the
/// path when it is not 4 positive numbers or nulls.
std::optional<std::array<double, 4>> ProvenanceTorqueLimits(const GainSet& gains);

}  // namespace adrc
