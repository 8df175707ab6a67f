#pragma once
// The figures of `adrc compare` (the paper's Figs. 2–4, see gnuplot_figures.h), from the figure
// data of the first seed of every controller (<data_dir>/<controller>.csv):
//   fig2-paths      desired and actual paths of the first controller (equal scales)
//   fig3-error-x    end-effector x error [mm] of fuzzy-adrc and adrc (those among the
//                   controllers; else the first controller)
//   fig4-error-y    the same for y
//   tracking-error  along- and cross-track error [mm] of both points, every controller
//   heading         platform heading [deg] and heading rate [deg/s], every controller
// Each controller keeps its look (colour, dash, width: controller_styles.h) in every figure;
// the widest lines are drawn first, so that none hides another.

#include <cstdint>
#include <string>
#include <vector>

#include "src/plot/gnuplot_figures.h"

namespace adrc {

struct CompareFigureData {
  std::vector<std::string> controllers;  ///< names, the first is the main one
  std::string data_dir;                  ///< holds <controller>.csv
  std::string scenario_name;
  std::uint64_t first_seed = 0;
};

/// Draws the five figures, in the order above, into `fig_dir` (created). Throws as
/// gnuplot_figures.h says.
std::vector<FigureFiles> DrawCompareFigures(const CompareFigureData& data,
                                            const std::string& fig_dir);

}  // namespace adrc
