#pragma once
// JSON forms of run results (docs/output-format.md). Deterministic: no wall-clock values, so
// the same inputs and seed give the same bytes.

#include <nlohmann/json.hpp>

#include "src/sim/closed_loop_simulator.h"

namespace adrc {

/// {"itae", "iae", "ise", "rms", "max_abs"}.
nlohmann::json ChannelMetricsToJson(const ChannelMetrics& metrics);
/// {"channels": {"x_a": {…}, …}, "sum": {…}, "control_effort", "peak_torque",
///  "jacobian_sigma_min", "duration"}.
nlohmann::json RunMetricsToJson(const RunMetrics& metrics);
/// {"status", "divergence_reason" (if diverged), "seed", "steps", "metrics"}.
nlohmann::json RunResultToJson(const RunResult& result);
/// {"version", "git_commit"} of this program.
nlohmann::json ProgramInfoJson();
/// Pretty-printed (2 spaces) with a final newline.
std::string DumpJson(const nlohmann::json& json);

}  // namespace adrc
