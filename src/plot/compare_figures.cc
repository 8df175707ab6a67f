#include "src/plot/compare_figures.h"

#include <filesystem>

namespace adrc {

std::array<FigureFiles, 3> DrawCompareFigures(const CompareFigureData& d,
                                              const std::string& fig_dir) {
  const std::filesystem::path fig(fig_dir);
  std::filesystem::create_directories(fig);
  auto data = [&](const std::string& name) {
    return (std::filesystem::path(d.data_dir) / (name + ".csv")).string();
  };
  const std::string& main = d.controllers.front();
  std::array<FigureFiles, 3> files;
  files[0] = PlotPlanarPaths(data(main), (fig / "fig2-paths").string(),
                             main + " on " + d.scenario_name + ": desired and actual paths");
  std::vector<FigureSeries> series;
  for (const std::string& name : d.controllers) {
    if (name == "fuzzy-adrc" || name == "adrc") series.push_back({name, data(name)});
  }
  if (series.empty()) series.push_back({main, data(main)});
  const std::string seed = ", seed " + std::to_string(d.first_seed) + " (" + d.scenario_name + ")";
  files[1] = PlotErrorComparison(series, "e_xa", "x error of the end effector [mm]",
                                 (fig / "fig3-error-x").string(), "End-effector x error" + seed);
  files[2] = PlotErrorComparison(series, "e_ya", "y error of the end effector [mm]",
                                 (fig / "fig4-error-y").string(), "End-effector y error" + seed);
  return files;
}

}  // namespace adrc
