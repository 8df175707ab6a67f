#include "src/control/extended_state_observer.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace adrc {

ExtendedStateObserver::ExtendedStateObserver(const Eigen::Matrix<double, 3, 2>& discrete_gain,
                                             double b0, double sample_time)
    : gain_(discrete_gain), b0_(b0), h_(sample_time) {}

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
  Eigen::Matrix3d Ad;
  Ad << 1.0, h_, 0.5 * h_ * h_, 0.0, 1.0, h_, 0.0, 0.0, 1.0;
  Eigen::Matrix<double, 2, 3> C = Eigen::Matrix<double, 2, 3>::Zero();
  C(0, 0) = 1.0;
  C(1, 1) = 1.0;
  const Eigen::Matrix3d E = (Eigen::Matrix3d::Identity() - gain_ * C) * Ad;
  return Eigen::EigenSolver<Eigen::Matrix3d>(E, false).eigenvalues().cwiseAbs().maxCoeff();
}

}  // namespace adrc
