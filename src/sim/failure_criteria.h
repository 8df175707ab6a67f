#pragma once
// When a run that neither diverged nor was interrupted still fails as a deployment would: the
// criteria a control engineer checks before putting a gain set on a robot. A run stops with
// RunStatus::kFailed at the first control step where one trips (checked in this order):
//   tracking:   max_i |e_i(t_k)| > tracking_error                        [m]
//   saturation: some actuator at or beyond its torque limit on every step of a stretch
//               longer than saturation_time                              [s]
//   heading:    |φ(t_k) − φ(0)| > heading_change (φ unwrapped)           [rad]
// Each bound may be +inf (criterion off).

#include <limits>
#include <string>
#include <string_view>

namespace adrc {

enum class FailureReason { kNone, kTrackingError, kSaturation, kHeading };
std::string_view FailureReasonName(FailureReason reason);

struct FailureCriteria {
  static constexpr double kOff = std::numeric_limits<double>::infinity();
  double tracking_error = 0.1;   ///< [m]
  double saturation_time = 0.5;  ///< [s]
  double heading_change = kOff;  ///< [rad]

  /// Every criterion off (a run then ends only as completed, diverged or interrupted).
  static FailureCriteria Off() { return {kOff, kOff, kOff}; }

  /// Empty when valid, else "<field> = <value>: <rule>" relative to the criteria object.
  std::string Validate() const;
};

}  // namespace adrc
