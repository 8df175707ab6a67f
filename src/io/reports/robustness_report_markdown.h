#pragma once
// report.md of `adrc robustness` (docs/robustness.md) and the summary table printed on stdout:
// the study's settings, the ITAE summary with the paired comparison against the reference, the
// figures section (drawn and captioned by src/plot/robustness_figures.h), sensitivities, worst
// runs with their replay commands, per-channel statistics and the definitions.

#include <string>

#include "src/batch/robustness_study.h"

namespace adrc {

/// report.md; `figures` is the Markdown of the figures section ("## Figures\n\n…").
std::string RobustnessReportMarkdown(const RobustnessStudy& study, const std::string& figures);

/// Writes RobustnessReportMarkdown into study.out_dir/report.md, atomically. Throws
/// std::system_error on a file-system failure.
void WriteRobustnessMarkdown(const RobustnessStudy& study, const std::string& figures);

/// Plain-text summary table for stdout.
std::string RobustnessSummaryText(const RobustnessStudy& study);

}  // namespace adrc
