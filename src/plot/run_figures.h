#pragma once
// The figures of `adrc simulate` (see gnuplot_figures.h), from the run's trace CSV:
//   paths      desired and actual paths of the end effector and the platform (x–y plane, m)
//   error-x    end-effector x error [mm] against t
//   error-y    end-effector y error [mm] against t

#include <array>
#include <string>

#include "src/plot/gnuplot_figures.h"

namespace adrc {

struct RunFigureData {
  std::string trace_csv;      ///< the run's trace.csv
  std::string controller;     ///< its name, the legend of the error lines
  std::string scenario_name;  ///< for the titles
};

/// Draws the three figures into `fig_dir` (created). Throws as gnuplot_figures.h says.
std::array<FigureFiles, 3> DrawRunFigures(const RunFigureData& data, const std::string& fig_dir);

}  // namespace adrc
