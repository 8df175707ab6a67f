#pragma once
// Model identification from a log (docs/identification.md): `adrc identify`.
//
// Equation error (the default, and the first stage of output error):
//   1. equations every `stride` samples from the smoothing differentiator (differentiator.h):
//      r_k(θ) = Mr(q̄_k) v̇_k + h(q̄_k, v̄_k) + τ_c − τ̄_k − J_aᵀ F̄_k  (+ kinematics if r, b, d);
//   2. pass 1: every requested parameter free, residual coordinate i divided by the RMS of τ̄_i
//      (a unit-free start), no robust loss, Levenberg–Marquardt from the prior (the scenario's
//      nominal model); the per-coordinate residual standard deviations σ_i of this fit
//      (1.4826 · MAD with a robust loss, RMS otherwise) whiten the second pass;
//   3. identifiability of the whitened, scaled Jacobian at the pass-1 solution
//      (identifiability.h): base parameters B, dependent D (held at their prior values), the
//      identifiable combinations and the condition numbers;
//   4. pass 2: only B free, whitened residuals r_i / σ_i, the robust loss ρ applied to each
//      equation's squared norm (huber:K / cauchy:K with K in units of the RMS over the
//      equation's coordinates: Ceres' HuberLoss(K √m), m = components per equation);
//   5. covariance: ceres::Covariance (DENSE_SVD, null_space_rank = −1, i.e. the
//      Moore–Penrose pseudo-inverse, safe for rank deficiency) of the pass-2 problem, scaled by
//      the residual variance factor σ̂² = Σ_k ρ'(s_k) ‖r_k‖² / (Σ_k ρ'(s_k) m − |B|).
// All derivatives are ceres::Jet (AutoDiffCostFunction) through the templated model; the
// positivity of masses, lengths and inertias and the non-negativity of friction are lower
// bounds (the equation error is linear in the masses, inertias and friction, so
// Gauss–Newton converges in one or two steps, which a log-parameterization would spoil).
//
// Output error (refinement, from the equation-error estimate): the log is cut into segments of
// `segment_duration`; each segment's reduced initial state z0 = (φ, θ1, θ2, v) is a free
// parameter block (multiple shooting without continuity constraints), and the model is
// simulated under the logged τ, F by RK4 over every log interval (identification_model.h),
// with ceres::Jet through the integrator. Residuals: (z_sim − z_meas)/σ_c per channel c and
// sample, σ_c from the measurement-noise estimate in pass 1 and from the residual RMS in
// pass 2. Short segments keep the unstable open-loop dynamics (the arm held against gravity)
// from diverging and make the problem well conditioned; the segment states are eliminated by
// the Schur complement (DENSE_SCHUR). The base set is the one from equation error.
//
// Every function throws InputError for data that cannot be used (too few equations, no
// excitation at all, --strict with unidentifiable parameters) before writing anything.
//
// Where the stages are: the equations (differentiator.h), the excitation of each motion
// (motion_excitation.h), scaling, passes 1 and 2, the noise Jacobian and the equation fit
// (equation_error.h, on the Ceres problem of equation_problem.h), identifiability
// (identifiability.h), the covariance in parameter units (covariance.h), output error
// (output_error.h); the Ceres helpers they share are ceres_support.h. Identify() runs them in
// this order and words the reasons, warnings and combinations of the result.

#include <vector>

#include "optim/identification/identification_log.h"
#include "optim/identification/identification_options.h"
#include "optim/identification/identification_parameters.h"
#include "optim/identification/identification_result.h"

namespace adrc {

/// The default parameter set (masses, inertias, viscous friction).
std::vector<int> DefaultIdentificationParameters();

/// Identifies the requested parameters from `log`, starting from and falling back on `prior`.
/// Throws InputError (see the header comment).
IdentificationResult Identify(const IdentificationLog& log,
                              const IdentifiedParameters<double>& prior,
                              const IdentificationOptions& options);

}  // namespace adrc
