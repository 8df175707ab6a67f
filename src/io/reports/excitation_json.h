#pragma once
// The design file of `adrc excite --design FILE` (schema "adrc.excitation/1"): the Fourier
// coefficients of every motion ("channels": {"V": {"center", "a", "b"}, …}), period [s],
// harmonics, ramp [s], duration [s], the limits it was designed within, its quality (condition
// number, initial condition number, largest relative limit excess, evaluations), the separable
// and inseparable parameters, the seed, the scenario and log files, and "program".

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "optim/identification/excitation.h"

namespace adrc {

inline constexpr const char* kExcitationSchema = "adrc.excitation/1";

struct ExcitationDesignReportInput {
  std::string scenario_file;  ///< as given
  std::string log_file;       ///< as given
  ExcitationLimits limits;
  std::uint64_t seed = 1;
};

nlohmann::json ExcitationDesignToJson(const ExcitationDesign& design,
                                      const ExcitationDesignReportInput& input);

/// Writes ExcitationDesignToJson to `path`, atomically.
void WriteExcitationDesign(const std::string& path, const ExcitationDesign& design,
                           const ExcitationDesignReportInput& input);

}  // namespace adrc
