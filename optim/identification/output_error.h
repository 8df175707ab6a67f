#pragma once
// Output-error refinement of an equation-error estimate (identifier.h, "Output error"):
// segmented multiple shooting over the log, every segment's reduced initial state
// z0 = (φ, θ1, θ2, v) a free parameter block, the model simulated by RK4 under the logged τ, F
// (identification_model.h) with ceres::Jet through the integrator. Pass 1 whitens the channels
// by the measurement-noise estimate, pass 2 by the pass-1 residual RMS with the robust loss;
// the base set is the one from equation error. The covariance is ceres::Covariance (SPARSE_QR)
// of pass 2 scaled by σ̂² = 2 · cost / (residuals − |B| − 7 · segments).

#include "optim/identification/identification_log.h"
#include "optim/identification/identification_options.h"
#include "optim/identification/identification_result.h"

namespace adrc {

/// Replaces result->estimate, the base parameters' estimates and std, the covariance, σ̂², the
/// combinations' values and the fits (output_fit, and fit / predicted_torque at the refined
/// estimate); appends the Ceres summaries and warnings. Throws InputError when the log gives no
/// segment.
void RefineByOutputError(const IdentificationLog& log, const IdentificationOptions& options,
                         IdentificationResult* result);

}  // namespace adrc
