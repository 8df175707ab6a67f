#include "src/plot/motion_figures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include "src/common/atomic_file.h"
#include "src/plot/csv_columns.h"
#include "src/plot/tracking_error.h"

namespace adrc {

namespace {

namespace fs = std::filesystem;

// Named columns of one series, all of one length.
struct DerivedSeries {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
};

// Writes the series side by side (names suffixed _1, _2, …), each thinned to at most
// max_points rows, padded with empty fields; returns the data file's path.
std::string WriteDerivedData(const std::vector<DerivedSeries>& series, const std::string& out_stem,
                             int max_points) {
  std::string text;
  std::vector<std::size_t> step, rows;
  std::size_t longest = 0;
  for (std::size_t k = 0; k < series.size(); ++k) {
    for (const std::string& n : series[k].names) {
      text += (text.empty() ? "" : ",") + n + "_" + std::to_string(k + 1);
    }
    const std::size_t n = series[k].columns.front().size();
    const std::size_t s =
        max_points > 0 ? std::max<std::size_t>(1, (n + max_points - 1) / max_points) : 1;
    step.push_back(s);
    rows.push_back((n + s - 1) / s);
    longest = std::max(longest, rows.back());
  }
  text += '\n';
  char buf[32];
  for (std::size_t r = 0; r < longest; ++r) {
    bool first = true;
    for (std::size_t k = 0; k < series.size(); ++k) {
      for (const std::vector<double>& c : series[k].columns) {
        if (!first) text += ',';
        first = false;
        if (r < rows[k] && std::isfinite(c[r * step[k]])) {
          std::snprintf(buf, sizeof buf, "%.10g", c[r * step[k]]);
          text += buf;
        }
      }
    }
    text += '\n';
  }
  const std::string path = out_stem + ".data.csv";
  WriteFileAtomically(path, text);
  return path;
}

std::vector<double> Scaled(std::vector<double> v, double factor) {
  for (double& x : v) x *= factor;
  return v;
}

DerivedSeries TrackingSeries(const std::string& csv) {
  const auto c = ReadCsvColumns(
      csv, {"t", "e_xa", "e_ya", "dXd_xa", "dXd_ya", "e_xc", "e_yc", "dXd_xc", "dXd_yc"});
  const PathFrameError a = AlongCrossTrack(c[1], c[2], c[3], c[4]);
  const PathFrameError p = AlongCrossTrack(c[5], c[6], c[7], c[8]);
  return {{"t", "along_a", "cross_a", "along_c", "cross_c"},
          {c[0], Scaled(a.along, 1e3), Scaled(a.cross, 1e3), Scaled(p.along, 1e3),
           Scaled(p.cross, 1e3)}};
}

DerivedSeries HeadingSeries(const std::string& csv) {
  const auto c = ReadCsvColumns(csv, {"t", "q_phi"});
  const double deg = 180.0 / std::numbers::pi;
  return {{"t", "phi_deg", "phi_rate"},
          {c[0], Scaled(c[1], deg), Scaled(HeadingRate(c[0], c[1]), deg)}};
}

// The panels of `quantities` (column stem, panel title, y label), one line per series.
FigureFiles DrawDerived(const std::vector<FigureSeries>& series,
                        const std::vector<DerivedSeries>& derived,
                        const std::vector<std::array<std::string, 3>>& quantities, int rows,
                        int columns, FigureOptions options, const std::string& out_stem) {
  fs::create_directories(fs::absolute(out_stem).parent_path());
  const std::string data = WriteDerivedData(derived, out_stem, options.max_points_per_line);
  std::vector<PanelSpec> panels;
  for (const auto& [stem, title, y_label] : quantities) {
    PanelSpec p{title, y_label, {}, ""};
    for (std::size_t k = 0; k < series.size(); ++k) {
      const std::string n = std::to_string(k + 1);
      p.lines.push_back({series[k].label, data, "t_" + n, stem + "_" + n, 1.0, 1.0, ""});
    }
    panels.push_back(std::move(p));
  }
  options.max_points_per_line = 0;  // thinned when written
  FigureFiles files = PlotPanels(panels, rows, columns, options, out_stem);
  files.data = data;
  return files;
}

FigureOptions Layout(const std::string& title, const std::vector<std::string>& line_styles,
                     int max_points_per_line) {
  FigureOptions o;
  o.title = title;
  o.x_label = "t [s]";
  o.height = 800;
  o.line_styles = line_styles;
  o.max_points_per_line = max_points_per_line;
  return o;
}

}  // namespace

FigureFiles PlotTrackingError(const std::vector<FigureSeries>& series, const std::string& out_stem,
                              const std::string& title, const std::vector<std::string>& line_styles,
                              int max_points_per_line) {
  if (series.empty())
    throw std::runtime_error("PlotTrackingError: no series for '" + out_stem + "'");
  std::vector<DerivedSeries> derived;
  for (const FigureSeries& s : series) derived.push_back(TrackingSeries(s.csv_path));
  return DrawDerived(
      series, derived,
      {{"along_a", "end effector: along-track error", "e · t̂ [mm] (> 0: behind)"},
       {"cross_a", "end effector: cross-track error", "e · n̂ [mm] (> 0: right of the path)"},
       {"along_c", "platform: along-track error", "e · t̂ [mm] (> 0: behind)"},
       {"cross_c", "platform: cross-track error", "e · n̂ [mm] (> 0: right of the path)"}},
      2, 2, Layout(title, line_styles, max_points_per_line), out_stem);
}

FigureFiles PlotHeading(const std::vector<FigureSeries>& series, const std::string& out_stem,
                        const std::string& title, const std::vector<std::string>& line_styles,
                        int max_points_per_line) {
  if (series.empty()) throw std::runtime_error("PlotHeading: no series for '" + out_stem + "'");
  std::vector<DerivedSeries> derived;
  for (const FigureSeries& s : series) derived.push_back(HeadingSeries(s.csv_path));
  return DrawDerived(
      series, derived,
      {{"phi_deg", "platform heading", "φ [deg]"}, {"phi_rate", "heading rate", "dφ/dt [deg/s]"}},
      2, 1, Layout(title, line_styles, max_points_per_line), out_stem);
}

}  // namespace adrc
