// The torque figure and the comparison figures, drawn from CSV files written here when gnuplot
// is installed: the torque script draws the applied columns, the demanded ones and the
// saturation flags when the trace has them, the ±limit lines only for finite limits, and falls
// back to the one torque column (marks from the limit) without them; the comparison figures
// give every controller its own colour and dash type, draw the widest line first, and render the
// derived tracking-error and heading figures to non-empty SVGs; the four shipped controllers'
// looks differ in colour, dash and width.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "src/plot/compare_figures.h"
#include "src/plot/controller_styles.h"
#include "src/plot/csv_columns.h"
#include "src/plot/torque_figures.h"

namespace adrc {
namespace {

namespace fs = std::filesystem;

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
    ++n;
  }
  return n;
}

fs::path ScratchDir() {
  const fs::path dir = fs::path(::testing::TempDir()) /
                       ("torque_compare_test_" + std::to_string(::getpid()) + "_" +
                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A trace with demanded torques ramping to 30 N·m, applied ones clipped at 20 N·m, and flags.
fs::path WriteTorqueTrace(const fs::path& dir, bool applied_columns) {
  const fs::path path = dir / "trace.csv";
  std::ofstream out(path);
  out << "t,tau_l,tau_r,tau_1,tau_2";
  if (applied_columns) {
    out << ",tau_applied_l,tau_applied_r,tau_applied_1,tau_applied_2,sat_l,sat_r,sat_1,sat_2";
  }
  out << "\n";
  for (int i = 0; i <= 30; ++i) {
    const double d = i, a = std::min(d, 20.0);
    out << 0.01 * i << "," << d << "," << -d << ",1," << 0.5 * d;
    if (applied_columns) {
      out << "," << a << "," << -a << ",1," << 0.5 * d << "," << (d > 20) << "," << (d > 20)
          << ",0,0";
    }
    out << "\n";
  }
  return path;
}

TEST(PlotTorques, DrawsAppliedAndDemandedTorqueFlagsAndOnlyTheFiniteLimits) {
  if (!GnuplotAvailable()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path dir = ScratchDir();
  const fs::path trace = WriteTorqueTrace(dir, true);
  const TorqueColumns columns = TorqueColumnsOf(trace.string());
  EXPECT_TRUE(columns.applied);
  EXPECT_TRUE(columns.saturation_flags);
  const FigureFiles f = PlotTorques(trace.string(), columns, {20, 20, kInf, kInf},
                                    (dir / "torques").string(), "torques of demo");
  EXPECT_GT(fs::file_size(f.svg), 5000u);
  const std::string gp = ReadAll(f.script);
  for (const char* c : {"tau_applied_l", "tau_applied_r", "tau_applied_1", "tau_applied_2",
                        "'tau_l'", "'tau_2'", "sat_l", "sat_r", "sat_1", "sat_2"}) {
    EXPECT_NE(gp.find(c), std::string::npos) << c << "\n" << gp;
  }
  // ±20 for the wheels only: two limit lines per limited actuator, none for the joints (each
  // count doubled: the panels are drawn once for the PNG and once for the SVG).
  EXPECT_EQ(Count(gp, ":(20) with lines"), 2u * 2) << gp;
  EXPECT_EQ(Count(gp, ":(-20) with lines"), 2u * 2) << gp;
  EXPECT_EQ(Count(gp, "(limit ±20 N·m)"), 2u * 2) << gp;
  EXPECT_EQ(gp.find("inf"), std::string::npos) << gp;
  // The SVG is drawn from the same commands as the PNG (a multiplot cannot be replotted).
  EXPECT_EQ(Count(gp, "set multiplot layout 2,2"), 2u) << gp;
  fs::remove_all(dir);
}

TEST(PlotTorques, WithoutTheAppliedColumnsDrawsTheOneTorqueAndMarksWhereItReachesTheLimit) {
  if (!GnuplotAvailable()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path dir = ScratchDir();
  const fs::path trace = WriteTorqueTrace(dir, false);
  const TorqueColumns columns = TorqueColumnsOf(trace.string());
  EXPECT_FALSE(columns.applied);
  EXPECT_FALSE(columns.saturation_flags);
  const FigureFiles f = PlotTorques(trace.string(), columns, {kInf, kInf, kInf, 5},
                                    (dir / "torques").string(), "torques of demo");
  EXPECT_TRUE(fs::exists(f.png));
  const std::string gp = ReadAll(f.script);
  EXPECT_EQ(gp.find("tau_applied"), std::string::npos) << gp;
  EXPECT_EQ(gp.find("sat_"), std::string::npos) << gp;
  EXPECT_EQ(Count(gp, ":(5) with lines"), 1u * 2) << gp;  // PNG and SVG
  EXPECT_NE(gp.find("abs(column('tau_2')) >= 4.99999999"), std::string::npos) << gp;
  EXPECT_EQ(Count(gp, "abs("), 1u * 2) << gp;  // no marks where there is no limit
  fs::remove_all(dir);
}

TEST(ControllerStyles, TheShippedControllersDifferInColourDashAndWidth) {
  std::set<std::string> colours, dashes, widths;
  for (const char* c : {"fuzzy-adrc", "adrc", "ladrc", "ctc-pd"}) {
    const ControllerStyle s = StyleOfController(c, 0);
    colours.insert(s.colour);
    dashes.insert(s.dash);
    if (std::string(c) != "ctc-pd") widths.insert(std::to_string(s.width));
  }
  EXPECT_EQ(colours.size(), 4u);
  EXPECT_EQ(dashes.size(), 4u);
  EXPECT_EQ(widths.size(), 3u);  // fuzzy-adrc > adrc > ladrc; ctc-pd as thin as ladrc
  // The same name keeps its look wherever it stands; the widest is drawn first.
  EXPECT_EQ(StyleOfController("adrc", 3).LineType(), StyleOfController("adrc", 0).LineType());
  const std::vector<std::size_t> order = WidestFirst({"ladrc", "adrc", "fuzzy-adrc"});
  EXPECT_EQ(order, (std::vector<std::size_t>{2, 1, 0}));
}

// compare's figure data of one controller: a quarter circle of radius 2 m at 0.25 m/s.
void WriteFigureData(const fs::path& path, double error) {
  std::ofstream out(path);
  out << "t,X_xa,X_ya,X_xc,X_yc,Xd_xa,Xd_ya,Xd_xc,Xd_yc,e_xa,e_ya,e_xc,e_yc,dXd_xa,dXd_ya,dXd_xc,"
         "dXd_yc,q_phi\n";
  for (int i = 0; i <= 50; ++i) {
    const double t = 0.25 * i, a = 0.125 * t;
    const double x = 2 * std::cos(a), y = 2 * std::sin(a);
    const double vx = -0.25 * std::sin(a), vy = 0.25 * std::cos(a);
    out << t << "," << x - error << "," << y << "," << x << "," << y << "," << x << "," << y << ","
        << x << "," << y << "," << error << ",0,0,0," << vx << "," << vy << "," << vx << "," << vy
        << "," << a + 1.5707963 << "\n";
  }
}

TEST(DrawCompareFigures, GivesEveryControllerItsOwnColourAndDashTypeWidestFirst) {
  if (!GnuplotAvailable()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path dir = ScratchDir();
  const std::vector<std::string> names = {"adrc", "ladrc", "fuzzy-adrc"};
  for (std::size_t k = 0; k < names.size(); ++k) {
    WriteFigureData(dir / (names[k] + ".csv"), 1e-3 * static_cast<double>(k + 1));
  }
  const std::vector<FigureFiles> f =
      DrawCompareFigures({names, dir.string(), "circle", 7}, (dir / "figures").string());
  ASSERT_EQ(f.size(), 5u);
  EXPECT_EQ(f[3].png, (dir / "figures" / "tracking-error.png").string());
  EXPECT_EQ(f[4].png, (dir / "figures" / "heading.png").string());
  for (const FigureFiles& file : f) {
    EXPECT_GT(fs::file_size(file.svg), 5000u) << file.svg;
    EXPECT_NE(ReadAll(file.svg).find("</svg>"), std::string::npos) << file.svg;
  }
  EXPECT_NE(ReadAll(f[0].script).find("set size ratio -1"), std::string::npos);
  // Fig. 3: fuzzy-adrc (lt 1, widest) before adrc (lt 2), each with its own look.
  const std::string fig3 = ReadAll(f[1].script);
  const std::string fuzzy = "set linetype 1 " + StyleOfController("fuzzy-adrc", 0).LineType();
  const std::string adrc = "set linetype 2 " + StyleOfController("adrc", 0).LineType();
  EXPECT_NE(fig3.find(fuzzy), std::string::npos) << fig3;
  EXPECT_NE(fig3.find(adrc), std::string::npos) << fig3;
  EXPECT_LT(fig3.find("title 'fuzzy-adrc'"), fig3.find("title 'adrc'")) << fig3;
  EXPECT_EQ(fig3.find("ladrc"), std::string::npos) << fig3;  // the paper's two only
  // Tracking error and heading: all three, the same looks, one legend entry each.
  for (const FigureFiles* file : {&f[3], &f[4]}) {
    const std::string gp = ReadAll(file->script);
    EXPECT_NE(gp.find(fuzzy), std::string::npos) << gp;
    EXPECT_NE(gp.find(adrc), std::string::npos) << gp;
    EXPECT_NE(gp.find("set linetype 3 " + StyleOfController("ladrc", 0).LineType()),
              std::string::npos)
        << gp;
    for (const char* c : {"'fuzzy-adrc'", "'adrc'", "'ladrc'"}) {
      EXPECT_EQ(Count(gp, std::string("title ") + c), 2u) << c << "\n" << gp;  // PNG and SVG
    }
  }
  // Series 2 is adrc (1 mm x error): at t = 0 t̂ = +y, so e = +x is all cross-track, to the
  // right of the path (< 0 in mm); at the end (a = 1.5625 rad) t̂ ≈ −x: along ≈ −1 mm.
  const auto data = ReadCsvColumns(f[3].data, {"t_2", "along_a_2", "cross_a_2"});
  EXPECT_NEAR(data[1].front(), 0.0, 1e-9);
  EXPECT_NEAR(data[2].front(), -1.0, 1e-9);
  EXPECT_NEAR(data[1].back(), -std::sin(1.5625), 1e-6);
  EXPECT_NEAR(data[2].back(), -std::cos(1.5625), 1e-6);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace adrc
