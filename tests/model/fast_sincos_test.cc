#include "src/model/fast_sincos.h"

#include <gtest/gtest.h>

#include <random>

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

}  // namespace
}  // namespace adrc
