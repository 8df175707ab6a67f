#pragma once
// The figure of `adrc tune` (see gnuplot_figures.h), from its history.csv (columns evaluation,
// objective, best_so_far, …; src/io/reports/tune_outputs.h):
//   convergence   the best training objective so far (line) and each evaluation's objective
//                 (points) against the evaluation index, log-scaled y
// and of `adrc tune --pareto`, from its pareto.csv (columns objective, metric, dominated, knee):
//   pareto        the training objective against the metric: every point, the non-dominated
//                 ones joined in sweep order (a dominated point leaves a gap), the knee marked

#include <string>

#include "src/plot/gnuplot_figures.h"

namespace adrc {

/// Draws `<out_stem>.{png,svg,gp}` (creating out_stem's folder) with `title` and `y_label`
/// (the objective and its unit). Throws as gnuplot_figures.h says.
FigureFiles DrawTuneConvergence(const std::string& history_csv, const std::string& out_stem,
                                const std::string& title, const std::string& y_label);
/// Draws `<out_stem>.{png,svg,gp}` of a front; `x_label` names the metric and its unit.
FigureFiles DrawParetoFront(const std::string& pareto_csv, const std::string& out_stem,
                            const std::string& title, const std::string& x_label,
                            const std::string& y_label);

}  // namespace adrc
