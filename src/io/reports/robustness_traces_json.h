#pragma once
// DIR/envelope-traces.json of an interrupted `adrc robustness` ("adrc.robustness-traces/1",
// docs/robustness.md#resuming): the error-norm traces of the envelope runs that finished, so
// that --resume does not simulate them again. Written beside runs.json while the study is
// partial, removed once it is complete.
//
// {"schema", "job" (RobustnessJobJson: the traces belong to this job only), "every" (control
// steps between rows), "traces": one line per trace {"controller", "index", "time" [s],
// "end_effector" [m], "platform" [m]}} with exact doubles (they round-trip), so the envelope
// of a resumed study is byte-identical to that of an uninterrupted one.

#include <cstddef>
#include <ostream>
#include <string>

#include "src/batch/robustness_study.h"

namespace adrc {

inline constexpr const char* kRobustnessTracesSchema = "adrc.robustness-traces/1";
inline constexpr const char* kRobustnessTracesFile = "envelope-traces.json";

/// The traces of study.envelope_traces whose run the controller completed.
void WriteRobustnessTracesJson(std::ostream& out, const RobustnessStudy& study);

/// Reads the traces of `file` into study->envelope_traces[controller][index]. Returns how many;
/// 0 with the reason in *why when the file is not of this job, not a traces file or malformed
/// (the runs are then simulated again: nothing is lost but time).
std::size_t LoadEnvelopeTraces(const std::string& file, RobustnessStudy* study, std::string* why);

}  // namespace adrc
