#include "src/plot/gnuplot_figures.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <tuple>

#include "src/common/atomic_file.h"
#include "src/plot/csv_columns.h"

extern char** environ;

namespace adrc {

namespace fs = std::filesystem;

namespace {

// Colour cycle (line types 1…8), distinguishable in print and for most colour-blind readers.
constexpr const char* kColours[] = {"#0072b2", "#d55e00", "#009e73", "#cc79a7",
                                    "#e69f00", "#56b4e9", "#000000", "#f0e442"};

[[noreturn]] void Fail(const std::string& what) { throw std::runtime_error(what); }

// A gnuplot single-quoted string literal (no escapes are processed inside; ' is doubled).
std::string Quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "''";
    else if (c == '\n')
      out += ' ';
    else
      out += c;
  }
  out += '\'';
  return out;
}

std::string Number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.10g", x);
  return buf;
}

// Remembers the files already inspected by one figure.
class CsvCatalog {
 public:
  const CsvShape& Get(const std::string& path) {
    auto it = cache_.find(path);
    if (it == cache_.end()) it = cache_.emplace(path, InspectCsvFile(path)).first;
    return it->second;
  }

  void RequireColumn(const std::string& path, const std::string& column) {
    const CsvShape& info = Get(path);
    if (std::find(info.columns.begin(), info.columns.end(), column) != info.columns.end()) return;
    std::string list;
    for (std::size_t i = 0; i < info.columns.size() && i < 24; ++i) {
      list += (i ? ", " : "") + info.columns[i];
    }
    if (info.columns.size() > 24) list += ", …";
    Fail("column '" + column + "' not found in the header of CSV file '" + path +
         "' (columns: " + list + ")");
  }

 private:
  std::map<std::string, CsvShape> cache_;
};

int DecimationStep(long rows, int max_points) {
  if (max_points <= 0 || rows <= max_points) return 1;
  return static_cast<int>((rows + max_points - 1) / max_points);
}

std::string EveryClause(long rows, int max_points) {
  const int step = DecimationStep(rows, max_points);
  return step > 1 ? " every " + std::to_string(step) : "";
}

// ---------------------------------------------------------------------------------------------
// Paths.

struct OutputPaths {
  fs::path dir;       // absolute, canonical directory of the script
  std::string stem;   // file name stem
  FigureFiles files;  // as the caller named them
};

OutputPaths ResolveOutput(const std::string& out_stem) {
  if (out_stem.empty()) Fail("figure output stem is empty");
  const fs::path stem_path(out_stem);
  if (stem_path.filename().empty() || stem_path.filename() == "." || stem_path.filename() == "..") {
    Fail("figure output stem '" + out_stem + "' does not end in a file name");
  }
  OutputPaths out;
  const fs::path parent = fs::absolute(stem_path).parent_path();
  fs::create_directories(parent);
  out.dir = fs::weakly_canonical(parent);
  out.stem = stem_path.filename().string();
  out.files.png = out_stem + ".png";
  out.files.svg = out_stem + ".svg";
  out.files.script = out_stem + ".gp";
  return out;
}

// How the script (run in `dir`) refers to a data file: relative to `dir` unless the two share
// no ancestor below the root, then absolute.
std::string ScriptDataPath(const fs::path& dir, const std::string& data_path) {
  const fs::path data = fs::weakly_canonical(fs::absolute(data_path));
  const fs::path rel = data.lexically_relative(dir);
  if (rel.empty()) return data.string();
  long ups = 0;
  for (const fs::path& part : rel) {
    if (part == "..") ++ups;
  }
  long depth = 0;
  for (const fs::path& part : dir.relative_path()) {
    if (!part.empty()) ++depth;
  }
  if (ups >= depth) return data.string();
  return rel.string();
}

// ---------------------------------------------------------------------------------------------
// Running gnuplot.

struct ProcessResult {
  int exit_status = 0;     // exit code, or 128 + signal
  std::string error_text;  // stderr (last 16 kB)
};

ProcessResult RunProcess(const std::string& exe, const std::vector<std::string>& args,
                         const fs::path& cwd) {
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) {
    throw std::system_error(errno, std::generic_category(), "pipe for gnuplot's stderr");
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], 2);
  posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(exe.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawn_error = ::posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_fds[1]);
  if (spawn_error != 0) {
    ::close(pipe_fds[0]);
    throw std::system_error(spawn_error, std::generic_category(),
                            "cannot start '" + exe + "' in '" + cwd.string() + "'");
  }
  ProcessResult result;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(pipe_fds[0], buf, sizeof(buf));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    result.error_text.append(buf, static_cast<std::size_t>(n));
    if (result.error_text.size() > 32768) result.error_text.erase(0, 16384);
  }
  ::close(pipe_fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      throw std::system_error(errno, std::generic_category(), "waiting for gnuplot");
    }
  }
  if (WIFEXITED(status)) {
    result.exit_status = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    result.exit_status = 128 + WTERMSIG(status);
  } else {
    result.exit_status = -1;
  }
  if (result.error_text.size() > 16384) {
    result.error_text = "…" + result.error_text.substr(result.error_text.size() - 16384);
  }
  return result;
}

// The script: header comment, defaults for the output names, common settings, `body` (which
// sets up axes and defines the plot command), rendering to PNG and SVG.
std::string ComposeScript(const OutputPaths& out, const FigureOptions& o, const std::string& body,
                          const std::string& plot_command, int entries) {
  std::ostringstream s;
  s << "# " << (o.title.empty() ? out.stem : o.title) << "\n"
    << "# Written by adrc (src/plot/gnuplot_figures.cc). Re-render from this directory with\n"
    << "#   gnuplot " << out.stem << ".gp\n"
    << "# which writes " << out.stem << ".png and " << out.stem << ".svg.\n"
    << "if (!exists('png_out')) png_out = " << Quote(out.stem + ".png") << "\n"
    << "if (!exists('svg_out')) svg_out = " << Quote(out.stem + ".svg") << "\n"
    << "set encoding utf8\n"
    << "set datafile separator ','\n";
  for (int i = 0; i < 8; ++i) {
    s << "set linetype " << (i + 1) << " lc rgb " << Quote(kColours[i]) << " lw 1.5 dt solid\n";
  }
  for (std::size_t i = 0; i < o.line_styles.size(); ++i) {
    s << "set linetype " << (i + 1) << " " << o.line_styles[i] << "\n";
  }
  s << "set linetype cycle 8\n";
  if (!o.title.empty()) s << "set title " << Quote(o.title) << "\n";
  if (!o.x_label.empty()) s << "set xlabel " << Quote(o.x_label) << "\n";
  if (!o.y_label.empty()) s << "set ylabel " << Quote(o.y_label) << "\n";
  if (o.grid) s << "set grid xtics ytics mxtics mytics lt 0 lw 1 lc rgb '#c0c0c0'\n";
  s << "set mxtics\nset mytics\n";
  if (o.key == "below") {
    // gnuplot's own "below" placement lets the key overlap the x label; place it explicitly at
    // the bottom of the canvas, in at most two columns, and reserve the margin for it.
    const int rows = (entries + 1) / 2;
    s << "set bmargin " << Number(4.5 + 1.2 * rows) << "\n"
      << "set key at screen 0.5, screen 0.01 center bottom horizontal maxcols 2 box opaque "
         "samplen 3\n";
  } else {
    s << "set key " << (o.key.empty() ? "top right" : o.key) << " box opaque samplen 3\n";
  }
  if (!o.extra_settings.empty()) s << o.extra_settings << "\n";
  s << body;
  s << "\nset terminal pngcairo size " << o.width << "," << o.height
    << " noenhanced font 'sans,11' background rgb 'white'\n"
    << "set output png_out\n"
    << plot_command << "\n"
    << "set terminal svg size " << o.width << "," << o.height
    << " dynamic noenhanced font 'sans,11' background rgb 'white'\n"
    << "set output svg_out\n"
    // A multiplot cannot be replotted: its commands are repeated.
    << (plot_command.rfind("set multiplot", 0) == 0 ? plot_command : "replot") << "\n"
    << "unset output\n";
  return s.str();
}

// What is wrong with the figure gnuplot wrote at `path`, or "" if it is complete: gnuplot does
// not report failed writes (a full disk leaves a truncated file and exit status 0), so the
// file's end is checked: a PNG ends with its IEND chunk, an SVG with "</svg>".
std::string IncompleteFigure(const fs::path& path, bool png) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::string("cannot open it: ") + std::strerror(errno);
  struct stat st {};
  char tail[64] = {};
  ssize_t n = -1;
  if (::fstat(fd, &st) == 0) {
    const off_t from = st.st_size > 64 ? st.st_size - 64 : 0;
    n = ::pread(fd, tail, sizeof tail, from);
  }
  ::close(fd);
  if (n < 0) return std::string("cannot read it: ") + std::strerror(errno);
  if (n == 0) return "it is empty";
  const std::string_view end(tail, static_cast<std::size_t>(n));
  if (png) {
    static constexpr char kIend[] = "\0\0\0\0IEND\xae\x42\x60\x82";
    if (end.size() >= 12 && end.substr(end.size() - 12) == std::string_view(kIend, 12)) return "";
    return "the PNG has no final IEND chunk (" + std::to_string(st.st_size) +
           " bytes: cut short, e.g. by a full disk)";
  }
  const std::size_t last = end.find_last_not_of(" \t\r\n");
  if (last != std::string_view::npos && last >= 5 && end.substr(last - 5, 6) == "</svg>") return "";
  return "the SVG does not end with </svg> (" + std::to_string(st.st_size) +
         " bytes: cut short, e.g. by a full disk)";
}

// Writes the script, runs gnuplot on it into temporary files beside the targets (names from
// AtomicFileWriter, passed with -e) and renames them into place once both are complete.
FigureFiles RenderFiles(const OutputPaths& out, const std::string& gnuplot, const FigureOptions& o,
                        const std::string& body, const std::string& plot_command, int entries) {
  const fs::path script = out.dir / (out.stem + ".gp");
  WriteFileAtomically(script, ComposeScript(out, o, body, plot_command, entries));
  AtomicFileWriter png(out.dir / (out.stem + ".png")), svg(out.dir / (out.stem + ".svg"));
  png.HandOver();
  svg.HandOver();
  const std::string defs = "png_out = " + Quote(png.temp_path().filename().string()) +
                           "; svg_out = " + Quote(svg.temp_path().filename().string());
  const ProcessResult run = RunProcess(gnuplot, {"-e", defs, out.stem + ".gp"}, out.dir);
  if (run.exit_status != 0) {
    Fail("gnuplot exited with status " + std::to_string(run.exit_status) + " on script '" +
         out.files.script + "'" +
         (run.error_text.empty() ? std::string(" (no stderr output)")
                                 : ": " + TrimCsvField(run.error_text)));
  }
  for (const auto& [writer, is_png, name] :
       {std::tuple{&png, true, out.files.png}, std::tuple{&svg, false, out.files.svg}}) {
    const std::string problem = IncompleteFigure(writer->temp_path(), is_png);
    if (!problem.empty()) {
      Fail("gnuplot wrote an incomplete '" + name + "': " + problem + "; script '" +
           out.files.script + "'" +
           (run.error_text.empty() ? std::string()
                                   : ", gnuplot said: " + TrimCsvField(run.error_text)));
    }
  }
  png.Commit();
  svg.Commit();
  return out.files;
}

// RenderFiles, its errors prefixed with the figure they concern. On error the old figure files
// (if any) are left as they were and no temporary file remains; the script is kept.
FigureFiles Render(const OutputPaths& out, const FigureOptions& options, const std::string& body,
                   const std::string& plot_command, int entries) {
  const std::string gnuplot = FindGnuplot();
  if (gnuplot.empty()) {
    Fail("gnuplot not found: run scripts/setup.sh (needed to draw " + out.files.png + ")");
  }
  try {
    return RenderFiles(out, gnuplot, options, body, plot_command, entries);
  } catch (const std::exception& e) {
    Fail("cannot draw '" + out.files.png + "' and '" + out.files.svg + "': " + e.what());
  }
}

// `(column('name') * scale)` or `(column('name'))`.
std::string ColumnExpr(const std::string& column, double scale) {
  if (scale == 1.0) return "(column(" + Quote(column) + "))";
  return "(column(" + Quote(column) + ")*" + Number(scale) + ")";
}

void WriteDataFile(const fs::path& path, const std::vector<std::string>& header,
                   const std::vector<std::vector<double>>& columns) {
  std::string text;
  for (std::size_t j = 0; j < header.size(); ++j) text += (j ? "," : "") + header[j];
  text += '\n';
  const std::size_t rows = columns.empty() ? 0 : columns.front().size();
  text.reserve(text.size() + rows * columns.size() * 14);
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t j = 0; j < columns.size(); ++j) {
      if (j) text += ',';
      text += Number(columns[j][i]);
    }
    text += '\n';
  }
  WriteFileAtomically(path, text);
}

}  // namespace

std::string PngPaths(const std::vector<FigureFiles>& files) {
  std::string list;
  for (const FigureFiles& f : files) list += (list.empty() ? "" : ", ") + f.png;
  return list;
}

std::string FindGnuplot() {
  const char* env = std::getenv("PATH");
  const std::string path = env ? env : "/usr/local/bin:/usr/bin:/bin";
  std::size_t begin = 0;
  while (begin <= path.size()) {
    std::size_t end = path.find(':', begin);
    if (end == std::string::npos) end = path.size();
    std::string dir = path.substr(begin, end - begin);
    if (dir.empty()) dir = ".";
    const std::string candidate = dir + "/gnuplot";
    struct stat st;
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
        ::access(candidate.c_str(), X_OK) == 0) {
      return fs::absolute(candidate).string();
    }
    begin = end + 1;
  }
  return "";
}

namespace {

// The `plot` command of `lines` (whose columns the caller checked); `titles` false (or an empty
// label) draws a line without a legend entry.
std::string PlotCommand(const std::vector<LineSpec>& lines, const OutputPaths& out,
                        int max_points_per_line, bool titles, CsvCatalog* catalog) {
  std::string plot = "plot";
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const LineSpec& line = lines[k];
    const long rows = catalog->Get(line.csv_path).rows;
    plot +=
        (k ? ", \\\n     " : " ") + Quote(ScriptDataPath(out.dir, line.csv_path)) +
        EveryClause(rows, max_points_per_line) + " using " +
        ColumnExpr(line.x_column, line.x_scale) + ":" +
        (line.y_expression.empty() ? ColumnExpr(line.y_column, line.y_scale)
                                   : "(" + line.y_expression + ")") +
        " with " + (line.with.empty() ? "lines lt " + std::to_string(k + 1) : line.with) +
        (titles && !line.label.empty() ? " title " + Quote(line.label) : std::string(" notitle"));
  }
  return plot;
}

}  // namespace

FigureFiles PlotLines(const std::vector<LineSpec>& lines, const FigureOptions& options,
                      const std::string& out_stem) {
  if (lines.empty()) Fail("PlotLines: no lines to plot for '" + out_stem + "'");
  CsvCatalog catalog;
  for (const LineSpec& line : lines) {
    catalog.RequireColumn(line.csv_path, line.x_column);
    catalog.RequireColumn(line.csv_path, line.y_column);
  }
  const OutputPaths out = ResolveOutput(out_stem);
  const std::string plot = PlotCommand(lines, out, options.max_points_per_line, true, &catalog);
  return Render(out, options, "", plot, static_cast<int>(lines.size()));
}

FigureFiles PlotPanels(const std::vector<PanelSpec>& panels, int rows, int columns,
                       const FigureOptions& options, const std::string& out_stem) {
  if (panels.empty() || rows < 1 || columns < 1 ||
      panels.size() > static_cast<std::size_t>(rows * columns)) {
    Fail("PlotPanels: " + std::to_string(panels.size()) + " panels do not fit a " +
         std::to_string(rows) + " × " + std::to_string(columns) + " grid for '" + out_stem + "'");
  }
  CsvCatalog catalog;
  for (const PanelSpec& p : panels) {
    if (p.lines.empty()) Fail("PlotPanels: panel '" + p.title + "' has no lines");
    for (const LineSpec& line : p.lines) {
      catalog.RequireColumn(line.csv_path, line.x_column);
      catalog.RequireColumn(line.csv_path, line.y_column);
    }
  }
  const OutputPaths out = ResolveOutput(out_stem);
  std::size_t keyed = 0;  // the panel whose lines make the key: the first with the most lines
  for (std::size_t k = 1; k < panels.size(); ++k) {
    if (panels[k].lines.size() > panels[keyed].lines.size()) keyed = k;
  }
  int entries = 0;
  for (const LineSpec& line : panels[keyed].lines) entries += line.label.empty() ? 0 : 1;
  const double bottom = std::min(0.5, 0.06 + 0.035 * ((entries + 1) / 2));
  std::string plot = "set multiplot layout " + std::to_string(rows) + "," +
                     std::to_string(columns) + " title " + Quote(options.title) +
                     " margins 0.08,0.97," + Number(bottom + 0.05) + ",0.9 spacing 0.08,0.12\n";
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const PanelSpec& p = panels[k];
    plot += "set title " + Quote(p.title) + "\nset ylabel " + Quote(p.y_label) +
            "\nset autoscale y\nunset logscale y\n" +
            (p.extra_settings.empty() ? "" : p.extra_settings + "\n") +
            PlotCommand(p.lines, out, options.max_points_per_line, k == keyed, &catalog) + "\n";
  }
  plot += "unset multiplot";
  FigureOptions o = options;
  o.title.clear();
  return Render(out, o, "", plot, entries);
}

namespace {

// 1, 2 or 5 × 10^k, the smallest such ≥ x > 0.
double NiceStep(double x) {
  const double decade = std::pow(10.0, std::floor(std::log10(x)));
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * decade >= x * (1 - 1e-12)) return m * decade;
  }
  return 10.0 * decade;
}

// Equal scales on both axes (`set size ratio -1`: a circle stays round). The canvas height
// follows the paths' aspect ratio (a long straight path gives a low figure, not a strip in a
// blank page), and the y tics are spaced for the height the plot gets (≥ 40 px apart).
void EqualAspectLayout(const std::string& trace_csv, FigureOptions* o) {
  const auto c = ReadCsvColumns(
      trace_csv, {"X_xa", "X_ya", "X_xc", "X_yc", "Xd_xa", "Xd_ya", "Xd_xc", "Xd_yc"});
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
  for (std::size_t k = 0; k < c.size(); ++k) {
    for (const double v : c[k]) {
      if (!std::isfinite(v)) continue;
      double& lo = k % 2 == 0 ? x_lo : y_lo;
      double& hi = k % 2 == 0 ? x_hi : y_hi;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  o->extra_settings = "set size ratio -1";
  if (!(x_hi > x_lo) || !(y_hi > y_lo)) return;
  const double plot_width = o->width - 140.0;
  const double plot_height = std::min(plot_width * (y_hi - y_lo) / (x_hi - x_lo), 700.0);
  o->height = static_cast<int>(std::clamp(plot_height + 230.0, 320.0, 930.0));
  const double tics = std::max(1.0, std::floor(plot_height / 40.0));
  o->extra_settings += "\nset ytics " + Number(NiceStep((y_hi - y_lo) / tics));
}

}  // namespace

FigureFiles PlotPlanarPaths(const std::string& trace_csv, const std::string& out_stem,
                            const std::string& title, int max_points_per_line) {
  FigureOptions o;
  o.title = title;
  o.x_label = "x [m]";
  o.y_label = "y [m]";
  o.max_points_per_line = max_points_per_line;
  EqualAspectLayout(trace_csv, &o);
  // Actual paths solid, desired dashed on top (the tracking error is millimetres, so the two
  // usually overlap).
  std::vector<LineSpec> lines = {
      {"end effector, actual (X_xa, X_ya)", trace_csv, "X_xa", "X_ya", 1.0, 1.0, "lines lt 1 lw 2"},
      {"end effector, desired (Xd_xa, Xd_ya)", trace_csv, "Xd_xa", "Xd_ya", 1.0, 1.0,
       "lines lt 7 lw 1.5 dt (6,4)"},
      {"platform, actual (X_xc, X_yc)", trace_csv, "X_xc", "X_yc", 1.0, 1.0, "lines lt 2 lw 2"},
      {"platform, desired (Xd_xc, Xd_yc)", trace_csv, "Xd_xc", "Xd_yc", 1.0, 1.0,
       "lines lt 3 lw 1.5 dt (6,4)"},
  };
  return PlotLines(lines, o, out_stem);
}

FigureFiles PlotErrorComparison(const std::vector<FigureSeries>& series, const std::string& column,
                                const std::string& y_label, const std::string& out_stem,
                                const std::string& title, int max_points_per_line,
                                const std::vector<std::string>& line_styles) {
  if (series.empty()) Fail("PlotErrorComparison: no series to plot for '" + out_stem + "'");
  FigureOptions o;
  o.title = title;
  o.x_label = "t [s]";
  o.y_label = y_label;
  o.max_points_per_line = max_points_per_line;
  o.line_styles = line_styles;
  std::vector<LineSpec> lines;
  for (const FigureSeries& s : series) {
    lines.push_back({s.label, s.csv_path, "t", column, 1.0, 1000.0, ""});
  }
  return PlotLines(lines, o, out_stem);
}

FigureFiles PlotHistogram(const std::vector<std::pair<std::string, std::vector<double>>>& samples,
                          const std::string& x_label, const std::string& out_stem,
                          const std::string& title, int bins,
                          const std::vector<std::string>& line_styles) {
  if (samples.empty()) Fail("PlotHistogram: no samples to plot for '" + out_stem + "'");
  double lo = INFINITY, hi = -INFINITY;
  std::size_t largest = 0;
  for (const auto& [label, values] : samples) {
    std::size_t finite = 0;
    for (double x : values) {
      if (!std::isfinite(x)) continue;
      ++finite;
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    largest = std::max(largest, finite);
  }
  if (largest == 0) Fail("PlotHistogram: no finite sample values for '" + out_stem + "'");
  if (bins <= 0) {
    bins = static_cast<int>(std::ceil(2.0 * std::cbrt(static_cast<double>(largest))));
    bins = std::clamp(bins, 5, 60);
  }
  if (!(hi > lo)) {  // one distinct value: a unit-ish bin around it
    const double half = lo != 0.0 ? 0.05 * std::abs(lo) : 0.5;
    lo -= half;
    hi += half;
  }
  const double width = (hi - lo) / bins;
  std::vector<std::vector<double>> columns(3 + samples.size(),
                                           std::vector<double>(static_cast<std::size_t>(bins)));
  std::vector<std::string> header = {"bin_lo", "bin_hi", "bin_mid"};
  for (int b = 0; b < bins; ++b) {
    columns[0][b] = lo + b * width;
    columns[1][b] = b + 1 == bins ? hi : lo + (b + 1) * width;
    columns[2][b] = 0.5 * (columns[0][b] + columns[1][b]);
  }
  std::vector<std::string> legends;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    header.push_back("count_" + std::to_string(k + 1));
    std::size_t finite = 0, other = 0;
    for (double x : samples[k].second) {
      if (!std::isfinite(x)) {
        ++other;
        continue;
      }
      ++finite;
      const int b = std::clamp(static_cast<int>(std::floor((x - lo) / width)), 0, bins - 1);
      columns[3 + k][static_cast<std::size_t>(b)] += 1.0;
    }
    std::string legend = samples[k].first + " (n = " + std::to_string(finite);
    if (other) legend += ", " + std::to_string(other) + " non-finite left out";
    legends.push_back(legend + ")");
  }
  const OutputPaths out = ResolveOutput(out_stem);
  const fs::path data = out.dir / (out.stem + ".data.csv");
  WriteDataFile(data, header, columns);

  FigureOptions o;
  o.title = title;
  o.x_label = x_label;
  o.y_label = "count";
  o.line_styles = line_styles;
  const std::string body =
      "set style fill transparent solid 0.35 border\nset yrange [0:*]\nset xrange [" +
      Number(lo - width) + ":" + Number(hi + width) + "]\n";
  std::string plot = "plot";
  const std::string data_name = Quote(out.stem + ".data.csv");
  for (std::size_t k = 0; k < samples.size(); ++k) {
    plot += (k ? ", \\\n     " : " ") + data_name + " using (column('bin_mid')):(column('count_" +
            std::to_string(k + 1) + "')):(column('bin_hi')-column('bin_lo')) with boxes lt " +
            std::to_string(k + 1) + " title " + Quote(legends[k]);
  }
  FigureFiles files = Render(out, o, body, plot, static_cast<int>(samples.size()));
  files.data = out_stem + ".data.csv";
  return files;
}

FigureFiles PlotEnvelope(const std::vector<double>& time, const std::vector<EnvelopeSeries>& series,
                         const std::string& y_label, const std::string& out_stem,
                         const std::string& title, const std::string& x_label,
                         int max_points_per_line) {
  FigureOptions o;
  o.title = title;
  o.x_label = x_label;
  o.y_label = y_label;
  o.max_points_per_line = max_points_per_line;
  return PlotEnvelope(time, series, o, out_stem);
}

FigureFiles PlotEnvelope(const std::vector<double>& time, const std::vector<EnvelopeSeries>& series,
                         const FigureOptions& o, const std::string& out_stem) {
  const int max_points_per_line = o.max_points_per_line;
  if (series.empty()) Fail("PlotEnvelope: no series to plot for '" + out_stem + "'");
  if (time.empty()) Fail("PlotEnvelope: empty time vector for '" + out_stem + "'");
  std::vector<std::string> header = {"t"};
  std::vector<std::vector<double>> columns = {time};
  for (std::size_t k = 0; k < series.size(); ++k) {
    const EnvelopeSeries& s = series[k];
    const std::string n = std::to_string(k + 1);
    for (const auto& [name, values] :
         {std::pair{"p5", &s.p5}, std::pair{"p50", &s.p50}, std::pair{"p95", &s.p95}}) {
      if (values->size() != time.size()) {
        Fail("PlotEnvelope: series '" + s.label + "' has " + std::to_string(values->size()) + " " +
             name + " values but there are " + std::to_string(time.size()) + " times");
      }
      header.push_back(std::string(name) + "_" + n);
      columns.push_back(*values);
    }
  }
  const OutputPaths out = ResolveOutput(out_stem);
  const fs::path data = out.dir / (out.stem + ".data.csv");
  WriteDataFile(data, header, columns);

  const std::string data_name = Quote(out.stem + ".data.csv");
  const std::string every = EveryClause(static_cast<long>(time.size()), max_points_per_line);
  std::string plot = "plot";
  for (std::size_t k = 0; k < series.size(); ++k) {
    const std::string n = std::to_string(k + 1);
    plot += (k ? ", \\\n     " : " ") + data_name + every + " using (column('t')):(column('p5_" +
            n + "')):(column('p95_" + n +
            "')) with filledcurves fs transparent solid 0.25 noborder lt " + n + " title " +
            Quote(series[k].label + " 5–95 %");
  }
  for (std::size_t k = 0; k < series.size(); ++k) {
    const std::string n = std::to_string(k + 1);
    plot += ", \\\n     " + data_name + every + " using (column('t')):(column('p50_" + n +
            "')) with lines lt " + n + " lw 2 title " + Quote(series[k].label + " median");
  }
  FigureFiles files = Render(out, o, "", plot, 2 * static_cast<int>(series.size()));
  files.data = out_stem + ".data.csv";
  return files;
}

}  // namespace adrc
