// Figures rendered by gnuplot from a small synthetic trace: PNG and SVG exist, are complete
// (magic bytes / <svg>, non-trivial size), no temporary file is left, the script re-renders from
// a copy of the directory, decimation keeps lines short, and bad input (missing file or column,
// no gnuplot) gives an exception that names the problem.
#include "src/plot/gnuplot_figures.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace adrc {
namespace {

namespace fs = std::filesystem;

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class GnuplotFiguresTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("adrc_plot_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }

  // A trace-like CSV: header + `rows` rows at 0.12 s, with a small tracking error `gain`.
  fs::path WriteTrace(const std::string& name, int rows, double gain) {
    const fs::path path = dir_ / name;
    std::ofstream out(path);
    out << "t,X_xa,X_ya,X_xc,X_yc,Xd_xa,Xd_ya,Xd_xc,Xd_yc,e_xa,e_ya,e_xc,e_yc\n";
    for (int i = 0; i < rows; ++i) {
      const double t = 0.12 * i;
      const double xd_a = 0.5 * t + 0.15, yd_a = 0.3 * std::sin(0.2 * t);
      const double xd_c = 0.5 * t, yd_c = 0.0;
      const double e_xa = gain * 0.004 * std::sin(1.3 * t) * std::exp(-0.02 * t);
      const double e_ya = gain * 0.003 * std::cos(0.7 * t);
      const double e_xc = gain * 0.001 * std::sin(0.5 * t), e_yc = gain * 0.02 * std::sin(0.1 * t);
      char line[512];
      std::snprintf(line, sizeof(line),
                    "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
                    "%.17g,%.17g,%.17g,%.17g\n",
                    t, xd_a - e_xa, yd_a - e_ya, xd_c - e_xc, yd_c - e_yc, xd_a, yd_a, xd_c, yd_c,
                    e_xa, e_ya, e_xc, e_yc);
      out << line;
    }
    return path;
  }

  void ExpectFigure(const FigureFiles& f) {
    ASSERT_TRUE(fs::exists(f.png)) << f.png;
    ASSERT_TRUE(fs::exists(f.svg)) << f.svg;
    ASSERT_TRUE(fs::exists(f.script)) << f.script;
    const std::string png = ReadAll(f.png);
    ASSERT_GT(png.size(), 8000u) << f.png;
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << f.png;
    const std::string svg = ReadAll(f.svg);
    EXPECT_GT(svg.size(), 5000u) << f.svg;
    EXPECT_NE(svg.find("<svg"), std::string::npos) << f.svg;
    EXPECT_NE(svg.find("</svg>"), std::string::npos) << f.svg;
    ExpectNoTempFiles();
  }

  void ExpectNoTempFiles() {
    for (const auto& entry : fs::recursive_directory_iterator(dir_)) {
      EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
    }
  }

  fs::path dir_;
};

#define REQUIRE_GNUPLOT()                                                        \
  if (!GnuplotAvailable()) {                                                     \
    GTEST_SKIP() << "gnuplot is not installed (run scripts/setup.sh to get it)"; \
  }

TEST_F(GnuplotFiguresTest, PlanarPathsRenderPngAndSvg) {
  REQUIRE_GNUPLOT();
  const fs::path trace = WriteTrace("trace.csv", 500, 1.0);
  const FigureFiles f =
      PlotPlanarPaths(trace.string(), (dir_ / "figures" / "fig2").string(), "Paths (test)");
  ExpectFigure(f);
  EXPECT_EQ(f.png, (dir_ / "figures" / "fig2.png").string());
  const std::string script = ReadAll(f.script);
  // The data file is named relative to the script's directory; no decimation for 500 rows.
  EXPECT_NE(script.find("'../trace.csv'"), std::string::npos) << script;
  EXPECT_EQ(script.find("every"), std::string::npos) << script;
  for (const char* column : {"X_xa", "X_ya", "Xd_xa", "Xd_ya", "X_xc", "X_yc", "Xd_xc", "Xd_yc"}) {
    EXPECT_NE(script.find("column('" + std::string(column) + "')"), std::string::npos) << column;
  }
}

TEST_F(GnuplotFiguresTest, ErrorComparisonRendersAndDecimates) {
  REQUIRE_GNUPLOT();
  const fs::path a = WriteTrace("fuzzy.csv", 500, 0.5);
  const fs::path b = WriteTrace("adrc.csv", 500, 1.0);
  const FigureFiles f = PlotErrorComparison({{"fuzzy ADRC", a.string()}, {"ADRC", b.string()}},
                                            "e_xa", "e_xa [mm]", (dir_ / "fig3").string(),
                                            "Error in x (test)", /*max_points_per_line=*/200);
  ExpectFigure(f);
  const std::string script = ReadAll(f.script);
  EXPECT_NE(script.find("'fuzzy.csv' every 3 using (column('t')):(column('e_xa')*1000)"),
            std::string::npos)
      << script;
  EXPECT_NE(script.find("title 'fuzzy ADRC'"), std::string::npos);
  EXPECT_NE(script.find("title 'ADRC'"), std::string::npos);
}

TEST_F(GnuplotFiguresTest, ScriptRerendersFromARelocatedCopy) {
  REQUIRE_GNUPLOT();
  const fs::path trace = WriteTrace("trace.csv", 500, 1.0);
  PlotErrorComparison({{"run", trace.string()}}, "e_ya", "e_ya [mm]", (dir_ / "fig4").string(),
                      "Error in y");
  const fs::path copy = dir_ / "moved";
  fs::create_directories(copy);
  for (const char* name : {"trace.csv", "fig4.gp"}) fs::copy_file(dir_ / name, copy / name);
  const std::string command = "cd '" + copy.string() + "' && gnuplot fig4.gp 2>/dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  EXPECT_EQ(ReadAll(copy / "fig4.png").substr(1, 3), "PNG");
  EXPECT_NE(ReadAll(copy / "fig4.svg").find("<svg"), std::string::npos);
}

TEST_F(GnuplotFiguresTest, GenericLinesHistogramAndEnvelope) {
  REQUIRE_GNUPLOT();
  const fs::path trace = WriteTrace("trace.csv", 500, 1.0);
  FigureOptions o;
  o.title = "Platform lateral error";
  o.x_label = "t [s]";
  o.y_label = "e_yc [cm]";
  ExpectFigure(PlotLines({{"e_yc", trace.string(), "t", "e_yc", 1.0, 100.0, ""}}, o,
                         (dir_ / "lines").string()));

  std::vector<double> s1, s2;
  for (int i = 0; i < 400; ++i) {
    s1.push_back(std::sin(0.37 * i) + 0.001 * i);
    s2.push_back(0.5 * std::cos(0.11 * i) + 1.0);
  }
  s2.push_back(NAN);
  const FigureFiles h = PlotHistogram({{"fuzzy ADRC", s1}, {"ADRC", s2}}, "IAE [mm s]",
                                      (dir_ / "hist").string(), "Histogram (test)");
  ExpectFigure(h);
  ASSERT_EQ(h.data, (dir_ / "hist.data.csv").string());
  const std::string hist_data = ReadAll(h.data);
  EXPECT_EQ(hist_data.rfind("bin_lo,bin_hi,bin_mid,count_1,count_2\n", 0), 0u) << hist_data;
  EXPECT_NE(ReadAll(h.script).find("ADRC (n = 400, 1 non-finite left out)"), std::string::npos);

  std::vector<double> t;
  EnvelopeSeries e1{"fuzzy ADRC", {}, {}, {}}, e2{"ADRC", {}, {}, {}};
  for (int i = 0; i < 6000; ++i) {
    t.push_back(0.01 * i);
    const double m = std::sin(0.2 * t.back());
    e1.p50.push_back(m);
    e1.p5.push_back(m - 0.3);
    e1.p95.push_back(m + 0.4);
    e2.p50.push_back(0.5 * m);
    e2.p5.push_back(0.5 * m - 0.6);
    e2.p95.push_back(0.5 * m + 0.5);
  }
  const FigureFiles env =
      PlotEnvelope(t, {e1, e2}, "e_ya [mm]", (dir_ / "env").string(), "Envelope (test)");
  ExpectFigure(env);
  EXPECT_NE(ReadAll(env.script).find("every 2 "), std::string::npos);
  EXPECT_TRUE(fs::exists(env.data));

  e2.p95.pop_back();
  try {
    PlotEnvelope(t, {e1, e2}, "y", (dir_ / "env_bad").string(), "bad");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& err) {
    EXPECT_NE(std::string(err.what()).find("p95"), std::string::npos) << err.what();
  }
}

TEST_F(GnuplotFiguresTest, MissingColumnIsNamed) {
  const fs::path trace = WriteTrace("trace.csv", 50, 1.0);
  try {
    PlotErrorComparison({{"run", trace.string()}}, "e_zz", "e [mm]", (dir_ / "bad").string(), "x");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& err) {
    const std::string what = err.what();
    EXPECT_NE(what.find("'e_zz'"), std::string::npos) << what;
    EXPECT_NE(what.find(trace.string()), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(dir_ / "bad.gp"));
  ExpectNoTempFiles();
}

TEST_F(GnuplotFiguresTest, MissingFileIsNamed) {
  const fs::path missing = dir_ / "no_such_trace.csv";
  try {
    PlotPlanarPaths(missing.string(), (dir_ / "fig2").string(), "x");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& err) {
    const std::string what = err.what();
    EXPECT_NE(what.find(missing.string()), std::string::npos) << what;
    EXPECT_NE(what.find("No such file"), std::string::npos) << what;
  }
  ExpectNoTempFiles();
}

TEST_F(GnuplotFiguresTest, HeaderOnlyFileIsRejected) {
  const fs::path path = dir_ / "empty.csv";
  std::ofstream(path) << "t,e_xa\n";
  try {
    PlotErrorComparison({{"run", path.string()}}, "e_xa", "e [mm]", (dir_ / "f").string(), "x");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& err) {
    EXPECT_NE(std::string(err.what()).find("no data rows"), std::string::npos) << err.what();
  }
}

TEST_F(GnuplotFiguresTest, MissingGnuplotSaysHowToInstallIt) {
  const fs::path trace = WriteTrace("trace.csv", 50, 1.0);
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  ::setenv("PATH", (dir_ / "empty_bin").c_str(), 1);
  EXPECT_FALSE(GnuplotAvailable());
  std::string what;
  try {
    PlotPlanarPaths(trace.string(), (dir_ / "fig2").string(), "x");
  } catch (const std::runtime_error& err) {
    what = err.what();
  }
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_NE(what.find("gnuplot not found: run scripts/setup.sh"), std::string::npos) << what;
  ExpectNoTempFiles();
}

TEST_F(GnuplotFiguresTest, GnuplotFailureReportsItsStderr) {
  REQUIRE_GNUPLOT();
  const fs::path trace = WriteTrace("trace.csv", 50, 1.0);
  LineSpec bad{"bad", trace.string(), "t", "e_xa", 1.0, 1.0, "no_such_style"};
  try {
    PlotLines({bad}, FigureOptions{}, (dir_ / "broken").string());
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& err) {
    const std::string what = err.what();
    EXPECT_NE(what.find("gnuplot exited with status"), std::string::npos) << what;
    EXPECT_NE(what.find("broken.gp"), std::string::npos) << what;
    EXPECT_NE(what.find("no_such_style"), std::string::npos) << what;  // gnuplot's own message
  }
  EXPECT_FALSE(fs::exists(dir_ / "broken.png"));
  ExpectNoTempFiles();
}

// A stand-in for gnuplot on PATH: a shell script that finds the output names in its `-e`
// argument and runs `body` with $png and $svg set (gnuplot itself does not report a failed
// write: a full disk leaves a truncated file and exit status 0).
class FakeGnuplot {
 public:
  FakeGnuplot(const fs::path& dir, const std::string& body) : saved_(Getenv("PATH")) {
    fs::create_directories(dir);
    const fs::path exe = dir / "gnuplot";
    std::ofstream(exe)
        << "#!/bin/sh\n"
        << "png=$(printf '%s' \"$2\" | sed -n \"s/^png_out = '\\([^']*\\)'.*/\\1/p\")\n"
        << "svg=$(printf '%s' \"$2\" | sed -n \"s/.*svg_out = '\\([^']*\\)'.*/\\1/p\")\n"
        << body << "\n";
    fs::permissions(exe, fs::perms::owner_all);
    ::setenv("PATH", (dir.string() + ":" + saved_).c_str(), 1);
  }
  ~FakeGnuplot() { ::setenv("PATH", saved_.c_str(), 1); }

 private:
  static std::string Getenv(const char* name) {
    const char* v = std::getenv(name);
    return v ? v : "";
  }
  std::string saved_;
};

// A complete PNG's first and last bytes, as printf(1) octal escapes.
const char* const kFakePng =
    "printf '\\211PNG\\r\\n\\032\\n\\000\\000\\000\\000IEND\\256\\102\\140\\202' > \"$png\"";

// What the figure calls must leave after `fake` failed: an error naming `figure`, the old
// figures untouched, no temporary file.
void ExpectFailureKeepsOldFigures(const fs::path& dir, const fs::path& trace,
                                  const std::string& figure, const std::string& also) {
  fs::create_directories(dir);
  std::ofstream(dir / "paths.png") << "OLD PNG";
  std::ofstream(dir / "paths.svg") << "OLD SVG";
  std::string what;
  try {
    PlotPlanarPaths(trace.string(), (dir / "paths").string(), "x");
  } catch (const std::runtime_error& e) {
    what = e.what();
  }
  EXPECT_NE(what.find("cannot draw '" + (dir / "paths.png").string() + "' and '" +
                      (dir / "paths.svg").string() + "'"),
            std::string::npos)
      << what;
  EXPECT_NE(what.find(figure), std::string::npos) << what;
  EXPECT_NE(what.find(also), std::string::npos) << what;
  EXPECT_EQ(ReadAll(dir / "paths.png"), "OLD PNG");
  EXPECT_EQ(ReadAll(dir / "paths.svg"), "OLD SVG");
}

// A truncated SVG (what a full disk leaves), a truncated PNG, a gnuplot that fails: the old
// figures stay, the error names the figure file and the problem, no temporary file is left.
TEST_F(GnuplotFiguresTest, IncompleteOrFailedFiguresAreNotInstalled) {
  const fs::path trace = WriteTrace("trace.csv", 50, 1.0);
  const std::string svg = (dir_ / "figures" / "paths.svg").string();
  const std::string png = (dir_ / "figures" / "paths.png").string();
  struct Case {
    std::string fake, figure, also;
  };
  const std::vector<Case> cases = {
      {std::string(kFakePng) + "\nprintf '<svg><g>' > \"$svg\"\nexit 0", "incomplete '" + svg + "'",
       "does not end with </svg>"},
      {"printf '\\211PNG\\r\\n' > \"$png\"\nprintf '<svg></svg>\\n' > \"$svg\"\nexit 0",
       "incomplete '" + png + "'", "no final IEND chunk"},
      {"printf '<svg>' > \"$svg\"\necho 'write error' >&2\nexit 1", "gnuplot exited with status 1",
       "write error"},
  };
  for (const Case& c : cases) {
    FakeGnuplot fake(dir_ / "bin", c.fake);
    ExpectFailureKeepsOldFigures(dir_ / "figures", trace, c.figure, c.also);
    ExpectNoTempFiles();
  }
}

TEST_F(GnuplotFiguresTest, UnwritableFigureDirectoryNamesTheFigure) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores directory permissions";
  const fs::path trace = WriteTrace("trace.csv", 50, 1.0);
  FakeGnuplot fake(dir_ / "bin", std::string(kFakePng) + "\nprintf '<svg></svg>' > \"$svg\"");
  const fs::path figures = dir_ / "figures";
  fs::create_directories(figures);
  std::ofstream(figures / "paths.png") << "OLD PNG";
  std::ofstream(figures / "paths.svg") << "OLD SVG";
  fs::permissions(figures, fs::perms::owner_read | fs::perms::owner_exec);
  std::string what;
  try {
    PlotPlanarPaths(trace.string(), (figures / "paths").string(), "x");
  } catch (const std::runtime_error& e) {
    what = e.what();
  }
  fs::permissions(figures, fs::perms::owner_all);
  EXPECT_EQ(what.rfind("cannot draw '" + (figures / "paths.png").string() + "'", 0), 0u) << what;
  EXPECT_NE(what.find("Permission denied"), std::string::npos) << what;
  EXPECT_EQ(ReadAll(figures / "paths.svg"), "OLD SVG");
  ExpectNoTempFiles();
}

// The figures read our own CSV files: a damaged one is refused, naming the file and the line.
TEST_F(GnuplotFiguresTest, DamagedCsvFilesAreRefusedWithFileAndLine) {
  const fs::path good = WriteTrace("good.csv", 5, 1.0);
  const std::string text = ReadAll(good);
  struct Case {
    std::string name, content, expected;
  };
  const std::string header = text.substr(0, text.find('\n') + 1);
  const std::string row =
      text.substr(header.size(), text.find('\n', header.size()) + 1 - header.size());
  const std::vector<Case> cases = {
      {"cut.csv", text.substr(0, text.size() - 7), "line 6 has no end-of-line"},
      {"short_row.csv", header + row + "0.5,1,2\n" + row, "line 3 has 3 fields, the header has 13"},
      {"empty.csv", "", "is empty (no header row)"},
  };
  for (const Case& c : cases) {
    const fs::path path = dir_ / c.name;
    std::ofstream(path, std::ios::binary) << c.content;
    for (int call = 0; call < 2; ++call) {
      std::string what;
      try {
        if (call == 0) {
          PlotErrorComparison({{"run", path.string()}}, "e_xa", "e", (dir_ / "f").string(), "x");
        } else {
          PlotPlanarPaths(path.string(), (dir_ / "p").string(), "x");  // ReadCsvColumns first
        }
      } catch (const std::runtime_error& e) {
        what = e.what();
      }
      EXPECT_NE(what.find("CSV file '" + path.string() + "'"), std::string::npos) << what;
      EXPECT_NE(what.find(c.expected), std::string::npos) << c.name << ": " << what;
    }
  }
  const fs::path word = dir_ / "word.csv";
  std::ofstream(word) << header << row << "0,oops" << row.substr(row.find(',', 2));
  std::string what;
  try {
    PlotPlanarPaths(word.string(), (dir_ / "p").string(), "x");
  } catch (const std::runtime_error& e) {
    what = e.what();
  }
  EXPECT_NE(what.find("line 3, column 'X_xa': 'oops' is not a number"), std::string::npos) << what;
  ExpectNoTempFiles();
}

}  // namespace
}  // namespace adrc
