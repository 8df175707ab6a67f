#include "src/plot/compare_figures.h"

#include <filesystem>

#include "src/plot/controller_styles.h"
#include "src/plot/motion_figures.h"

namespace adrc {

namespace {

// The series of `names` (widest line first) and their line styles, in that order.
std::vector<FigureSeries> StyledSeries(const std::vector<std::string>& names,
                                       const std::string& data_dir,
                                       std::vector<std::string>* styles) {
  std::vector<FigureSeries> series;
  std::vector<std::string> ordered;
  for (const std::size_t k : WidestFirst(names)) {
    series.push_back({names[k], (std::filesystem::path(data_dir) / (names[k] + ".csv")).string()});
    ordered.push_back(names[k]);
  }
  *styles = ControllerLineStyles(ordered);
  return series;
}

}  // namespace

std::vector<FigureFiles> DrawCompareFigures(const CompareFigureData& d,
                                            const std::string& fig_dir) {
  const std::filesystem::path fig(fig_dir);
  std::filesystem::create_directories(fig);
  const std::string& main = d.controllers.front();
  std::vector<FigureFiles> files(5);
  files[0] = PlotPlanarPaths((std::filesystem::path(d.data_dir) / (main + ".csv")).string(),
                             (fig / "fig2-paths").string(),
                             main + " on " + d.scenario_name + ": desired and actual paths");
  std::vector<std::string> paper;
  for (const std::string& name : d.controllers) {
    if (name == "fuzzy-adrc" || name == "adrc") paper.push_back(name);
  }
  if (paper.empty()) paper.push_back(main);
  std::vector<std::string> styles;
  const std::vector<FigureSeries> two = StyledSeries(paper, d.data_dir, &styles);
  const std::string seed = ", seed " + std::to_string(d.first_seed) + " (" + d.scenario_name + ")";
  files[1] = PlotErrorComparison(two, "e_xa", "x error of the end effector [mm]",
                                 (fig / "fig3-error-x").string(), "End-effector x error" + seed,
                                 3000, styles);
  files[2] = PlotErrorComparison(two, "e_ya", "y error of the end effector [mm]",
                                 (fig / "fig4-error-y").string(), "End-effector y error" + seed,
                                 3000, styles);
  const std::vector<FigureSeries> all = StyledSeries(d.controllers, d.data_dir, &styles);
  files[3] = PlotTrackingError(all, (fig / "tracking-error").string(),
                               "Along- and cross-track error" + seed, styles);
  files[4] = PlotHeading(all, (fig / "heading").string(), "Platform heading" + seed, styles);
  return files;
}

}  // namespace adrc
