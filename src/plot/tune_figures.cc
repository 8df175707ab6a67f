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

FigureFiles DrawParetoFront(const std::string& pareto_csv, const std::string& out_stem,
                            const std::string& title, const std::string& x_label,
                            const std::string& y_label) {
  const std::filesystem::path folder = std::filesystem::path(out_stem).parent_path();
  if (!folder.empty()) std::filesystem::create_directories(folder);
  LineSpec all{"every point", pareto_csv, "metric", "objective", 1.0, 1.0, "points pt 6 ps 1.5"};
  LineSpec front{
      "non-dominated", pareto_csv, "metric", "objective", 1.0, 1.0, "linespoints pt 7 ps 1.2 lw 2"};
  front.y_expression = "(column('dominated') > 0.5 ? NaN : column('objective'))";
  LineSpec knee{"knee", pareto_csv, "metric", "objective", 1.0, 1.0, "points pt 4 ps 3 lw 2"};
  knee.y_expression = "(column('knee') > 0.5 ? column('objective') : NaN)";
  return PlotLines({all, front, knee}, {title, x_label, y_label, 1000, 600, 0, "below", true, ""},
                   out_stem);
}

}  // namespace adrc
