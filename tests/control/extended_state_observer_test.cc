// The ESO on a double integrator ẍ = u + f with a known disturbance f: z3 converges to f, z1
// and z2 to the state; both the paper's ESO (11) and the bandwidth-parameterized one.
#include "src/control/extended_state_observer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/control/controller_gains.h"

namespace adrc {
namespace {

struct DoubleIntegrator {
  double x = 0.0, xd = 0.0;
  // Exact step with u + f held over h.
  void Step(double a, double h) {
    x += xd * h + 0.5 * a * h * h;
    xd += a * h;
  }
};

double RunAndReturnFinalError(const ExtendedStateObserver& prototype, double f_of_t(double),
                              double* max_late_error) {
  ExtendedStateObserver eso = prototype;
  DoubleIntegrator plant;
  const double h = 1e-3;
  eso.Reset(0.0, 0.0);
  double u_prev = 0.0;
  *max_late_error = 0.0;
  for (int k = 0; k < 3000; ++k) {
    const double t = k * h;
    eso.Update(plant.x, plant.xd, u_prev);
    const double u = std::sin(3.0 * t);  // some excitation, known to the observer
    if (t > 1.0) {
      *max_late_error = std::max(*max_late_error, std::abs(eso.state()[2] - f_of_t(t)));
    }
    plant.Step(u + f_of_t(t), h);  // f applied on [t, t + h]
    u_prev = u;
  }
  return std::abs(eso.state()[2] - f_of_t(3.0));
}

double ConstantDisturbance(double) { return 2.5; }
double SlowDisturbance(double t) { return 1.0 + 0.5 * std::sin(0.5 * t); }

TEST(ExtendedStateObserver, PaperEsoConvergesToAConstantDisturbance) {
  const EsoGains g;  // defaults: triple pole at −200 rad/s
  const ExtendedStateObserver eso(
      ExtendedStateObserver::PaperGain(g.gamma1, g.gamma2, g.gamma3, g.eta1, g.eta2, 1e-3), 1.0,
      1e-3);
  EXPECT_LT(eso.ErrorSpectralRadius(), 1.0);
  double late = 0.0;
  EXPECT_LT(RunAndReturnFinalError(eso, ConstantDisturbance, &late), 1e-9);
  EXPECT_LT(late, 1e-6);
}

TEST(ExtendedStateObserver, PaperEsoTracksASlowlyVaryingDisturbance) {
  const EsoGains g;
  const ExtendedStateObserver eso(
      ExtendedStateObserver::PaperGain(g.gamma1, g.gamma2, g.gamma3, g.eta1, g.eta2, 1e-3), 1.0,
      1e-3);
  double late = 0.0;
  RunAndReturnFinalError(eso, SlowDisturbance, &late);
  // ḟ ≤ 0.25 /s³: the lag of a 200 rad/s observer is a few ms, so the error is ~1e-3.
  EXPECT_LT(late, 5e-3);
}

TEST(ExtendedStateObserver, BandwidthEsoPlacesAllPolesAtExpOfMinusOmegaH) {
  const double h = 1e-3, w = 150.0;
  const ExtendedStateObserver eso(ExtendedStateObserver::BandwidthGain(w, h), 1.0, h);
  EXPECT_NEAR(eso.ErrorSpectralRadius(), std::exp(-w * h), 1e-4);  // triple root: ~cbrt(eps)
  double late = 0.0;
  EXPECT_LT(RunAndReturnFinalError(eso, ConstantDisturbance, &late), 1e-9);
  EXPECT_LT(late, 1e-6);
}

TEST(ExtendedStateObserver, HasNoBiasOnARamp) {
  // y = v t with no disturbance: the current estimator is exact for the model, so z1 = y.
  const EsoGains g;
  ExtendedStateObserver eso(
      ExtendedStateObserver::PaperGain(g.gamma1, g.gamma2, g.gamma3, g.eta1, g.eta2, 1e-3), 1.0,
      1e-3);
  eso.Reset(0.0, 0.5);
  for (int k = 1; k <= 2000; ++k) eso.Update(0.5 * k * 1e-3, 0.5, 0.0);
  EXPECT_NEAR(eso.state()[0], 1.0, 1e-12);
  EXPECT_NEAR(eso.state()[1], 0.5, 1e-12);
  EXPECT_NEAR(eso.state()[2], 0.0, 1e-10);
}

TEST(ExtendedStateObserver, ValidationRejectsAnUnstableDiscreteObserver) {
  ControllerConfig c;
  c.adrc.eso[2].gamma1 = 5000.0;  // γ1 h = 5: the discrete observer diverges
  const std::string err = ValidateControllerConfig(c);
  EXPECT_NE(err.find("adrc.eso[2]"), std::string::npos) << err;
  EXPECT_NE(err.find("unstable"), std::string::npos) << err;
}

}  // namespace
}  // namespace adrc
