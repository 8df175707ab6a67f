#pragma once
// Discrete extended state observer for one channel of the linearized plant ẍ = b0 u + f,
// x1 = y, x2 = ẏ, x3 = f (the total disturbance, modelled as constant between samples).
//
// Continuous form (the paper's eq. 11 is L = [γ1 0; 0 γ2; γ3η1 γ3η2], b0 = 1):
//   ż = A z + B u + L (m − C z),  m = [y, ẏ]ᵀ,  A = [0 1 0; 0 0 1; 0 0 0],  B = [0 b0 0]ᵀ,
//   C = [1 0 0; 0 1 0].
//
// Discrete form used here: the "current" estimator (predict with the exact discretization of
// the model, then correct with the newest measurement; Miklosovic, Radke & Gao 2006):
//   predict:  z̄_k = A_d z_{k−1} + B_d u_{k−1},   A_d = [1 h h²/2; 0 1 h; 0 0 1],
//                                                 B_d = b0 [h²/2, h, 0]ᵀ
//   correct:  z_k = z̄_k + L_d (m_k − C z̄_k)
// It has no steady-state bias on ramps (a ZOH-discretized predictor lags a ramp by ~v h/2), and
// z_k already uses m_k, so the control computed from it has no extra sample of delay.
//   Paper ESO:  L_d = L h (the discrete gain of eq. 11; stable iff ρ((I − L_d C) A_d) < 1,
//               see ErrorSpectralRadius, which ValidateControllerConfig checks).
//   Linear ADRC: L_d with all three discrete poles at β = e^{−ω_o h} (Miklosovic et al.):
//               l1 = 1 − β³,  l2 = 3 (1 − β)² (1 + β) / (2h),  l3 = (1 − β)³ / h².
// Update() costs about 20 multiply-adds.

#include <Eigen/Core>

#include "adrc_runtime/adrc_law.h"

namespace adrc {

/// L_d (3×2), b0 and h of one observer, on double or Lanes<K> (one run per lane), and one
/// period of the current estimator above on z = [z1, z2, z3] (predict with the input applied
/// over the last period, correct with (y, ẏ)): the runtime's (adrc_runtime/adrc_law.h), which
/// the deployed controller runs too.
using adrc_runtime::EsoCoefficientsOf;
using adrc_runtime::UpdateEsoState;

class ExtendedStateObserver {
 public:
  ExtendedStateObserver() = default;
  /// `discrete_gain` is L_d (3×2), `b0` the input gain, `sample_time` h [s].
  ExtendedStateObserver(const Eigen::Matrix<double, 3, 2>& discrete_gain, double b0,
                        double sample_time);

  /// L_d = L h for the paper's eq. (11) gains.
  static Eigen::Matrix<double, 3, 2> PaperGain(double gamma1, double gamma2, double gamma3,
                                               double eta1, double eta2, double sample_time);
  /// L_d placing the three discrete poles at e^{−ω_o h} (position measurement only).
  static Eigen::Matrix<double, 3, 2> BandwidthGain(double omega_o, double sample_time);

  /// Spectral radius of the error dynamics (I − L_d C) A_d; the observer converges iff < 1.
  double ErrorSpectralRadius() const;

  void Reset(double y, double ydot, double disturbance = 0.0) { z_ << y, ydot, disturbance; }
  /// One period: predict with the input applied over the last period, correct with (y, ẏ).
  void Update(double y, double ydot, double u_previous) {
    UpdateEsoState(coefficients_, y, ydot, u_previous, z_.data());
  }
  const Eigen::Vector3d& state() const { return z_; }
  const EsoCoefficientsOf<double>& coefficients() const { return coefficients_; }

 private:
  EsoCoefficientsOf<double> coefficients_;
  Eigen::Vector3d z_ = Eigen::Vector3d::Zero();
};

}  // namespace adrc
