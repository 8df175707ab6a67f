// The smoothing differentiator (optim/identification/differentiator.h): exactness for
// polynomials up to the fit's degree on irregular steps, the bias on a sine, the estimate of the
// measurement noise, and the unwrapping of the angles.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "optim/identification/differentiator.h"
#include "optim/identification/excitation.h"
#include "src/common/input_error.h"
#include "tests/optim/identification_test_util.h"

namespace adrc {
namespace {

using testing_util::MakeLog;

// Rows at times t_0 = 0, t_k = t_{k-1} + dt_k with every velocity channel v_c(t) = f(t + c) and
// the joint angles at their integral F.
template <typename F, typename Fi>
std::vector<LogSample> Rows(std::size_t n, double dt, double jitter, F f, Fi integral) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(1.0 - jitter, 1.0 + jitter);
  std::vector<LogSample> rows(n);
  double t = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0) t += dt * u(rng);
    rows[k].t = t;
    for (int c = 0; c < 4; ++c) rows[k].v[c] = f(t + c);
    rows[k].q[3] = integral(t + 2);
    rows[k].q[4] = integral(t + 3);
  }
  return rows;
}

TEST(Differentiator, DerivativeOfACubicIsExactOnIrregularSteps) {
  const auto f = [](double t) { return 1.0 + 2.0 * t - 0.5 * t * t + 0.1 * t * t * t; };
  const auto df = [](double t) { return 2.0 - t + 0.3 * t * t; };
  const auto F = [](double t) { return t + t * t - t * t * t / 6 + 0.025 * t * t * t * t; };
  DifferentiatorOptions o;
  o.order = 3;
  const EquationSampleSet set = BuildEquationSamples(MakeLog(Rows(2000, 1e-3, 0.3, f, F)), o);
  ASSERT_GT(set.data.equations.size(), 10u);
  for (const EquationSample& e : set.data.equations) {
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(e.vdot[c], df(e.t + c), 1e-8) << "t = " << e.t;
  }
}

TEST(Differentiator, DerivativeOfASineIsWithinTheQuadraticFitBias) {
  // A quadratic fit over ±H of sin(ωt) gives ω cos(ωt) (1 − (ωH)²/10 + …): for ω = π rad/s and
  // H = 0.05 s the relative bias is 0.25 %; 0.3 % of ω is the bound.
  const double w = M_PI;
  const auto f = [w](double t) { return std::sin(w * t); };
  const auto F = [w](double t) { return -std::cos(w * t) / w; };
  const EquationSampleSet set =
      BuildEquationSamples(MakeLog(Rows(4000, 1e-3, 0.0, f, F)), DifferentiatorOptions{});
  EXPECT_EQ(set.half_width, 50);
  double worst = 0.0;
  for (const EquationSample& e : set.data.equations) {
    for (int c = 0; c < 4; ++c)
      worst = std::max(worst, std::abs(e.vdot[c] - w * std::cos(w * (e.t + c))));
  }
  EXPECT_LT(worst, 3e-3 * w);
  EXPECT_GT(worst, 1e-4 * w);  // the bias is there: the bound is not vacuous
}

TEST(Differentiator, EstimatesTheWhiteMeasurementNoiseOfTheRates) {
  const auto f = [](double t) { return 0.3 * std::sin(2.0 * t); };
  const auto F = [](double t) { return -0.15 * std::cos(2.0 * t); };
  std::vector<LogSample> rows = Rows(20000, 1e-3, 0.0, f, F);
  std::mt19937_64 rng(9);
  std::normal_distribution<double> noise(0.0, 0.002);
  for (LogSample& r : rows) {
    for (int c = 0; c < 4; ++c) r.v[c] += noise(rng);
  }
  const EquationSampleSet set = BuildEquationSamples(MakeLog(rows), DifferentiatorOptions{});
  for (int c = 3; c < 7; ++c) EXPECT_NEAR(set.noise_std[static_cast<std::size_t>(c)], 0.002, 2e-4);
  // The noise-free angle θ2 (index 2 of the estimate) has a noise estimate far below it.
  EXPECT_LT(set.noise_std[2], 1e-5);
}

TEST(Differentiator, KernelWeightsSumToOneInDisjointWindowsWithinEachSegment) {
  const auto f = [](double t) { return std::sin(t); };
  const auto F = [](double t) { return -std::cos(t); };
  IdentificationLog log = MakeLog(Rows(1500, 1e-3, 0.3, f, F));
  log.segment_starts = {0, 700};  // a gap after row 699: no window may cross it
  const EquationSampleSet set = BuildEquationSamples(log, DifferentiatorOptions{});
  const int n = 2 * set.half_width + 1;
  EXPECT_EQ(set.stride, n);  // default: the window length
  ASSERT_GT(set.data.equations.size(), 10u);
  const EquationSample* previous = nullptr;
  for (const EquationSample& e : set.data.equations) {
    ASSERT_EQ(e.count, n - 1);
    double sum = 0.0;
    for (int j = 0; j < e.count; ++j) sum += set.data.weights[e.weight_offset + j];
    EXPECT_NEAR(sum, 1.0, 1e-12) << "t = " << e.t;  // Σ w_j = 1 on irregular steps
    EXPECT_EQ(e.row, e.first + static_cast<std::size_t>(set.half_width));
    const bool in_first = e.first + static_cast<std::size_t>(n) <= 700;
    EXPECT_TRUE(in_first || e.first >= 700) << "window at " << e.first << " crosses the gap";
    if (previous != nullptr && (previous->first >= 700) == (e.first >= 700)) {
      EXPECT_EQ(e.first - previous->first, static_cast<std::size_t>(n));  // disjoint
    }
    previous = &e;
  }
  EXPECT_GT(set.value_noise_gain, 0.0);
  EXPECT_GT(set.derivative_noise_gain, set.value_noise_gain);  // differentiating amplifies
}

TEST(Differentiator, UnwrapsJumpsOfTwoPiInTheAngles) {
  const auto f = [](double) { return 0.0; };
  const auto F = [](double) { return 0.0; };
  std::vector<LogSample> rows = Rows(100, 1e-3, 0.0, f, F);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const double phi = 3.0 + 0.01 * static_cast<double>(k);  // passes π at k = 15
    rows[k].q[2] = std::remainder(phi, 2.0 * M_PI);
  }
  bool unwrapped = false;
  const std::vector<Vec5<double>> q = UnwrappedConfigurations(MakeLog(rows), &unwrapped);
  EXPECT_TRUE(unwrapped);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_NEAR(q[k][2], 3.0 + 0.01 * static_cast<double>(k), 1e-12);
  }
}

TEST(Differentiator, AWindowLongerThanTheLogIsRefusedBeforeAnyWork) {
  const auto f = [](double t) { return std::sin(t); };
  const auto F = [](double t) { return -std::cos(t); };
  const IdentificationLog log = MakeLog(Rows(1500, 1e-3, 0.3, f, F));  // about 1.5 s
  DifferentiatorOptions o;
  o.window = 1e9;  // once ended in std::bad_alloc
  try {
    BuildEquationSamples(log, o);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--window = 1e+09 s: longer than the log"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("allowed: (0, 1.49"), std::string::npos) << e.what();
  }
}

TEST(ExcitationDesignOptionsInput, ADurationAboveAnHourIsRefused) {
  ExcitationDesignOptions o;
  o.duration = 1e9;  // once ended in std::bad_alloc
  EXPECT_NE(o.Validate().find("--duration = 1e+09 s: must be <= 3600 s"), std::string::npos)
      << o.Validate();
  o.duration = kMaxExcitationDuration;
  EXPECT_EQ(o.Validate(), "");
}

}  // namespace
}  // namespace adrc
