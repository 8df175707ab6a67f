#include "src/model/fast_sincos.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace adrc {
namespace {

TEST(FastSinCos, AgreesWithLibmToAboutOneUlp) {
  std::mt19937_64 rng(3);
  for (double range : {0.8, 4.0, 100.0, 9e4}) {
    std::uniform_real_distribution<double> u(-range, range);
    double worst = 0.0;
    for (int i = 0; i < 200000; ++i) {
      const double x = u(rng);
      double s, c;
      FastSinCos(x, &s, &c);
      worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
    }
    EXPECT_LT(worst, 3e-16 * std::max(1.0, range / 10.0)) << "range " << range;
  }
  double s, c;
  FastSinCos(0.0, &s, &c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
  FastSinCos(1e7, &s, &c);  // fallback
  EXPECT_EQ(s, std::sin(1e7));
  FastSinCos(std::nan(""), &s, &c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

// The reduction rounds x·2/π to nearest with ties to even, which is symmetric: sin is exactly
// odd and cos exactly even, also at the quadrant boundaries (odd multiples of π/4, where x·2/π
// is closest to a half-integer) and on either side of them.
TEST(FastSinCos, ExactlyOddAndEvenAcrossQuadrantBoundaries) {
  std::vector<double> xs = {1e-300, 0.1, 0.5, 1.0, 2.0, 3.0, 1e4, 9.9e4};
  for (int n = 0; n < 2000; ++n) {
    const double x = (n + 0.5) * 1.5707963267948966;
    xs.insert(xs.end(), {x, std::nextafter(x, 0.0), std::nextafter(x, 1e9)});
  }
  for (double x : xs) {
    double s, c, sm, cm;
    FastSinCos(x, &s, &c);
    FastSinCos(-x, &sm, &cm);
    ASSERT_EQ(sm, -s) << "x = " << x;
    ASSERT_EQ(cm, c) << "x = " << x;
    ASSERT_LT(std::abs(s - std::sin(x)), 1e-12) << "x = " << x;
  }
}

}  // namespace
}  // namespace adrc
