// The robustness figures: the report's figures section lists what was drawn and why the rest is
// missing; drawing writes the ECDF data sorted, without non-positive values, and the worst-run
// data in mm (when gnuplot is installed).
#include "src/plot/robustness_figures.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "src/plot/gnuplot_figures.h"

namespace adrc {
namespace {

std::string ReadAll(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(RobustnessFiguresMarkdown, ListsTheDrawnFiguresAndWhyTheOthersAreMissing) {
  RobustnessFigures none;
  none.error = "--no-figures";
  EXPECT_EQ(RobustnessFiguresMarkdown(none), "## Figures\n\nFigures not drawn: --no-figures\n\n");
  RobustnessFigures some;
  some.envelope_png = "figures/error-envelope.png";
  some.envelope_svg = "figures/error-envelope.svg";
  const std::string md = RobustnessFiguresMarkdown(some);
  EXPECT_NE(md.find("![Error envelope](figures/error-envelope.png)"), std::string::npos);
  EXPECT_NE(md.find("[SVG](figures/error-envelope.svg)"), std::string::npos);
  EXPECT_EQ(md.find("ITAE"), std::string::npos);
  EXPECT_EQ(md.find("not drawn"), std::string::npos);
}

TEST(DrawRobustnessFigures, WritesSortedEcdfDataAndTheWorstRunInMillimetres) {
  if (!GnuplotAvailable()) GTEST_SKIP() << "gnuplot not installed";
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                                    ("robustness_figures_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  RobustnessFigureData data;
  data.scenario_name = "test";
  data.runs = 4;
  RobustnessFigureController c;
  c.name = "adrc";
  c.itae = {3.0, 1.0, 0.0, 2.0};  // 0 is left out (log axis)
  c.envelope_time = {0.0, 1.0, 2.0};
  c.envelope_p5 = {0.0, 0.001, 0.001};
  c.envelope_p50 = {0.0, 0.002, 0.002};
  c.envelope_p95 = {0.0, 0.003, 0.004};
  c.envelope_traces = 4;
  c.worst_index = 2;
  c.worst_time = {0.0, 1.0};
  c.worst_end_effector = {0.0, 0.0025};
  c.worst_platform = {0.0, 0.5};
  data.controllers = {c};
  const RobustnessFigures fig = DrawRobustnessFigures(data, dir.string());
  EXPECT_EQ(fig.error, "");
  EXPECT_EQ(fig.itae_png, "figures/itae-distribution.png");
  EXPECT_EQ(fig.envelope_svg, "figures/error-envelope.svg");
  EXPECT_EQ(fig.worst_png, "figures/worst-runs.png");
  EXPECT_TRUE(std::filesystem::exists(dir / fig.itae_png));
  EXPECT_EQ(ReadAll(dir / "figures/itae-ecdf-adrc.csv"),
            "itae,fraction\n1,0.333333\n2,0.666667\n3,1\n");
  EXPECT_EQ(ReadAll(dir / "figures/worst-adrc.csv"), "t,e_a_mm,e_c_mm\n0,0,0\n1,2.5,500\n");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace adrc
