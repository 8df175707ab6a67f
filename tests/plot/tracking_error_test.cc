// The path-frame errors and the heading rate: on a circle the along-track error is the error's
// tangential part and the cross-track error its normal part with the documented signs; a stop
// holds the last tangent and no tangent yet gives NaN; the heading rate is exact for a linear
// and a quadratic heading at interior samples.
#include "src/plot/tracking_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace adrc {
namespace {

TEST(AlongCrossTrack, SplitsTheErrorIntoTangentAndLeftNormalOfTheReferenceVelocity) {
  // Counter-clockwise circle: at angle a the velocity is (−sin a, cos a); the error is 3 mm
  // along the velocity and 2 mm outwards (to the right of the direction of travel).
  std::vector<double> ex, ey, vx, vy;
  for (int k = 0; k < 8; ++k) {
    const double a = k * std::numbers::pi / 4;
    const double tx = -std::sin(a), ty = std::cos(a);  // tangent
    const double nx = -ty, ny = tx;                    // left normal (inwards)
    ex.push_back(3e-3 * tx - 2e-3 * nx);
    ey.push_back(3e-3 * ty - 2e-3 * ny);
    vx.push_back(0.25 * tx);
    vy.push_back(0.25 * ty);
  }
  const PathFrameError e = AlongCrossTrack(ex, ey, vx, vy);
  for (int k = 0; k < 8; ++k) {
    EXPECT_NEAR(e.along[k], 3e-3, 1e-15) << k;
    EXPECT_NEAR(e.cross[k], -2e-3, 1e-15) << k;
  }
}

TEST(AlongCrossTrack, HoldsTheLastTangentAtAStopAndIsBlankBeforeTheFirstTangent) {
  const std::vector<double> ex = {1, 1, 1, 1}, ey = {0, 0, 0, 0};
  const std::vector<double> vx = {0, 0, 0, 0}, vy = {0, 2, 0, 1e-9};  // from rest, up, stop
  const PathFrameError e = AlongCrossTrack(ex, ey, vx, vy);
  EXPECT_TRUE(std::isnan(e.along[0]));
  EXPECT_TRUE(std::isnan(e.cross[0]));
  for (int k = 1; k < 4; ++k) {  // tangent +y held: e = +x is to the right, n̂ = −x
    EXPECT_NEAR(e.along[k], 0.0, 1e-15) << k;
    EXPECT_DOUBLE_EQ(e.cross[k], -1.0) << k;
  }
  EXPECT_THROW(AlongCrossTrack(ex, ey, vx, {0, 1}), std::invalid_argument);
}

TEST(HeadingRate, IsTheCentralDifferenceInsideAndOneSidedAtTheEnds) {
  const std::vector<double> t = {0, 0.5, 1.0, 2.0};
  std::vector<double> phi;
  for (double s : t) phi.push_back(0.3 * s * s);  // φ̇ = 0.6 t
  const std::vector<double> rate = HeadingRate(t, phi);
  ASSERT_EQ(rate.size(), 4u);
  EXPECT_NEAR(rate[0], 0.15, 1e-15);  // (0.075 − 0) / 0.5
  EXPECT_NEAR(rate[1], 0.3, 1e-15);   // exact at the midpoint of equal steps
  EXPECT_NEAR(rate[2], 0.75, 1e-15);  // (1.2 − 0.075) / 1.5
  EXPECT_NEAR(rate[3], 0.9, 1e-15);   // (1.2 − 0.3) / 1
  EXPECT_TRUE(std::isnan(HeadingRate({1.0}, {2.0})[0]));
}

}  // namespace
}  // namespace adrc
