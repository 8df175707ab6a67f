#pragma once
// The figure of `adrc tune` (see gnuplot_figures.h), from its history.csv (columns evaluation,
// objective, best_so_far, …; src/io/tune_outputs.h):
//   convergence   the best training objective so far (line) and each evaluation's objective
//                 (points) against the evaluation index, log-scaled y

#include <string>

#include "src/plot/gnuplot_figures.h"

namespace adrc {

/// Draws `<out_stem>.{png,svg,gp}` (creating out_stem's folder) with `title` and `y_label`
/// (the objective and its unit). Throws as gnuplot_figures.h says.
FigureFiles DrawTuneConvergence(const std::string& history_csv, const std::string& out_stem,
                                const std::string& title, const std::string& y_label);

}  // namespace adrc
