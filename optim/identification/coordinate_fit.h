#pragma once
// The statistics of one coordinate's residuals e_k = model − measured (k = 1 … n) against the
// measured values y_k (identification_result.h, CoordinateFit):
//
//   mean = Σ e_k / n,   rms = √(Σ e_k² / n),   max |e_k|,
//   R² = 1 − Σ e_k² / Σ (y_k − ȳ)²   (NaN when y is constant),
//   ρ₁ = Σ_{k>1} (e_k − mean)(e_{k−1} − mean) / Σ (e_k − mean)²   (0 when e is constant).

#include <string>
#include <vector>

#include "optim/identification/identification_result.h"

namespace adrc {

CoordinateFit SummarizeResiduals(const std::string& name, const std::string& unit,
                                 const std::vector<double>& residuals,
                                 const std::vector<double>& measured, double whitening_std);

}  // namespace adrc
