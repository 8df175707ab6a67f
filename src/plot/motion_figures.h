#pragma once
// Figures of how the robot moved along its path, one line per series (a run, or one controller
// of a comparison), from trace CSVs (trace.csv or compare's figure-data, which both have the
// columns t, q_phi, e_xa, e_ya, e_xc, e_yc, dXd_xa, dXd_ya, dXd_xc, dXd_yc):
//   tracking error  2 × 2 panels: along-track and cross-track error [mm] of the end effector and
//                   of the platform against t (tracking_error.h for the frame and the signs)
//   heading         2 panels: platform heading φ [deg] and heading rate φ̇ [deg/s] against t
// The derived values go to <out_stem>.data.csv (per series k the columns t_k, along_a_k,
// cross_a_k, along_c_k, cross_c_k, or t_k, phi_deg_k, phi_rate_k; series shorter than the longest
// are padded with empty fields, which gnuplot skips). Each series is thinned to at most
// max_points_per_line rows (every N-th, after the derivatives are taken on every row).
// Series k is drawn with line type k (line_styles: controller_styles.h). Throws as
// gnuplot_figures.h says (a missing column names the column and the file).

#include <string>
#include <vector>

#include "src/plot/gnuplot_figures.h"

namespace adrc {

FigureFiles PlotTrackingError(const std::vector<FigureSeries>& series, const std::string& out_stem,
                              const std::string& title,
                              const std::vector<std::string>& line_styles = {},
                              int max_points_per_line = 3000);

FigureFiles PlotHeading(const std::vector<FigureSeries>& series, const std::string& out_stem,
                        const std::string& title, const std::vector<std::string>& line_styles = {},
                        int max_points_per_line = 3000);

}  // namespace adrc
