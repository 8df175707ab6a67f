#include "src/control/extended_state_observer.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace adrc {

ExtendedStateObserver::ExtendedStateObserver(const Eigen::Matrix<double, 3, 2>& discrete_gain,
                                             double b0, double sample_time) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 2; ++j) coefficients_.gain[i][j] = discrete_gain(i, j);
  }
  coefficients_.b0 = b0;
  coefficients_.h = sample_time;
}

Eigen::Matrix<double, 3, 2> ExtendedStateObserver::PaperGain(double gamma1, double gamma2,
                                                             double gamma3, double eta1,
                                                             double eta2, double sample_time) {
  Eigen::Matrix<double, 3, 2> L;
  L << gamma1, 0.0, 0.0, gamma2, gamma3 * eta1, gamma3 * eta2;
  return L * sample_time;
}

Eigen::Matrix<double, 3, 2> ExtendedStateObserver::BandwidthGain(double omega_o,
                                                                 double sample_time) {
  const double beta = std::exp(-omega_o * sample_time);
  const double a = 1.0 - beta;
  Eigen::Matrix<double, 3, 2> L = Eigen::Matrix<double, 3, 2>::Zero();
  L(0, 0) = 1.0 - beta * beta * beta;
  L(1, 0) = 1.5 * a * a * (1.0 + beta) / sample_time;
  L(2, 0) = a * a * a / (sample_time * sample_time);
  return L;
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
