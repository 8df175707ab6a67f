// The figures of `adrc simulate` and `adrc tune`, drawn from small CSV files when gnuplot is
// installed: the run's six figures land in the figure folder under their names, with the
// controller and scenario in the titles, the paths on equal scales and the end-effector error
// columns in mm; the tune's
// convergence figure creates its folder and plots the best-so-far line and the evaluations'
// points on a log axis with the given title and label.
#include "src/plot/run_figures.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "src/plot/tune_figures.h"

namespace adrc {
namespace {

namespace fs = std::filesystem;

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path ScratchDir() {
  const fs::path dir = fs::path(::testing::TempDir()) /
                       ("run_figures_test_" + std::to_string(::getpid()) + "_" +
                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(DrawRunFigures, DrawsPathsAndBothErrorsOfTheRunWithItsNames) {
  if (!GnuplotAvailable()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path dir = ScratchDir();
  {
    std::ofstream trace(dir / "trace.csv");
    trace << "t,X_xa,X_ya,X_xc,X_yc,Xd_xa,Xd_ya,Xd_xc,Xd_yc,e_xa,e_ya,e_xc,e_yc,dXd_xa,dXd_ya,"
             "dXd_xc,dXd_yc,q_phi,tau_l,tau_r,tau_1,tau_2\n";
    for (int i = 0; i < 20; ++i) {
      const double t = 0.1 * i;
      trace << t << "," << t << ",0.1," << t << ",0," << t << ",0.1," << t << ",0," << 0.001 * i
            << "," << -0.002 * i << ",0,0,1,0,1,0," << 0.01 * i << ",1,2,3," << 0.5 * i << "\n";
    }
  }
  const std::vector<FigureFiles> f =
      DrawRunFigures({(dir / "trace.csv").string(), "ladrc", "demo"}, (dir / "figs").string());
  ASSERT_EQ(f.size(), 6u);
  EXPECT_EQ(f[3].png, (dir / "figs" / "tracking-error.png").string());
  EXPECT_EQ(f[4].png, (dir / "figs" / "heading.png").string());
  EXPECT_EQ(f[5].png, (dir / "figs" / "torques.png").string());
  EXPECT_EQ(f[0].png, (dir / "figs" / "paths.png").string());
  EXPECT_EQ(f[1].svg, (dir / "figs" / "error-x.svg").string());
  EXPECT_EQ(f[2].script, (dir / "figs" / "error-y.gp").string());
  for (const FigureFiles& file : f) EXPECT_TRUE(fs::exists(file.png)) << file.png;
  const std::string paths = ReadAll(f[0].script);
  EXPECT_NE(paths.find("ladrc on demo: desired and actual paths"), std::string::npos);
  EXPECT_NE(paths.find("set size ratio -1"), std::string::npos) << paths;  // equal scales
  const std::string ex = ReadAll(f[1].script);
  EXPECT_NE(ex.find("End-effector x error (demo)"), std::string::npos) << ex;
  EXPECT_NE(ex.find("column('e_xa')*1000"), std::string::npos) << ex;  // mm
  EXPECT_NE(ex.find("'ladrc'"), std::string::npos) << ex;
  const std::string ey = ReadAll(f[2].script);
  EXPECT_NE(ey.find("column('e_ya')"), std::string::npos) << ey;
  EXPECT_NE(ey.find("y error of the end effector [mm]"), std::string::npos) << ey;
  fs::remove_all(dir);
}

TEST(DrawTuneConvergence, CreatesItsFolderAndPlotsBestAndEachEvaluationOnALogAxis) {
  if (!GnuplotAvailable()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path dir = ScratchDir();
  {
    std::ofstream history(dir / "history.csv");
    history << "evaluation,stage,objective,best_so_far\n0,start,2,2\n1,global,3,2\n"
               "2,global,0.5,0.5\n3,local,0.7,0.5\n";
  }
  const fs::path stem = dir / "figures" / "convergence";
  const FigureFiles f = DrawTuneConvergence((dir / "history.csv").string(), stem.string(),
                                            "Convergence: adrc on demo", "objective [m·s²]");
  EXPECT_EQ(f.png, stem.string() + ".png");
  EXPECT_TRUE(fs::exists(f.png));
  EXPECT_TRUE(fs::exists(f.svg));
  const std::string gp = ReadAll(f.script);
  EXPECT_NE(gp.find("Convergence: adrc on demo"), std::string::npos) << gp;
  EXPECT_NE(gp.find("objective [m·s²]"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set logscale y"), std::string::npos) << gp;
  EXPECT_NE(gp.find("column('best_so_far')"), std::string::npos) << gp;
  EXPECT_NE(gp.find("column('objective')"), std::string::npos) << gp;
  EXPECT_NE(gp.find("points pt 7 ps 0.3"), std::string::npos) << gp;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace adrc
