#include "src/plot/run_figures.h"

#include <filesystem>

#include "src/plot/controller_styles.h"
#include "src/plot/motion_figures.h"
#include "src/plot/torque_figures.h"

namespace adrc {

std::vector<FigureFiles> DrawRunFigures(const RunFigureData& d, const std::string& fig_dir) {
  const std::filesystem::path fig(fig_dir);
  std::filesystem::create_directories(fig);
  const std::vector<FigureSeries> series = {{d.controller, d.trace_csv}};
  const std::vector<std::string> style = ControllerLineStyles({d.controller});
  const std::string on = " (" + d.controller + " on " + d.scenario_name + ")";
  std::vector<FigureFiles> files;
  files.push_back(
      PlotPlanarPaths(d.trace_csv, (fig / "paths").string(),
                      d.controller + " on " + d.scenario_name + ": desired and actual paths"));
  files.push_back(PlotErrorComparison(series, "e_xa", "x error of the end effector [mm]",
                                      (fig / "error-x").string(),
                                      "End-effector x error (" + d.scenario_name + ")"));
  files.push_back(PlotErrorComparison(series, "e_ya", "y error of the end effector [mm]",
                                      (fig / "error-y").string(),
                                      "End-effector y error (" + d.scenario_name + ")"));
  files.push_back(PlotTrackingError(series, (fig / "tracking-error").string(),
                                    "Along- and cross-track error" + on, style));
  files.push_back(PlotHeading(series, (fig / "heading").string(), "Platform heading" + on, style));
  files.push_back(PlotTorques(d.trace_csv, TorqueColumnsOf(d.trace_csv), d.torque_limits,
                              (fig / "torques").string(), "Actuator torques" + on));
  return files;
}

int RemoveRunFigures(const std::string& fig_dir) {
  const std::filesystem::path fig(fig_dir);
  int removed = 0;
  for (const char* name : kRunFigureNames) {
    for (const char* ext : {".png", ".svg", ".gp", ".data.csv"}) {
      std::error_code ec;
      removed += std::filesystem::remove(fig / (std::string(name) + ext), ec) ? 1 : 0;
    }
  }
  std::error_code ec;
  if (std::filesystem::is_directory(fig, ec) && std::filesystem::is_empty(fig, ec))
    std::filesystem::remove(fig, ec);
  return removed;
}

}  // namespace adrc
