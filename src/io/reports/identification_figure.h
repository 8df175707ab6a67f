#pragma once
// The data of the torque figure of `adrc identify` (docs/identification.md): for every
// equation, the measured filtered torques τ̄_k (tau_l, tau_r, tau_1, tau_2) beside the model's
// prediction with the identified parameters (model_tau_*), [N m], against the equation's time t
// [s]. The figure itself is drawn by src/plot/identification_figures.h.
//
//   DIR/figures/torques.csv          t,tau_l,tau_r,tau_1,tau_2,model_tau_l,…,model_tau_2
//                                    (10 significant digits)

#include <string>

#include "optim/identification/identification_result.h"

namespace adrc {

/// The contents of torques.csv.
std::string TorqueComparisonCsv(const IdentificationResult& result);

/// Creates DIR/figures and writes torques.csv there atomically; returns its path. Throws
/// std::system_error when it cannot.
std::string WriteTorqueComparisonCsv(const std::string& dir, const IdentificationResult& result);

}  // namespace adrc
