#include "src/plot/tune_figures.h"

#include <filesystem>

namespace adrc {

FigureFiles DrawTuneConvergence(const std::string& history_csv, const std::string& out_stem,
                                const std::string& title, const std::string& y_label) {
  const std::filesystem::path folder = std::filesystem::path(out_stem).parent_path();
  if (!folder.empty()) std::filesystem::create_directories(folder);
  return PlotLines(
      {{"best objective so far", history_csv, "evaluation", "best_so_far", 1.0, 1.0, "lines"},
       {"objective of each evaluation", history_csv, "evaluation", "objective", 1.0, 1.0,
        "points pt 7 ps 0.3"}},
      {title, "evaluation", y_label, 1000, 600, 100000, "below", true, "set logscale y"}, out_stem);
}

}  // namespace adrc
