#pragma once
// The figures of `adrc simulate` (see gnuplot_figures.h), from the run's trace CSV:
//   paths           desired and actual paths of the end effector and the platform (x–y plane,
//                   m, equal scales)
//   error-x         end-effector x error [mm] against t
//   error-y         end-effector y error [mm] against t
//   tracking-error  along- and cross-track error [mm] of both points (motion_figures.h)
//   heading         platform heading [deg] and heading rate [deg/s] (motion_figures.h)
//   torques         demanded and applied torque per actuator, limits, saturation
//                   (torque_figures.h; the optional columns are found in the trace's header)

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "src/plot/gnuplot_figures.h"

namespace adrc {

struct RunFigureData {
  std::string trace_csv;      ///< the run's trace.csv
  std::string controller;     ///< its name, the legend of the error lines
  std::string scenario_name;  ///< for the titles
  /// Torque limits [N·m] of the actuators l, r, 1, 2 drawn in `torques`; +inf = none.
  std::array<double, 4> torque_limits = {
      std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
      std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
};

/// Draws the six figures, in the order above, into `fig_dir` (created). Throws as
/// gnuplot_figures.h says.
std::vector<FigureFiles> DrawRunFigures(const RunFigureData& data, const std::string& fig_dir);

/// The six figures' base names, in the order above.
inline constexpr std::array<const char*, 6> kRunFigureNames = {
    "paths", "error-x", "error-y", "tracking-error", "heading", "torques"};

/// Removes the files DrawRunFigures writes (NAME.png, .svg, .gp, .data.csv) from `fig_dir`,
/// and the folder if that leaves it empty: an earlier run's figures, which a run that draws
/// none must not leave beside its own outputs. Returns how many files it removed.
int RemoveRunFigures(const std::string& fig_dir);

}  // namespace adrc
