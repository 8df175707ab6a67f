// The exported MATLAB .fis evaluated by an implementation we did not write: GNU Octave's
// fuzzy-logic-toolkit (Debian packages `octave`, `octave-fuzzy-logic-toolkit`), exactly as a
// user runs it: `pkg load fuzzy-logic-toolkit; fis = readfis(FILE); y = evalfis(x, fis)`.
// Octave's trapmf refuses shoulders with two equal vertices (a == b or c == d) and evalfis
// refuses inputs outside an input's Range, so the points are clamped to the range first, as
// docs/deployment.md tells callers to; the comparison is with FuzzyGainScheduler::Evaluate at
// the unclamped point (the scheduler clamps ê itself), on an 11 × 11 grid over ±1.5 normalized
// units plus every pair of term vertices, for the default scheduler and a non-trivial one
// (uneven terms and outputs, other scales, another rule table). Tolerance: 1e-12 absolute in
// the outputs' units (|Δb| ≤ kb ≤ 66 here; measured 1.4e-14: rounding only, Octave has no
// vertex snapping like fuzzylite's 1e-6). One Octave process for both systems: its
// start-up takes a few seconds and its evalfis about 15 ms per point, hence the small grid.

#include "src/io/export/fuzzy_export.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "src/common/number_format.h"
#include "src/control/controller_gains.h"
#include "src/control/fuzzy_gain_scheduler.h"
#include "tests/control/fuzzy_test_util.h"

namespace adrc {
namespace {

namespace fs = std::filesystem;

constexpr double kTolerance = 1e-12;

struct System {
  std::string name;
  FuzzyChannelParams params;
  FuzzyRules rules;
};

std::vector<System> Systems() {
  FuzzyRules shuffled;
  for (std::size_t i = 0; i < 7; ++i) {
    for (std::size_t k = 0; k < 7; ++k) {
      shuffled.delta_b1[i][k] = static_cast<int>((3 * i + 5 * k) % 7) - 3;
      shuffled.delta_b2[i][k] = static_cast<int>((2 * i + 4 * k + 1) % 7) - 3;
    }
  }
  return {{"default", FuzzyChannelParams{}, DefaultFuzzyRules()},
          {"odd", NonTrivialParams(), shuffled}};
}

struct Point {
  double e, edot;  // the point the scheduler evaluates (may lie outside the range)
};

// An 11 × 11 grid over ±1.5 normalized units, then every pair of term vertices (exactly on them).
std::vector<Point> GridPoints(const FuzzyGainScheduler& s) {
  const FuzzyChannelParams& p = s.params();
  std::vector<Point> points;
  for (int a = 0; a <= 10; ++a) {
    for (int b = 0; b <= 10; ++b)
      points.push_back({(-1.5 + 0.3 * a) / p.ke, (-1.5 + 0.3 * b) / p.kec});
  }
  for (const double ce : s.centres()) {
    for (const double cd : s.centres()) points.push_back({ce / p.ke, cd / p.kec});
  }
  return points;
}

double Clamp(double x, double half_range) { return std::clamp(x, -half_range, half_range); }

// Writes NAME.fis and NAME.in (the clamped points, "e edot" per line) into dir.
std::vector<Point> WriteSystem(const System& sys, const fs::path& dir) {
  const FuzzyGainScheduler scheduler(sys.params, sys.rules);
  const std::vector<Point> points = GridPoints(scheduler);
  std::ofstream(dir / (sys.name + ".fis")) << FuzzySystemToFis(sys.params, sys.rules, sys.name);
  // The FIS ranges are exactly the outer centres ±1/k (centres()[6] == 1).
  const double e_half = scheduler.centres()[6] / sys.params.ke;
  const double edot_half = scheduler.centres()[6] / sys.params.kec;
  std::ofstream in(dir / (sys.name + ".in"));
  for (const Point& q : points) {
    in << FormatNumber(Clamp(q.e, e_half)) << " " << FormatNumber(Clamp(q.edot, edot_half)) << "\n";
  }
  return points;
}

std::string OctaveScript(const std::vector<System>& systems, const fs::path& dir) {
  std::string script = "pkg load fuzzy-logic-toolkit;\n";
  for (const System& sys : systems) {
    const std::string stem = (dir / sys.name).string();
    script += "fis = readfis('" + stem + ".fis');\n";
    script += "y = evalfis(dlmread('" + stem + ".in'), fis);\n";
    script += "f = fopen('" + stem + ".out', 'w'); fprintf(f, '%.17g %.17g\\n', y'); fclose(f);\n";
  }
  return script;
}

// Compares NAME.out (Octave) with Evaluate() at the points; returns the largest difference.
double CompareOutputs(const System& sys, const std::vector<Point>& points, const fs::path& dir) {
  const FuzzyGainScheduler scheduler(sys.params, sys.rules);
  std::ifstream out(dir / (sys.name + ".out"));
  double max_error = 0.0;
  int mismatches = 0;
  std::size_t row = 0;
  for (double f1, f2; out >> f1 >> f2; ++row) {
    if (row >= points.size()) break;
    double d1 = 0.0, d2 = 0.0;
    scheduler.Evaluate(points[row].e, points[row].edot, &d1, &d2);
    const double error = std::max(std::abs(f1 - d1), std::abs(f2 - d2));
    max_error = std::isnan(error) ? error : std::max(max_error, error);
    if (!(error <= kTolerance) && ++mismatches <= 5) {
      ADD_FAILURE() << sys.name << ": e = " << FormatNumber(points[row].e)
                    << ", edot = " << FormatNumber(points[row].edot) << ": Octave ("
                    << FormatNumber(f1) << ", " << FormatNumber(f2) << ") vs Evaluate ("
                    << FormatNumber(d1) << ", " << FormatNumber(d2) << ")";
    }
  }
  EXPECT_EQ(row, points.size()) << sys.name << ": Octave wrote " << row << " rows";
  EXPECT_EQ(mismatches, 0) << sys.name << ": points differ by more than " << kTolerance;
  return max_error;
}

TEST(FuzzyExportOctaveTest, OctaveEvalfisOfTheFisMatchesTheSchedulerOnAGrid) {
  const std::string octave = FindOnPath("octave-cli");
  ASSERT_FALSE(octave.empty())
      << "octave-cli was not found on PATH; run scripts/install-deps.sh (Debian packages "
         "octave, octave-fuzzy-logic-toolkit)";
  const fs::path dir =
      fs::temp_directory_path() / ("adrc_fis_octave_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::vector<System> systems = Systems();
  std::vector<std::vector<Point>> points;
  for (const System& sys : systems) points.push_back(WriteSystem(sys, dir));
  std::ofstream(dir / "check.m") << OctaveScript(systems, dir);
  const std::string command = "\"" + octave + "\" --norc --quiet --no-history \"" +
                              (dir / "check.m").string() + "\" > \"" +
                              (dir / "octave.log").string() + "\" 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_EQ(status, 0) << command << "\n" << ReadWholeFile(dir / "octave.log");
  for (std::size_t s = 0; s < systems.size(); ++s) {
    const double max_error = CompareOutputs(systems[s], points[s], dir);
    char text[32];
    std::snprintf(text, sizeof text, "%.3e", max_error);
    ::testing::Test::RecordProperty(systems[s].name + "_max_abs_error", text);
  }
  if (!::testing::Test::HasFailure()) {
    fs::remove_all(dir);
  } else {
    ADD_FAILURE() << "Octave files kept in " << dir;
  }
}

// What Octave refused before: a shoulder trapmf with a == b or c == d. Every trapmf written
// must have a < b <= c < d, every trimf a < b < c.
TEST(FuzzyExportOctaveTest, EveryMembershipFunctionHasTheStrictOrderOctaveRequires) {
  for (const System& sys : Systems()) {
    std::istringstream fis(FuzzySystemToFis(sys.params, sys.rules, sys.name));
    int checked = 0;
    for (std::string line; std::getline(fis, line);) {
      const bool trap = line.find("'trapmf'") != std::string::npos;
      const bool tri = line.find("'trimf'") != std::string::npos;
      if (!trap && !tri) continue;
      std::istringstream numbers(line.substr(line.find('[') + 1));
      std::vector<double> v;
      for (double x; numbers >> x;) v.push_back(x);
      ASSERT_EQ(v.size(), trap ? 4u : 3u) << line;
      EXPECT_LT(v[0], v[1]) << line;
      EXPECT_LT(v[v.size() - 2], v.back()) << line;
      if (trap) {
        EXPECT_LE(v[1], v[2]) << line;
      } else {
        EXPECT_LT(v[1], v[2]) << line;
      }
      ++checked;
    }
    EXPECT_EQ(checked, 14) << sys.name;
  }
}

}  // namespace
}  // namespace adrc
