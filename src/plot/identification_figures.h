#pragma once
// The torque figure of `adrc identify`: from torques.csv (columns t, tau_l, tau_r, tau_1,
// tau_2, model_tau_l, …, model_tau_2 [N m]; src/io/reports/identification_figure.h), each measured
// torque (solid) beside the model's prediction (dashed), the pitch torque tau_2 on the right
// axis (gravity-loaded, several N m).

#include <string>

#include "src/plot/gnuplot_figures.h"

namespace adrc {

/// Draws <out_stem>.{png,svg} (and keeps <out_stem>.gp). `method` names the identification
/// method in the title. Throws std::runtime_error as every figure function does.
FigureFiles PlotTorqueComparison(const std::string& data_csv, const std::string& out_stem,
                                 const std::string& method);

}  // namespace adrc
