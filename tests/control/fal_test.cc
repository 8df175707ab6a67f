#include "src/control/fal.h"

#include <gtest/gtest.h>

#include <random>

namespace adrc {
namespace {

TEST(Fal, IsOddAndMatchesTheReferenceForm) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (double theta : {0.1, 0.5, 0.75, 0.99}) {
    for (double delta : {1e-4, 0.002, 0.05}) {
      const FalFunction fal(theta, delta);
      for (int i = 0; i < 1000; ++i) {
        const double x = u(rng);
        EXPECT_DOUBLE_EQ(fal(-x), -fal(x));
        EXPECT_NEAR(fal(x), Fal(x, theta, delta), 1e-14);
      }
      EXPECT_EQ(fal(0.0), 0.0);
    }
  }
}

TEST(Fal, IsContinuousAtDelta) {
  for (double theta : {0.1, 0.5, 0.75, 0.99}) {
    for (double delta : {1e-4, 0.002, 0.05}) {
      const FalFunction fal(theta, delta);
      const double inside = fal(delta);  // linear branch at |ξ| = δ
      const double outside = fal(std::nextafter(delta, 1.0));
      EXPECT_NEAR(inside, std::pow(delta, theta), 1e-15);
      EXPECT_NEAR(outside, inside, 1e-12 * inside);
      EXPECT_NEAR(fal(-delta), -inside, 1e-15);
    }
  }
}

TEST(Fal, HasHighGainNearZeroAndSublinearGrowth) {
  const FalFunction fal(0.5, 0.01);
  EXPECT_NEAR(fal(0.001) / 0.001, std::pow(0.01, -0.5), 1e-9);  // slope δ^(θ−1) = 10
  EXPECT_NEAR(fal(4.0), 2.0, 1e-12);                            // |ξ|^θ beyond δ
}

}  // namespace
}  // namespace adrc
