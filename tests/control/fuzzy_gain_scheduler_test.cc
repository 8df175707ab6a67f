// Tests of FuzzyGainScheduler (paper eq. 14), DefaultFuzzyRules() and the FLL / FIS export.
//
// Besides the properties (partition of unity, bounds, zero at the origin, even symmetry,
// continuity) the scheduler is compared with
//   * a deliberately naive re-implementation of the documented semantics (pow, explicit
//     triangles, all 49 rules, Σ w o / Σ w), and
//   * fuzzylite 6 (Debian package `fuzzylite`), which evaluates the exported FLL and FIS files on
//     a grid wider than the clamp plus random points; the results must agree to 1e-9.
// fuzzylite compares with a tolerance of 1e-6 (its macheps) in physical units, so the test points
// are kept at least 1e-5 away from every term vertex unless they sit exactly on it.

#include "src/control/fuzzy_gain_scheduler.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "src/control/controller_gains.h"
#include "src/io/export/fuzzy_export.h"
#include "tests/control/fuzzy_test_util.h"

namespace adrc {
namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// Independent reference implementation of the documented semantics.

double RefTermValue(int j, double shape) {
  return (j > 0 ? 1.0 : (j < 0 ? -1.0 : 0.0)) * std::pow(std::abs(j) / 3.0, shape);
}

// μ_j(x), j = −3…3, x already normalized and clamped.
double RefMembership(int j, double x, double shape) {
  const double c = RefTermValue(j, shape);
  if (j == -3 && x <= c) return 1.0;
  if (j == 3 && x >= c) return 1.0;
  if (x <= c) {
    const double a = RefTermValue(j - 1, shape);
    return x <= a ? 0.0 : (x - a) / (c - a);
  }
  const double b = RefTermValue(j + 1, shape);
  return x >= b ? 0.0 : (b - x) / (b - c);
}

void RefEvaluate(const FuzzyChannelParams& p, const FuzzyRules& r, double e, double edot,
                 double* db1, double* db2) {
  const double x = std::clamp(p.ke * e, -1.0, 1.0);
  const double y = std::clamp(p.kec * edot, -1.0, 1.0);
  double sw = 0.0, s1 = 0.0, s2 = 0.0;
  for (int i = 0; i < 7; ++i) {
    for (int k = 0; k < 7; ++k) {
      const double w =
          RefMembership(i - 3, x, p.input_shape) * RefMembership(k - 3, y, p.input_shape);
      sw += w;
      s1 += w * RefTermValue(r.delta_b1[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)],
                             p.output_shape);
      s2 += w * RefTermValue(r.delta_b2[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)],
                             p.output_shape);
    }
  }
  *db1 = p.kb1 * s1 / sw;
  *db2 = p.kb2 * s2 / sw;
}

// ---------------------------------------------------------------------------------------------
// Parameter sets.

FuzzyRules RandomRules(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> term(-3, 3);
  FuzzyRules r;
  for (auto* table : {&r.delta_b1, &r.delta_b2}) {
    for (auto& row : *table) {
      for (int& v : row) v = term(rng);
    }
  }
  return r;
}

// ---------------------------------------------------------------------------------------------
// Scheduler properties.

TEST(FuzzyGainSchedulerTest, CentresAndSingletonsFollowTheShapeFormula) {
  const FuzzyGainScheduler s(NonTrivialParams(), DefaultFuzzyRules());
  for (int j = -3; j <= 3; ++j) {
    const std::size_t n = static_cast<std::size_t>(j + 3);
    EXPECT_NEAR(s.centres()[n], RefTermValue(j, 1.7), 1e-15) << j;
    EXPECT_NEAR(s.singletons()[n], RefTermValue(j, 0.6), 1e-15) << j;
  }
  EXPECT_EQ(s.centres()[0], -1.0);
  EXPECT_EQ(s.centres()[3], 0.0);
  EXPECT_EQ(s.centres()[6], 1.0);
  EXPECT_EQ(s.singletons()[0], -1.0);
  EXPECT_EQ(s.singletons()[6], 1.0);
}

TEST(FuzzyGainSchedulerTest, MembershipsArePartitionOfUnityOfAdjacentTriangles) {
  for (const double shape : {1.0, 1.7, 0.5}) {
    FuzzyChannelParams p;
    p.input_shape = shape;
    const FuzzyGainScheduler s(p, DefaultFuzzyRules());
    for (int n = 0; n <= 3000; ++n) {
      const double x = -1.5 + 3.0 * n / 3000.0;
      const std::array<double, 7> mu = s.Memberships(x);
      double sum = 0.0;
      int nonzero = 0, first = -1;
      for (int j = 0; j < 7; ++j) {
        const double m = mu[static_cast<std::size_t>(j)];
        EXPECT_GE(m, 0.0);
        EXPECT_LE(m, 1.0);
        EXPECT_NEAR(m, RefMembership(j - 3, std::clamp(x, -1.0, 1.0), shape), 1e-14)
            << "x = " << x << " term " << j;
        sum += m;
        if (m > 0.0) {
          if (first < 0) first = j;
          EXPECT_LE(j - first, 1) << "non-adjacent terms fire at x = " << x;
          ++nonzero;
        }
      }
      EXPECT_NEAR(sum, 1.0, 1e-15) << "x = " << x;
      EXPECT_LE(nonzero, 2);
    }
  }
}

TEST(FuzzyGainSchedulerTest, MatchesNaiveImplementation) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.6, 1.6);
  const std::vector<std::pair<FuzzyChannelParams, FuzzyRules>> cases = {
      {FuzzyChannelParams{}, DefaultFuzzyRules()},
      {NonTrivialParams(), RandomRules(2024)},
      {NonTrivialParams(), DefaultFuzzyRules()}};
  for (const auto& [p, r] : cases) {
    const FuzzyGainScheduler s(p, r);
    for (int n = 0; n < 20000; ++n) {
      const double e = unit(rng) / p.ke, edot = unit(rng) / p.kec;
      double a1, a2, b1, b2;
      s.Evaluate(e, edot, &a1, &a2);
      RefEvaluate(p, r, e, edot, &b1, &b2);
      ASSERT_NEAR(a1, b1, 1e-12) << "e = " << e << " edot = " << edot;
      ASSERT_NEAR(a2, b2, 1e-12) << "e = " << e << " edot = " << edot;
    }
  }
}

TEST(FuzzyGainSchedulerTest, OutputBoundedByOutputScale) {
  const FuzzyChannelParams p = NonTrivialParams();
  for (const FuzzyRules& r : {DefaultFuzzyRules(), RandomRules(99)}) {
    const FuzzyGainScheduler s(p, r);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> unit(-3.0, 3.0);
    for (int n = 0; n < 20000; ++n) {
      double d1, d2;
      s.Evaluate(unit(rng) / p.ke, unit(rng) / p.kec, &d1, &d2);
      EXPECT_LE(std::abs(d1), p.kb1 * (1.0 + 1e-15));
      EXPECT_LE(std::abs(d2), p.kb2 * (1.0 + 1e-15));
    }
  }
  // All rules PB: the output is exactly kb everywhere (Σ w = 1).
  FuzzyRules all_pb;
  for (auto* table : {&all_pb.delta_b1, &all_pb.delta_b2}) {
    for (auto& row : *table) row.fill(3);
  }
  const FuzzyGainScheduler s(p, all_pb);
  double d1, d2;
  s.Evaluate(0.0123, -0.0456, &d1, &d2);
  EXPECT_NEAR(d1, p.kb1, 1e-14);
  EXPECT_NEAR(d2, p.kb2, 1e-14);
}

TEST(FuzzyGainSchedulerTest, ZeroAtOriginWithDefaultRules) {
  for (const FuzzyChannelParams& p : {FuzzyChannelParams{}, NonTrivialParams()}) {
    const FuzzyGainScheduler s(p, DefaultFuzzyRules());
    double d1 = 1.0, d2 = 1.0;
    s.Evaluate(0.0, 0.0, &d1, &d2);
    EXPECT_EQ(d1, 0.0);
    EXPECT_EQ(d2, 0.0);
  }
  const FuzzyGainScheduler s;  // default-constructed: default params and rules
  double d1 = 1.0, d2 = 1.0;
  s.Evaluate(0.0, 0.0, &d1, &d2);
  EXPECT_EQ(d1, 0.0);
  EXPECT_EQ(d2, 0.0);
}

TEST(FuzzyGainSchedulerTest, EvenSymmetryWithDefaultRules) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.5, 1.5);
  for (const FuzzyChannelParams& p : {FuzzyChannelParams{}, NonTrivialParams()}) {
    const FuzzyGainScheduler s(p, DefaultFuzzyRules());
    for (int n = 0; n < 20000; ++n) {
      const double e = unit(rng) / p.ke, edot = unit(rng) / p.kec;
      double a1, a2, b1, b2;
      s.Evaluate(e, edot, &a1, &a2);
      s.Evaluate(-e, -edot, &b1, &b2);
      ASSERT_NEAR(a1, b1, 1e-12) << "e = " << e << " edot = " << edot;
      ASSERT_NEAR(a2, b2, 1e-12) << "e = " << e << " edot = " << edot;
    }
  }
}

TEST(FuzzyGainSchedulerTest, ContinuousInBothInputs) {
  const FuzzyChannelParams p = NonTrivialParams();
  const FuzzyRules r = RandomRules(5);
  const FuzzyGainScheduler s(p, r);
  // Lipschitz bound: out is piecewise bilinear in (ê, ê̇) with values in [−kb, kb], so
  // |∂Δb/∂e| ≤ 2 kb ke / min cell width (same for ė).
  double min_width = 1.0;
  for (std::size_t j = 0; j + 1 < 7; ++j) {
    min_width = std::min(min_width, s.centres()[j + 1] - s.centres()[j]);
  }
  const double h = 1e-9;
  const double bound1 = 2.0 * p.kb1 * (p.ke + p.kec) / min_width * h * (1.0 + 1e-6);
  const double bound2 = 2.0 * p.kb2 * (p.ke + p.kec) / min_width * h * (1.0 + 1e-6);
  std::vector<double> xs;
  for (int n = 0; n <= 400; ++n) xs.push_back(-1.2 + 2.4 * n / 400.0);
  for (const double c : s.centres()) xs.push_back(c);  // cell boundaries and clamp points
  for (const double x : xs) {
    for (const double y : xs) {
      const double e = x / p.ke, edot = y / p.kec;
      double a1, a2, b1, b2;
      s.Evaluate(e - 0.5 * h, edot - 0.5 * h, &a1, &a2);
      s.Evaluate(e + 0.5 * h, edot + 0.5 * h, &b1, &b2);
      ASSERT_LE(std::abs(a1 - b1), bound1) << "x = " << x << " y = " << y;
      ASSERT_LE(std::abs(a2 - b2), bound2) << "x = " << x << " y = " << y;
    }
  }
}

TEST(FuzzyGainSchedulerTest, ClampsNormalizedInputs) {
  const FuzzyChannelParams p = NonTrivialParams();
  const FuzzyGainScheduler s(p, RandomRules(17));
  for (const double sx : {-1.0, 1.0}) {
    for (const double y : {-2.0, -0.3, 0.0, 0.7, 5.0}) {
      double a1, a2, b1, b2;
      s.Evaluate(sx / p.ke, y / p.kec, &a1, &a2);
      s.Evaluate(sx * 1e3 / p.ke, y / p.kec, &b1, &b2);
      EXPECT_EQ(a1, b1);
      EXPECT_EQ(a2, b2);
      s.Evaluate(y / p.ke, sx / p.kec, &a1, &a2);
      s.Evaluate(y / p.ke, sx * 1e3 / p.kec, &b1, &b2);
      EXPECT_EQ(a1, b1);
      EXPECT_EQ(a2, b2);
    }
  }
}

TEST(FuzzyGainSchedulerTest, NanInputGivesNan) {
  const FuzzyGainScheduler s;
  double d1, d2;
  s.Evaluate(std::nan(""), 0.0, &d1, &d2);
  EXPECT_TRUE(std::isnan(d1));
  EXPECT_TRUE(std::isnan(d2));
}

// ---------------------------------------------------------------------------------------------
// Default rule tables.

TEST(FuzzyRulesTest, DefaultTablesAreEvenAndZeroAtOrigin) {
  const FuzzyRules r = DefaultFuzzyRules();
  for (const FuzzyRuleTable* t : {&r.delta_b1, &r.delta_b2}) {
    EXPECT_EQ((*t)[3][3], 0) << "R(ZO, ZO) must be ZO";
    for (std::size_t i = 0; i < 7; ++i) {
      for (std::size_t k = 0; k < 7; ++k) {
        EXPECT_GE((*t)[i][k], -3);
        EXPECT_LE((*t)[i][k], 3);
        EXPECT_EQ((*t)[i][k], (*t)[6 - i][6 - k])
            << "R(-e, -edot) != R(e, edot) at " << i << "," << k;
      }
    }
  }
}

TEST(FuzzyRulesTest, DefaultTablesFollowTheDesignPrinciples) {
  const FuzzyRules r = DefaultFuzzyRules();
  // Δb1: large |e| increases b1; growing error (same signs) at least as much as shrinking.
  for (std::size_t k = 0; k < 7; ++k) EXPECT_GE(r.delta_b1[6][k], 0);
  for (std::size_t k = 0; k + 1 < 7; ++k) {
    EXPECT_LE(r.delta_b1[6][k], r.delta_b1[6][k + 1]);  // e = PB: more as ė grows
    EXPECT_LE(r.delta_b1[4][k], r.delta_b1[4][k + 1]);  // e = PS
  }
  for (std::size_t k = 0; k < 7; ++k) EXPECT_EQ(r.delta_b1[3][k], 0);  // e = ZO row
  // Δb2: braking when the error shrinks fast, negative when |e| large and ė small.
  EXPECT_GT(r.delta_b2[4][0], 0);                 // e = PS, ė = NB
  EXPECT_GT(r.delta_b2[6][0], 0);                 // e = PB, ė = NB
  EXPECT_LT(r.delta_b2[6][3], 0);                 // e = PB, ė = ZO
  EXPECT_GE(r.delta_b2[4][0], r.delta_b2[6][0]);  // brake most close to the target
}

// ---------------------------------------------------------------------------------------------
// Export and independent evaluation with fuzzylite.

TEST(FuzzyExportTest, FllAndFisAreWellFormed) {
  const FuzzyChannelParams p = NonTrivialParams();
  const FuzzyRules r = RandomRules(1);
  const std::string fll = FuzzySystemToFll(p, r, "my engine/1");
  EXPECT_EQ(fll.rfind("Engine: my_engine_1\n", 0), 0u) << fll.substr(0, 80);
  auto count = [](const std::string& text, const std::string& what) {
    int n = 0;
    for (std::size_t pos = text.find(what); pos != std::string::npos;
         pos = text.find(what, pos + 1)) {
      ++n;
    }
    return n;
  };
  EXPECT_EQ(count(fll, "  rule: if e is "), 49);
  EXPECT_EQ(count(fll, "InputVariable: "), 2);
  EXPECT_EQ(count(fll, "OutputVariable: "), 2);
  EXPECT_EQ(count(fll, " Constant "), 14);
  EXPECT_EQ(count(fll, " Triangle "), 10);
  EXPECT_EQ(count(fll, " Ramp "), 4);
  EXPECT_NE(fll.find("then delta_b1 is " +
                     std::string(kFuzzyTermNames[static_cast<std::size_t>(r.delta_b1[0][2] + 3)]) +
                     " and delta_b2 is " +
                     std::string(kFuzzyTermNames[static_cast<std::size_t>(r.delta_b2[0][2] + 3)])),
            std::string::npos);
  const std::string fis = FuzzySystemToFis(p, r, "");
  EXPECT_NE(fis.find("Name='adrc_fuzzy'"), std::string::npos);
  EXPECT_NE(fis.find("Type='sugeno'"), std::string::npos);
  EXPECT_NE(fis.find("DefuzzMethod='wtaver'"), std::string::npos);
  EXPECT_EQ(count(fis, "'trimf'"), 10);
  EXPECT_EQ(count(fis, "'trapmf'"), 4);
  EXPECT_EQ(count(fis, "'constant'"), 14);
  EXPECT_EQ(count(fis, " (1) : 1\n"), 49);
}

// Absolute path of the fuzzylite executable ($FUZZYLITE, else on PATH), or empty.
std::string FindFuzzylite() {
  if (const char* env = std::getenv("FUZZYLITE")) {
    if (fs::exists(env)) return env;
  }
  return FindOnPath("fuzzylite");
}

struct Sample {
  double e, edot;
};

// 21×21 grid over ±1.5 normalized units (beyond the clamp, to test the shoulders) plus random
// points; points within 1e-5 of a vertex (but not on it) are dropped, see the file comment.
std::vector<Sample> TestPoints(const FuzzyGainScheduler& s) {
  const FuzzyChannelParams& p = s.params();
  auto usable = [&](double value, double scale) {
    for (const double c : s.centres()) {
      const double d = std::abs(value - c / scale);
      if (d > 1e-13 && d < 1e-5) return false;
    }
    return true;
  };
  std::vector<Sample> points;
  for (int a = 0; a <= 20; ++a) {
    for (int b = 0; b <= 20; ++b) {
      const Sample q{(-1.5 + 0.15 * a) / p.ke, (-1.5 + 0.15 * b) / p.kec};
      if (usable(q.e, p.ke) && usable(q.edot, p.kec)) points.push_back(q);
    }
  }
  EXPECT_GE(points.size(), 400u) << "grid too close to the term vertices";
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> unit(-1.3, 1.3);
  while (points.size() < 441u + 300u) {
    const Sample q{unit(rng) / p.ke, unit(rng) / p.kec};
    if (usable(q.e, p.ke) && usable(q.edot, p.kec)) points.push_back(q);
  }
  return points;
}

// Exports the scheduler as `format` ("fll" or "fis"), evaluates it with fuzzylite on
// TestPoints() and compares with Evaluate().
void CompareWithFuzzylite(const FuzzyChannelParams& params, const FuzzyRules& rules,
                          const std::string& format, const std::string& tag) {
  const std::string fuzzylite = FindFuzzylite();
  ASSERT_FALSE(fuzzylite.empty())
      << "the fuzzylite command-line tool was not found on PATH (or $FUZZYLITE); run "
         "scripts/setup.sh to install the Debian package `fuzzylite`";
  const fs::path dir = fs::temp_directory_path() /
                       ("adrc_fuzzy_test_" + std::to_string(::getpid()) + "_" + tag + "_" + format);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path engine_file = dir / ("engine." + format);
  const fs::path input_file = dir / "inputs.fld";
  const fs::path output_file = dir / "outputs.fld";
  const fs::path log_file = dir / "fuzzylite.log";

  const FuzzyGainScheduler scheduler(params, rules);
  const std::vector<Sample> points = TestPoints(scheduler);
  {
    std::ofstream out(engine_file);
    out << (format == "fll" ? FuzzySystemToFll(params, rules, tag)
                            : FuzzySystemToFis(params, rules, tag));
    std::ofstream in(input_file);
    in << "e edot\n";
    char line[96];
    for (const Sample& q : points) {
      std::snprintf(line, sizeof(line), "%.17g %.17g\n", q.e, q.edot);
      in << line;
    }
  }
  const std::string command =
      "\"" + fuzzylite + "\" -i \"" + engine_file.string() + "\" -if " + format + " -of fld -d \"" +
      input_file.string() + "\" -o \"" + output_file.string() +
      "\" -decimals 15 -dheader true -dinputs true > \"" + log_file.string() + "\" 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_EQ(status, 0) << command << "\n" << ReadWholeFile(log_file);

  std::ifstream result(output_file);
  std::string header;
  ASSERT_TRUE(std::getline(result, header)) << "empty fuzzylite output " << output_file;
  EXPECT_EQ(header, "e edot delta_b1 delta_b2");
  std::size_t row = 0;
  int mismatches = 0;
  double max_error = 0.0;
  for (std::string line; std::getline(result, line);) {
    if (line.empty()) continue;
    ASSERT_LT(row, points.size()) << "more rows than inputs";
    // strtod, unlike operator>>, also reads "nan" / "inf".
    double v[4];
    const char* cursor = line.c_str();
    for (double& x : v) {
      char* end = nullptr;
      x = std::strtod(cursor, &end);
      ASSERT_NE(end, cursor) << "bad row: " << line;
      cursor = end;
    }
    const double e = v[0], edot = v[1], f1 = v[2], f2 = v[3];
    const Sample& q = points[row];
    ASSERT_NEAR(e, q.e, 1e-13) << "row " << row;
    ASSERT_NEAR(edot, q.edot, 1e-13) << "row " << row;
    double d1, d2;
    scheduler.Evaluate(q.e, q.edot, &d1, &d2);
    const bool match = std::abs(f1 - d1) <= 1e-9 && std::abs(f2 - d2) <= 1e-9;
    if (!match && ++mismatches <= 5) {  // details for the first few only
      ADD_FAILURE() << format << " e = " << q.e << " edot = " << q.edot << ": fuzzylite (" << f1
                    << ", " << f2 << ") vs Evaluate (" << d1 << ", " << d2 << ")";
    }
    max_error = std::max({max_error, std::abs(f1 - d1), std::abs(f2 - d2)});
    if (std::isnan(f1) || std::isnan(f2)) max_error = std::nan("");
    ++row;
  }
  EXPECT_EQ(row, points.size());
  char max_text[32];
  std::snprintf(max_text, sizeof(max_text), "%.3e", max_error);
  EXPECT_EQ(mismatches, 0) << "of " << points.size() << " points differ by more than 1e-9; max |"
                           << "difference| = " << max_text;
  ::testing::Test::RecordProperty(tag + "_" + format + "_max_abs_error", max_text);
  if (!::testing::Test::HasFailure()) {
    fs::remove_all(dir);
  } else {
    ADD_FAILURE() << "fuzzylite files kept in " << dir;
  }
}

TEST(FuzzyExportTest, FuzzyliteEvaluatesFllLikeSchedulerDefault) {
  CompareWithFuzzylite(FuzzyChannelParams{}, DefaultFuzzyRules(), "fll", "default");
}

TEST(FuzzyExportTest, FuzzyliteEvaluatesFllLikeSchedulerNonTrivial) {
  CompareWithFuzzylite(NonTrivialParams(), RandomRules(20240601), "fll", "nontrivial");
}

TEST(FuzzyExportTest, FuzzyliteEvaluatesFisLikeSchedulerDefault) {
  CompareWithFuzzylite(FuzzyChannelParams{}, DefaultFuzzyRules(), "fis", "default");
}

TEST(FuzzyExportTest, FuzzyliteEvaluatesFisLikeSchedulerNonTrivial) {
  CompareWithFuzzylite(NonTrivialParams(), RandomRules(20240601), "fis", "nontrivial");
}

}  // namespace
}  // namespace adrc
