#pragma once
// report.json of `adrc robustness` ("adrc.robustness/1", docs/robustness.md): the study's
// settings and, per controller, the statistics of robustness_analysis.h, the paired comparison
// with the reference, the worst runs (with their replay commands) and the sensitivities.
//
// The file is deterministic: it holds no wall-clock value, thread count or host name, so the
// same command gives the same bytes whatever --threads is.

#include <nlohmann/json.hpp>

#include "src/batch/robustness_study.h"

namespace adrc {

inline constexpr const char* kRobustnessReportSchema = "adrc.robustness/1";

/// report.json (keys in a fixed, readable order).
nlohmann::ordered_json RobustnessReportJson(const RobustnessStudy& study);

/// Writes study.out_dir/runs.json alone, atomically.
void WriteRobustnessRunsFile(const RobustnessStudy& study);

/// Writes what --resume reads (the envelope traces, then runs.json), atomically: the runs of a
/// finished study, saved before its analysis, so that a resume simulates nothing.
void WriteRobustnessResumeFiles(const RobustnessStudy& study);

/// Writes runs.json (robustness_runs_json.h; not again when `runs_saved`: the
/// WriteRobustnessResumeFiles of this study wrote the same bytes) and report.json into
/// study.out_dir, atomically; a partial study also its envelope-traces.json
/// (robustness_traces_json.h), which a complete one removes. Throws std::system_error on a
/// file-system failure.
void WriteRobustnessJsonFiles(const RobustnessStudy& study, bool runs_saved);

}  // namespace adrc
