#pragma once
// A run's record: the fields that make a run the same run. One definition, VisitRunRecord, for
// every place that needs them:
//   * runs.json's per-run record of `adrc robustness` (RunRecordJson, written, read back by
//     --resume; src/io/reports/robustness_runs_json.h),
//   * `adrc simulate --replay`'s check that the replay gave the recorded run (CheckReplay compares
//     RunRecordJson of the replay with the recorded one),
//   * a study's worst-run replay check and the tests' comparisons (SameRecord).
// A field added here is written, read, compared and checked everywhere at once.
//
// Not in the record (a run with the same record may differ in them): the seed, the final state,
// the channel sums (recomputed from the channels), the window metrics, and the deployment
// metrics other than kRecordedActuatorField and the heading excursion.

#include <array>
#include <cstddef>
#include <string_view>

#include "src/batch/robustness_analysis.h"  // kRecordedActuatorField, kRecordedActuatorFieldNames
#include "src/sim/closed_loop_simulator.h"

namespace adrc {

/// The channel metrics of a record, one array [x_a, y_a, x_c, y_c] each.
inline constexpr std::array<std::string_view, 5> kRecordedChannelFieldNames = {"itae", "iae", "ise",
                                                                               "rms", "max_abs"};
inline constexpr std::array<double ChannelMetrics::*, 5> kRecordedChannelField = {
    &ChannelMetrics::itae, &ChannelMetrics::iae, &ChannelMetrics::ise, &ChannelMetrics::rms,
    &ChannelMetrics::max_abs};

/// The divergence and failure reasons a finished run may record.
inline constexpr std::array<DivergenceReason, 2> kRecordedDivergenceReasons = {
    DivergenceReason::kNonFiniteState, DivergenceReason::kErrorBound};
inline constexpr std::array<FailureReason, 3> kRecordedFailureReasons = {
    FailureReason::kTrackingError, FailureReason::kSaturation, FailureReason::kHeading};

/// Calls `visit` once per field of a run's record, in this order (runs.json's reader reads them
/// in it, so that the first missing key is the one named). Each call gets the field's key and
/// `get`, a generic accessor: get(result) (or get(result, i), i < 4, for an array) is the field
/// of a RunResult, const or not.
///   visit.Status("status", get)                                       RunStatus
///   visit.Reason("divergence_reason", get, recorded, values, names)   DivergenceReason,
///   visit.Reason("failure_reason", get, recorded, values, names)      FailureReason: only when
///       recorded(result) (the run diverged / failed); `values` the reasons allowed, names(value)
///       the reason's name
///   visit.Count("steps", get)                                         long
///   visit.Array(key, get)      the channel metrics (kRecordedChannelFieldNames) per channel,
///                              then kRecordedActuatorFieldNames per actuator: double [4]
///   visit.Number(key, get)     heading_excursion, control_effort, peak_torque,
///                              jacobian_sigma_min, duration: double
template <typename Visitor>
void VisitRunRecord(Visitor&& visit) {
  visit.Status(
      "status", [](auto& r) -> auto& { return r.status; });
  visit.Reason(
      "divergence_reason", [](auto& r) -> auto& { return r.divergence; },
      [](const RunResult& r) { return r.status == RunStatus::kDiverged; },
      kRecordedDivergenceReasons, DivergenceReasonName);
  visit.Reason(
      "failure_reason", [](auto& r) -> auto& { return r.failure; },
      [](const RunResult& r) { return r.status == RunStatus::kFailed; }, kRecordedFailureReasons,
      FailureReasonName);
  visit.Count(
      "steps", [](auto& r) -> auto& { return r.steps; });
  for (std::size_t f = 0; f < kRecordedChannelField.size(); ++f) {
    visit.Array(
        kRecordedChannelFieldNames[f], [f](auto& r, std::size_t i) -> auto& {
          return r.metrics.channel[i].*kRecordedChannelField[f];
        });
  }
  for (std::size_t f = 0; f < kRecordedActuatorField.size(); ++f) {
    visit.Array(
        kRecordedActuatorFieldNames[f], [f](auto& r, std::size_t i) -> auto& {
          return r.metrics.deployment.actuator[i].*kRecordedActuatorField[f];
        });
  }
  visit.Number(
      "heading_excursion", [](auto& r) -> auto& { return r.metrics.deployment.heading_excursion; });
  visit.Number(
      "control_effort", [](auto& r) -> auto& { return r.metrics.control_effort; });
  visit.Number(
      "peak_torque", [](auto& r) -> auto& { return r.metrics.peak_torque; });
  visit.Number(
      "jacobian_sigma_min", [](auto& r) -> auto& { return r.metrics.jacobian_sigma_min; });
  visit.Number(
      "duration", [](auto& r) -> auto& { return r.metrics.duration; });
}

/// The length of a record's arrays: the channels x_a, y_a, x_c, y_c, the actuators τ_l, τ_r,
/// τ1, τ2.
inline constexpr std::size_t kRecordArraySize = 4;
static_assert(std::tuple_size_v<decltype(RunMetrics::channel)> == kRecordArraySize);
static_assert(std::tuple_size_v<decltype(DeploymentMetrics::actuator)> == kRecordArraySize);

/// True when two results have the same record (VisitRunRecord: every field compared with ==,
/// the reasons when recorded).
bool SameRecord(const RunResult& a, const RunResult& b);

}  // namespace adrc
