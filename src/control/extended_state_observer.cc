#include "src/control/extended_state_observer.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "adrc_runtime/law_coefficients.h"

namespace adrc {

ExtendedStateObserver::ExtendedStateObserver(const Eigen::Matrix<double, 3, 2>& discrete_gain,
                                             double b0, double sample_time) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 2; ++j) coefficients_.gain[i][j] = discrete_gain(i, j);
  }
  coefficients_.b0 = b0;
  coefficients_.h = sample_time;
}

namespace {

Eigen::Matrix<double, 3, 2> GainOf(const EsoCoefficientsOf<double>& c) {
  Eigen::Matrix<double, 3, 2> L;
  L << c.gain[0][0], c.gain[0][1], c.gain[1][0], c.gain[1][1], c.gain[2][0], c.gain[2][1];
  return L;
}

}  // namespace

Eigen::Matrix<double, 3, 2> ExtendedStateObserver::PaperGain(double gamma1, double gamma2,
                                                             double gamma3, double eta1,
                                                             double eta2, double sample_time) {
  return GainOf(
      adrc_runtime::PaperEsoCoefficients({gamma1, gamma2, gamma3, eta1, eta2}, sample_time));
}

Eigen::Matrix<double, 3, 2> ExtendedStateObserver::BandwidthGain(double omega_o,
                                                                 double sample_time) {
  return GainOf(adrc_runtime::BandwidthEsoCoefficients(omega_o, 1.0, sample_time));
}

double ExtendedStateObserver::ErrorSpectralRadius() const {
  const double h = coefficients_.h;
  Eigen::Matrix<double, 3, 2> gain;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 2; ++j) gain(i, j) = coefficients_.gain[i][j];
  }
  Eigen::Matrix3d Ad;
  Ad << 1.0, h, 0.5 * h * h, 0.0, 1.0, h, 0.0, 0.0, 1.0;
  Eigen::Matrix<double, 2, 3> C = Eigen::Matrix<double, 2, 3>::Zero();
  C(0, 0) = 1.0;
  C(1, 1) = 1.0;
  const Eigen::Matrix3d E = (Eigen::Matrix3d::Identity() - gain * C) * Ad;
  return Eigen::EigenSolver<Eigen::Matrix3d>(E, false).eigenvalues().cwiseAbs().maxCoeff();
}

}  // namespace adrc
