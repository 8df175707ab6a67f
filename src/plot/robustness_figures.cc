#include "src/plot/robustness_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>
#include <utility>

#include "src/common/atomic_file.h"
#include "src/plot/controller_styles.h"
#include "src/plot/gnuplot_figures.h"

namespace adrc {

namespace {

namespace fs = std::filesystem;

std::vector<std::string> Names(const RobustnessFigureData& d) {
  std::vector<std::string> names;
  for (const RobustnessFigureController& c : d.controllers) names.push_back(c.name);
  return names;
}

// ITAE distributions: empirical CDFs on a logarithmic axis (controllers often differ by far more
// than their spread, which overlaid histograms on common bins cannot show), and a histogram of
// log10 ITAE.
void DrawItaeFigures(const RobustnessFigureData& d, const fs::path& fig_dir,
                     const std::string& title_suffix, RobustnessFigures* fig) {
  std::vector<std::pair<std::string, std::vector<double>>> samples;
  std::vector<LineSpec> ecdf;
  std::vector<std::string> ecdf_names;
  for (std::size_t c = 0; c < d.controllers.size(); ++c) {
    const RobustnessFigureController& ctrl = d.controllers[c];
    std::vector<double> v;
    for (const double itae : ctrl.itae) {
      if (itae > 0) v.push_back(itae);
    }
    std::sort(v.begin(), v.end());
    if (!v.empty()) {
      const fs::path csv = fig_dir / ("itae-ecdf-" + ctrl.name + ".csv");
      std::string text = "itae,fraction\n";
      char row[64];
      for (std::size_t k = 0; k < v.size(); ++k) {
        std::snprintf(row, sizeof row, "%.9g,%.6g\n", v[k],
                      static_cast<double>(k + 1) / static_cast<double>(v.size()));
        text += row;
      }
      WriteFileAtomically(csv, text);
      ecdf.push_back({ctrl.name + " (n = " + std::to_string(v.size()) + ")", csv.string(), "itae",
                      "fraction", 1.0, 1.0, "steps lt " + std::to_string(ecdf.size() + 1)});
      ecdf_names.push_back(ctrl.name);
    }
    std::vector<double> logs(v.size());
    for (std::size_t k = 0; k < v.size(); ++k) logs[k] = std::log10(v[k]);
    samples.emplace_back(ctrl.name, std::move(logs));
  }
  if (ecdf.empty()) return;
  FigureOptions options;
  options.title = "ITAE distribution: empirical CDF" + title_suffix;
  options.x_label = "ITAE sum [m·s²] (log scale)";
  options.y_label = "fraction of completed runs with ITAE ≤ x";
  options.key = "inside bottom right";
  options.extra_settings = "set logscale x\nset yrange [0:1]";
  options.line_styles = ControllerLineStyles(ecdf_names);
  PlotLines(ecdf, options, (fig_dir / "itae-distribution").string());
  fig->itae_png = "figures/itae-distribution.png";
  fig->itae_svg = "figures/itae-distribution.svg";
  PlotHistogram(samples, "log10(ITAE sum [m·s²])", (fig_dir / "itae-histogram").string(),
                "ITAE histogram" + title_suffix, 60, ControllerLineStyles(Names(d)));
  fig->histogram_png = "figures/itae-histogram.png";
  fig->histogram_svg = "figures/itae-histogram.svg";
}

// The envelopes of ‖e_a‖ in mm at the sample times of the first controller that has one (the
// envelopes at other times are left out); `time` receives those times.
std::vector<EnvelopeSeries> EnvelopesInMm(const RobustnessFigureData& d, std::vector<double>* time,
                                          std::vector<std::string>* names) {
  std::vector<EnvelopeSeries> series;
  for (const RobustnessFigureController& c : d.controllers) {
    if (c.envelope_time.empty()) continue;
    if (time->empty()) *time = c.envelope_time;
    if (c.envelope_time.size() != time->size()) continue;
    EnvelopeSeries s;
    s.label = c.name + " (" + std::to_string(c.envelope_traces) + " runs)";
    names->push_back(c.name);
    for (std::size_t k = 0; k < c.envelope_time.size(); ++k) {
      s.p5.push_back(1000.0 * c.envelope_p5[k]);
      s.p50.push_back(1000.0 * c.envelope_p50[k]);
      s.p95.push_back(1000.0 * c.envelope_p95[k]);
    }
    series.push_back(std::move(s));
  }
  return series;
}

// "set yrange [10^k:*]" with 10^k the decade below the smallest p5 after the start transient
// (the error is 0 at t = 0 and passes through 0 now and then); empty when there is none.
std::string LogAxisFloor(const std::vector<EnvelopeSeries>& series,
                         const std::vector<double>& time) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const EnvelopeSeries& s : series) {
    for (std::size_t k = 0; k < time.size(); ++k) {
      if (time[k] >= std::min(1.0, 0.1 * time.back()) && s.p5[k] > 0) {
        lowest = std::min(lowest, s.p5[k]);
      }
    }
  }
  if (!std::isfinite(lowest)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "set yrange [%g:*]",
                std::pow(10.0, std::floor(std::log10(lowest))));
  return buf;
}

// A figure of ‖e_a‖ [mm] on a log axis: the start transient (mm), computed torque (mm) and the
// observer-based controllers (tenths of a mm) all stay readable.
FigureOptions ErrorNormOptions(const std::string& title, const std::string& y_floor) {
  FigureOptions options;
  options.title = title;
  options.x_label = "t [s]";
  options.y_label = "end-effector error ‖e_a‖ [mm] (log scale)";
  options.extra_settings = "set logscale y\nset format y '%g'\n" + y_floor;
  return options;
}

// Worst run of each controller; its data file first.
void DrawWorstRuns(const RobustnessFigureData& d, const fs::path& fig_dir,
                   const std::string& title_suffix, const std::string& y_floor,
                   RobustnessFigures* fig) {
  std::vector<LineSpec> lines;
  std::vector<std::string> names;
  for (const RobustnessFigureController& c : d.controllers) {
    if (c.worst_time.empty()) continue;
    names.push_back(c.name);
    const fs::path csv = fig_dir / ("worst-" + c.name + ".csv");
    std::string text = "t,e_a_mm,e_c_mm\n";
    char row[96];
    for (std::size_t k = 0; k < c.worst_time.size(); ++k) {
      std::snprintf(row, sizeof row, "%.6g,%.6g,%.6g\n", c.worst_time[k],
                    1000.0 * c.worst_end_effector[k], 1000.0 * c.worst_platform[k]);
      text += row;
    }
    WriteFileAtomically(csv, text);
    lines.push_back({c.name + ", run " + std::to_string(c.worst_index), csv.string(), "t", "e_a_mm",
                     1.0, 1.0, ""});
  }
  if (lines.empty()) return;
  FigureOptions options = ErrorNormOptions("Worst run per controller" + title_suffix, y_floor);
  options.line_styles = ControllerLineStyles(names);
  PlotLines(lines, options, (fig_dir / "worst-runs").string());
  fig->worst_png = "figures/worst-runs.png";
  fig->worst_svg = "figures/worst-runs.svg";
}

void DrawAll(const RobustnessFigureData& d, const fs::path& fig_dir, RobustnessFigures* fig) {
  const std::string title_suffix = " (" + d.scenario_name + ", " + std::to_string(d.runs) +
                                   " runs" + (d.partial ? ", partial" : "") + ")";
  fs::create_directories(fig_dir);
  DrawItaeFigures(d, fig_dir, title_suffix, fig);
  std::vector<double> time;
  std::vector<std::string> names;
  const std::vector<EnvelopeSeries> series = EnvelopesInMm(d, &time, &names);
  const std::string y_floor = LogAxisFloor(series, time);
  if (!series.empty()) {
    FigureOptions options =
        ErrorNormOptions("End-effector error, median and 5–95 % envelope" + title_suffix, y_floor);
    options.line_styles = ControllerLineStyles(names);
    PlotEnvelope(time, series, options, (fig_dir / "error-envelope").string());
    fig->envelope_png = "figures/error-envelope.png";
    fig->envelope_svg = "figures/error-envelope.svg";
  }
  DrawWorstRuns(d, fig_dir, title_suffix, y_floor, fig);
}

}  // namespace

RobustnessFigures DrawRobustnessFigures(const RobustnessFigureData& data, const std::string& dir) {
  RobustnessFigures fig;
  if (!GnuplotAvailable()) {
    fig.error = "gnuplot not found (run scripts/setup.sh)";
    return fig;
  }
  try {
    RobustnessFigureData widest_first = data;  // thinner lines drawn over wider ones
    widest_first.controllers.clear();
    for (const std::size_t k : WidestFirst(Names(data))) {
      widest_first.controllers.push_back(data.controllers[k]);
    }
    DrawAll(widest_first, fs::path(dir) / "figures", &fig);
  } catch (const std::exception& e) {
    fig.error = e.what();
  }
  return fig;
}

std::string RobustnessFiguresMarkdown(const RobustnessFigures& fig) {
  std::ostringstream md;
  md << "## Figures\n\n";
  if (!fig.error.empty()) md << "Figures not drawn: " << fig.error << "\n\n";
  if (!fig.itae_png.empty()) {
    md << "ITAE distribution per controller, as empirical CDFs on a log axis (further right = "
          "worse; a steeper curve = less spread) ([SVG]("
       << fig.itae_svg << ")):\n\n![ITAE distribution](" << fig.itae_png << ")\n\n";
  }
  if (!fig.histogram_png.empty()) {
    md << "The same as histograms of log10 ITAE ([SVG](" << fig.histogram_svg
       << ")):\n\n![ITAE histogram](" << fig.histogram_png << ")\n\n";
  }
  if (!fig.envelope_png.empty()) {
    md << "End-effector error ‖e_a‖ = √(e_xa² + e_ya²) over time: median and 5–95 % envelope over "
          "the kept traces ([SVG]("
       << fig.envelope_svg << ")):\n\n![Error envelope](" << fig.envelope_png << ")\n\n";
  }
  if (!fig.worst_png.empty()) {
    md << "End-effector error of each controller's worst run ([SVG](" << fig.worst_svg
       << ")):\n\n![Worst runs](" << fig.worst_png << ")\n\n";
  }
  return md.str();
}

}  // namespace adrc
