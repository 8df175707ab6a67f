#pragma once
// Figures drawn by gnuplot from CSV files with a header row of column names (trace.csv, see
// src/io/reports/trace_csv.h, or data files written here).
//
// Every function writes `<out_stem>.gp`, the gnuplot script (kept, so that a user can edit
// and re-run it: `cd <dir> && gnuplot <stem>.gp` rewrites <stem>.png and <stem>.svg), then runs
// gnuplot once, with the script's directory as working directory, to render
//   <out_stem>.png   pngcairo, width × height pixels (default 1000 × 600)
//   <out_stem>.svg   svg, same size, "dynamic" (scales in a browser)
// gnuplot draws into temporary files beside them (".<stem>.png.tmp.<pid>.<n>", named as
// src/common/atomic_file.h names them and passed with `gnuplot -e`; the script's own defaults
// are the final names). Both are renamed over the targets only when gnuplot exited with 0 and
// both files are complete (the PNG ends with its IEND chunk, the SVG with "</svg>": gnuplot
// does not report a failed write, so a full disk would otherwise leave a truncated figure), so
// a reader never sees a partial figure; on failure the previous figures stay as they were.
//
// Data files are referred to in the script relative to the script's directory (results stay
// relocatable together with their figures), or by absolute path when the only common ancestor
// of the two is the filesystem root. Columns are addressed by name (`column('e_xa')`,
// `set datafile separator ','`; gnuplot reads the header row as column names). Long files are
// decimated with `every N`, N = ⌈rows / max_points_per_line⌉, so that no line has more than
// max_points_per_line points (SVG size); 0 disables decimation.
//
// All text (titles, labels, legends) is printed literally (noenhanced: "e_xa" is not a
// subscript) and may contain UTF-8.
//
// Errors: every function throws std::runtime_error with a message that names the problem:
// "gnuplot not found: run scripts/setup.sh", a missing, unreadable or damaged CSV file (its
// path and line, src/plot/csv_columns.h), a column missing from a CSV header (the column and
// the file), a CSV without data rows; failures while drawing begin with the figure files
// ("cannot draw 'D/paths.png' and 'D/paths.svg': …") and give gnuplot's exit status and stderr,
// the incomplete file, or the system's reason. On error no temporary file is left behind; the
// script is kept for inspection.

#include <string>
#include <utility>
#include <vector>

namespace adrc {

/// One curve of a comparison figure: a legend label and the CSV (trace) it comes from.
struct FigureSeries {
  std::string label;
  std::string csv_path;
};

/// The files a figure function produced (paths as given by out_stem, i.e. relative to the
/// process's working directory if out_stem was). `data` is the data file the function wrote
/// itself (histograms, envelopes), empty otherwise.
struct FigureFiles {
  std::string png, svg, script;
  std::string data;
};

/// The PNG paths of `files`, comma-separated (what the commands print).
std::string PngPaths(const std::vector<FigureFiles>& files);

/// Layout shared by all figures.
struct FigureOptions {
  std::string title;
  std::string x_label;
  std::string y_label;
  int width = 1000;  ///< pixels (PNG) / user units (SVG)
  int height = 600;
  int max_points_per_line = 3000;  ///< decimation bound, 0 = plot every row
  /// "below" (legend under the plot, at most two columns), or gnuplot `set key` position
  /// arguments such as "top right" or "inside bottom left".
  std::string key = "below";
  bool grid = true;
  /// Further gnuplot commands inserted before the plot command (ranges, tics, offsets …).
  std::string extra_settings;
  /// Line type k + 1 (`lt k+1`) is redefined as line_styles[k], e.g. "lc rgb '#0072b2' lw 3
  /// dt solid" (see controller_styles.h); the others keep the default colour cycle.
  std::vector<std::string> line_styles = {};
};

/// One line of a PlotLines figure: (x_column · x_scale, y_column · y_scale) from a CSV.
struct LineSpec {
  std::string label;
  std::string csv_path;
  std::string x_column;
  std::string y_column;
  double x_scale = 1.0;
  double y_scale = 1.0;
  /// gnuplot style after `with`, e.g. "lines lt 2 dt 2 lw 2"; empty = "lines lt <k>" with k the
  /// 1-based index of the line (the colour cycle set up in every script).
  std::string with;
  /// A gnuplot expression drawn instead of y_column · y_scale, e.g.
  /// "(column('sat_l') > 0.5 ? column('tau_l') : NaN)"; y_column must still name a column of
  /// the CSV (it is checked), normally one the expression reads.
  std::string y_expression = {};
};

/// One panel of a PlotPanels figure: its lines, title, y label and gnuplot settings.
struct PanelSpec {
  std::string title;
  std::string y_label;
  std::vector<LineSpec> lines;
  std::string extra_settings;  ///< e.g. "set yrange [-30:30]"
};

/// Generic x–y line plot of CSV columns.
FigureFiles PlotLines(const std::vector<LineSpec>& lines, const FigureOptions& options,
                      const std::string& out_stem);

/// Panels in a grid of `rows` × `columns` (gnuplot multiplot), filled row by row, sharing
/// options' x label, size, decimation and line styles; options.title is the title over all
/// panels. The key (legend) is drawn once, under the panels, from the lines of the first panel
/// with the most lines (the other panels are expected to use the same styles); the lines of the
/// other panels, and lines with an empty label, are drawn without legend entries. A panel's
/// y range and y log scale are reset before its extra_settings.
FigureFiles PlotPanels(const std::vector<PanelSpec>& panels, int rows, int columns,
                       const FigureOptions& options, const std::string& out_stem);

/// The paper's Fig. 2: desired and actual paths in the x–y plane of the end effector
/// (Xd_xa, Xd_ya vs X_xa, X_ya) and of the platform (Xd_xc, Xd_yc vs X_xc, X_yc), from a trace
/// CSV. Axes in metres, equally scaled (`set size ratio -1`: a circle is drawn round, so a long
/// straight path gives a flat figure).
FigureFiles PlotPlanarPaths(const std::string& trace_csv, const std::string& out_stem,
                            const std::string& title, int max_points_per_line = 3000);

/// The paper's Figs. 3–4: `column` (an error in metres, e.g. "e_xa") × 1000, i.e. in mm,
/// against "t" for each series, one line per series with its label; series k is drawn with
/// line type k (`line_styles`, see FigureOptions).
FigureFiles PlotErrorComparison(const std::vector<FigureSeries>& series, const std::string& column,
                                const std::string& y_label, const std::string& out_stem,
                                const std::string& title, int max_points_per_line = 3000,
                                const std::vector<std::string>& line_styles = {});

/// Overlaid histograms (translucent boxes on common bins) of one sample per series. Writes the
/// bin counts to `<out_stem>.data.csv` (columns bin_lo, bin_hi, bin_mid, count_1 … count_k).
/// Non-finite values are left out (and counted in the legend). `bins` = 0 chooses
/// ⌈2 n^(1/3)⌉ (Rice's rule, n the largest sample) clamped to [5, 60]. Series k is drawn
/// with line type k (FigureOptions::line_styles, `line_styles`).
FigureFiles PlotHistogram(const std::vector<std::pair<std::string, std::vector<double>>>& samples,
                          const std::string& x_label, const std::string& out_stem,
                          const std::string& title, int bins = 0,
                          const std::vector<std::string>& line_styles = {});

/// Percentile envelope of one quantity for one series (e.g. a Monte Carlo error), sampled at
/// the times given to PlotEnvelope.
struct EnvelopeSeries {
  std::string label;
  std::vector<double> p5, p50, p95;
};

/// For each series a translucent 5–95 % band and its median line against time. Values are
/// plotted as given (scale them to display units first). Writes `<out_stem>.data.csv`
/// (columns t, p5_1, p50_1, p95_1, p5_2, …). Every vector must have time.size() entries.
FigureFiles PlotEnvelope(const std::vector<double>& time, const std::vector<EnvelopeSeries>& series,
                         const std::string& y_label, const std::string& out_stem,
                         const std::string& title, const std::string& x_label = "t [s]",
                         int max_points_per_line = 3000);
/// As above with the whole layout given (title, labels, size, key, decimation, and
/// extra_settings such as "set logscale y").
FigureFiles PlotEnvelope(const std::vector<double>& time, const std::vector<EnvelopeSeries>& series,
                         const FigureOptions& options, const std::string& out_stem);

/// Absolute path of the gnuplot executable found on $PATH, or "" if there is none.
std::string FindGnuplot();
inline bool GnuplotAvailable() { return !FindGnuplot().empty(); }

}  // namespace adrc
