#include "src/sim/failure_criteria.h"

#include <cmath>

#include "src/common/number_format.h"

namespace adrc {

std::string_view FailureReasonName(FailureReason reason) {
  switch (reason) {
    case FailureReason::kNone:
      return "none";
    case FailureReason::kTrackingError:
      return "tracking error beyond the failure bound";
    case FailureReason::kSaturation:
      return "torque saturated longer than the failure bound";
    case FailureReason::kHeading:
      return "heading change beyond the failure bound";
  }
  return "unknown";
}

namespace {

std::string CheckBound(const char* field, double value, const char* unit) {
  if (value > 0 && !std::isnan(value)) return {};
  return std::string(field) + " = " + FormatNumber(value) + ": must be > 0 " + unit +
         " (or null: criterion off)";
}

}  // namespace

std::string FailureCriteria::Validate() const {
  if (auto e = CheckBound("tracking_error", tracking_error, "[m]"); !e.empty()) return e;
  if (auto e = CheckBound("saturation_time", saturation_time, "[s]"); !e.empty()) return e;
  return CheckBound("heading_change", heading_change, "[rad]");
}

}  // namespace adrc
