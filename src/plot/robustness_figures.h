#pragma once
// The figures of the robustness report (docs/robustness.md), drawn by gnuplot into
// <dir>/figures/ (PNG and SVG, see gnuplot_figures.h), and their section of report.md:
//   itae-distribution  empirical CDF of the ITAE sum per controller on a log axis
//                      (data: itae-ecdf-<controller>.csv, columns itae, fraction)
//   itae-histogram     overlaid histograms of log10 ITAE
//   error-envelope     median and 5–95 % envelope of ‖e_a‖ [mm] on a log axis
//   worst-runs         ‖e_a‖ [mm] of each controller's worst run
//                      (data: worst-<controller>.csv, columns t, e_a_mm, e_c_mm)
// The log axes of the last two start at the decade below the smallest p5 after the start
// transient (t ≥ min(1 s, duration / 10)).
//
// The input is plain data (this layer knows no study): the caller extracts it from its results.

#include <cstddef>
#include <string>
#include <vector>

namespace adrc {

/// One controller's data for the figures.
struct RobustnessFigureController {
  std::string name;
  /// ITAE sums [m·s²] of the completed runs (the non-positive ones are left out).
  std::vector<double> itae;
  /// Pointwise envelope of ‖e_a‖ [m] at envelope_time [s] (empty: none), over envelope_traces.
  std::vector<double> envelope_time, envelope_p5, envelope_p50, envelope_p95;
  long envelope_traces = 0;
  /// The worst run's index and its ‖e_a‖, ‖e_c‖ [m] at worst_time [s] (empty: none).
  long worst_index = 0;
  std::vector<double> worst_time, worst_end_effector, worst_platform;
};

struct RobustnessFigureData {
  std::string scenario_name;
  std::size_t runs = 0;  ///< runs per controller (in the titles)
  bool partial = false;  ///< an interrupted study ("partial" in the titles)
  std::vector<RobustnessFigureController> controllers;
};

/// Figure files, relative to the report directory (empty when not drawn).
struct RobustnessFigures {
  std::string itae_png, itae_svg;  ///< empirical CDFs
  std::string histogram_png, histogram_svg;
  std::string envelope_png, envelope_svg;
  std::string worst_png, worst_svg;
  std::string error;  ///< why figures are missing (gnuplot absent or failed), empty if drawn
};

/// Draws the figures into <dir>/figures/. Never throws: a failure is returned in
/// RobustnessFigures::error.
RobustnessFigures DrawRobustnessFigures(const RobustnessFigureData& data, const std::string& dir);

/// The "## Figures" section of report.md: why figures are missing, and every drawn figure with
/// its caption and a link to its SVG.
std::string RobustnessFiguresMarkdown(const RobustnessFigures& figures);

}  // namespace adrc
