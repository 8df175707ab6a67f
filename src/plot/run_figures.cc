#include "src/plot/run_figures.h"

#include <filesystem>

namespace adrc {

std::array<FigureFiles, 3> DrawRunFigures(const RunFigureData& d, const std::string& fig_dir) {
  const std::filesystem::path fig(fig_dir);
  std::filesystem::create_directories(fig);
  const std::vector<FigureSeries> series = {{d.controller, d.trace_csv}};
  std::array<FigureFiles, 3> files;
  files[0] =
      PlotPlanarPaths(d.trace_csv, (fig / "paths").string(),
                      d.controller + " on " + d.scenario_name + ": desired and actual paths");
  files[1] = PlotErrorComparison(series, "e_xa", "x error of the end effector [mm]",
                                 (fig / "error-x").string(),
                                 "End-effector x error (" + d.scenario_name + ")");
  files[2] = PlotErrorComparison(series, "e_ya", "y error of the end effector [mm]",
                                 (fig / "error-y").string(),
                                 "End-effector y error (" + d.scenario_name + ")");
  return files;
}

}  // namespace adrc
