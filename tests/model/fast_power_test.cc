// FastPower (runtime/include/adrc_runtime/fast_power.h): a^θ against std::pow, within the error
// its definition exp(θ log a) allows, (2 + |θ ln a|) · 2⁻⁵², on log-uniform a over 1e-12…1e12
// and uniform θ in (0, 1) (fal's range), on large exponents, and at exact points (a = 1, θ = 0);
// outside the fast path it is std::exp(θ · std::log(a)) to the bit.
#include "src/model/fast_power.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

namespace adrc {
namespace {

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// |got − want| / want against the bound (2 + |θ ln a|) · 2⁻⁵² (want from std::pow).
void ExpectNearPow(double a, double theta) {
  const double want = std::pow(a, theta);
  const double got = FastPower(a, theta);
  const double bound = (2.0 + std::abs(theta * std::log(a))) * 0x1p-52;
  EXPECT_LE(std::abs(got - want), bound * want) << "a = " << a << ", θ = " << theta;
}

TEST(FastPower, IsWithinItsBoundOfPowOverFalsRange) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> log10_a(-12.0, 12.0);
  std::uniform_real_distribution<double> theta(1e-6, 1.0);
  for (int i = 0; i < 200000; ++i) ExpectNearPow(std::pow(10.0, log10_a(rng)), theta(rng));
}

TEST(FastPower, IsWithinItsBoundForLargeExponents) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> log2_a(-990.0, 990.0);
  std::uniform_real_distribution<double> theta(-0.7, 0.7);
  for (int i = 0; i < 100000; ++i) ExpectNearPow(std::exp2(log2_a(rng)), theta(rng));
}

TEST(FastPower, IsExactWhereThePowerIsOne) {
  for (double theta : {0.0, 0.25, 0.5, 0.9, 3.0}) EXPECT_EQ(FastPower(1.0, theta), 1.0);
  for (double a : {1e-9, 0.5, 2.0, 7.0, 1e9}) EXPECT_EQ(FastPower(a, 0.0), 1.0);
}

TEST(FastPower, OutsideTheFastPathIsTheLibraryFormula) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const struct {
    double a, theta;
  } cases[] = {{0.0, 0.5},    {1e-310, 0.5}, {0x1p-1001, 0.5}, {0x1p1001, 0.5}, {1e308, 0.5},
               {inf, 0.5},    {nan, 0.5},    {-2.0, 0.5},      {2.0, nan},      {1e300, 1.1},
               {1e-300, 1.1}, {2.0, 1e4},    {0.5, -1e4}};
  for (const auto& c : cases) {
    EXPECT_TRUE(SameBits(FastPower(c.a, c.theta), std::exp(c.theta * std::log(c.a))))
        << "a = " << c.a << ", θ = " << c.theta;
  }
}

}  // namespace
}  // namespace adrc
