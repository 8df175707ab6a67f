#pragma once
// The torque figure of `adrc identify` (docs/identification.md): for every equation, the
// measured filtered torques τ̄_k (tau_l, tau_r, tau_1, tau_2) beside the model's prediction with
// the identified parameters (model_tau_*), [N m], against the equation's time t [s].
//
//   DIR/figures/torques.csv          t,tau_l,tau_r,tau_1,tau_2,model_tau_l,…,model_tau_2
//                                    (10 significant digits)
//   DIR/figures/torques.{png,svg}    drawn by src/plot; the pitch torque on the right axis

#include <string>

#include "optim/identification/identification_result.h"

namespace adrc {

/// The contents of torques.csv.
std::string TorqueComparisonCsv(const IdentificationResult& result);

struct TorqueFigure {
  std::string png;      ///< the PNG drawn, empty when it was not
  std::string warning;  ///< why it was not drawn (gnuplot missing, …), empty when it was
};

/// Creates DIR/figures, writes torques.csv (throws when it cannot) and draws the figure (whose
/// failure is only reported in the result).
TorqueFigure WriteTorqueFigure(const std::string& dir, const IdentificationResult& result);

}  // namespace adrc
