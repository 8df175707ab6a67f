#pragma once
// What a tune's user should know about its result beyond the objective (docs/tuning.md#
// diagnostics):
//   ideal hardware: a scenario whose sensors have no noise, bias or quantization and whose
//     drives have no torque limit gives the search nothing to trade the tracking against: high
//     observer and feedback gains cost nothing there, so the optimum runs to the bounds of the
//     space (with torques no robot has). One warning, before the search.
//   dimensions at a bound: those whose best unit-cube coordinate x lies within `tolerance` of
//     0 or 1 (1 % of the search range, on the log scale for a log dimension): the optimum may
//     lie beyond the bound, so widen it, or constrain what makes the gain large.

#include <optional>
#include <string>
#include <vector>

#include "optim/tuner/search_space.h"
#include "src/sim/scenario.h"

namespace adrc {

/// The warning line for a tune on ideal hardware (no sensor noise, bias or quantization, no
/// torque limit on any drive), or nothing.
std::optional<std::string> IdealHardwareWarning(const PlantHardware& hardware);

struct BoundContact {
  std::string label;   ///< SearchDimension::Label(), e.g. "adrc.feedback.b1[y_a]"
  bool upper = false;  ///< at the upper bound (else the lower)
  double value = 0.0;  ///< the best gain
  double bound = 0.0;  ///< the bound it is close to
  double unit = 0.0;   ///< its unit-cube coordinate x ∈ [0, 1]
};

/// The dimensions of `best_x` (unit cube) within `tolerance` of a bound, in dimension order.
std::vector<BoundContact> DimensionsAtBounds(const SearchSpace& space,
                                             const std::vector<double>& best_x,
                                             double tolerance = 0.01);

}  // namespace adrc
