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

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "optim/identification/differentiator.h"
#include "optim/identification/identifiability.h"
#include "optim/identification/identification_log.h"
#include "optim/identification/identification_parameters.h"

namespace adrc {

enum class IdentificationMethod { kEquationError, kOutputError };
const char* IdentificationMethodName(IdentificationMethod method);
/// "equation-error" / "output-error"; throws InputError otherwise.
IdentificationMethod ParseIdentificationMethod(const std::string& name);

enum class LossKind { kNone, kHuber, kCauchy };
struct LossSpec {
  LossKind kind = LossKind::kNone;
  double scale = 0.0;  ///< K (whitened units)
  std::string ToString() const;
};
/// "none", "huber:K", "cauchy:K" (K > 0); throws InputError with the accepted forms.
LossSpec ParseLossSpec(const std::string& text);

struct IdentificationOptions {
  std::vector<int> parameters;  ///< indices (kIdentificationParameterNames); empty = default set
  IdentificationMethod method = IdentificationMethod::kEquationError;
  LossSpec loss;
  DifferentiatorOptions differentiator;
  IdentifiabilityOptions identifiability;
  double coulomb_velocity = 0.01;  ///< v_ε of the smooth Coulomb sign [rad/s]
  int max_iterations = 100;
  int threads = 2;
  bool strict = false;  ///< unidentifiable requested parameters are an error (InputError)
  // Output error.
  double segment_duration = 0.25;  ///< [s]
  int output_error_iterations = 30;
};

/// One Ceres solve, as reported.
struct CeresRunSummary {
  std::string stage;  ///< "equation-error pass 1", …
  std::string termination;
  std::string message;
  int iterations = 0;
  double initial_cost = 0.0;
  double final_cost = 0.0;
  double seconds = 0.0;
  int num_residual_blocks = 0;
  int num_residuals = 0;
  int num_parameters = 0;
  bool usable = false;
};

enum class EstimateStatus { kIdentified, kNotIdentifiable };

struct ParameterEstimate {
  int index = 0;  ///< kIdentificationParameterNames
  std::string name;
  double prior = 0.0;
  double scale = 0.0;  ///< s_j of the scaled units
  double estimate = 0.0;
  double std = 0.0;  ///< NaN unless identified
  EstimateStatus status = EstimateStatus::kIdentified;
  std::string reason;     ///< why not identifiable
  bool at_bound = false;  ///< the estimate sits on its lower bound
};

struct CombinationTerm {
  int index = 0;
  double coefficient = 0.0;
};

/// What a base parameter's estimate stands for when dependent parameters leak into it.
struct IdentifiedCombination {
  std::string expression;  ///< "m0 + m1"
  std::vector<CombinationTerm> terms;
  double value = 0.0;  ///< with the dependent parameters at their prior values
  double std = 0.0;
};

struct CoordinateFit {
  std::string name;
  std::string unit;
  std::size_t count = 0;
  double rms = 0.0;   ///< RMS residual
  double r2 = 0.0;    ///< 1 − SS_res / SS_tot of the measured quantity
  double mean = 0.0;  ///< mean residual
  double max_abs = 0.0;
  double whitening_std = 0.0;  ///< σ_i used to whiten
  double lag1_autocorrelation = 0.0;
};

/// How much one motion of the robot was excited.
struct MotionExcitation {
  std::string name;  ///< "platform forward speed V", …
  std::string unit;  ///< of the velocity
  double rms_velocity = 0.0;
  double rms_acceleration = 0.0;
  bool moving = true;
};

struct IdentificationResult {
  IdentifiedParameters<double> prior;
  IdentifiedParameters<double> estimate;      ///< dependent parameters at their prior values
  std::vector<ParameterEstimate> parameters;  ///< requested ones, index order
  std::vector<int> identified;                ///< positions in `parameters` of the base set
  Eigen::MatrixXd covariance;                 ///< over `identified`, parameter units
  Eigen::MatrixXd covariance_iid_unscaled;  ///< (JᵀJ)⁻¹ before σ̂² (scaled units), for tests
  Eigen::MatrixXd correlation;
  std::vector<IdentifiedCombination> combinations;
  IdentifiabilityAnalysis identifiability;  ///< columns = positions in `parameters`
  double residual_variance_factor = 1.0;    ///< σ̂²
  std::size_t num_equations = 0;
  std::size_t num_downweighted = 0;  ///< equations with robust weight ρ' < 0.5
  bool kinematics = false;           ///< kinematic residuals included
  /// The residual is affine in the free parameters (masses, inertias, friction): the
  /// regressor was computed once by autodiff and reused (else: autodiff at every iteration).
  bool affine_regressor = false;
  std::vector<CoordinateFit> fit;         ///< τ_l, τ_r, τ_1, τ_2 (+ ẋ_c, ẏ_c, φ̇)
  std::vector<CoordinateFit> output_fit;  ///< output error: φ, θ1, θ2, v (empty otherwise)
  std::vector<MotionExcitation> excitation;
  std::vector<CeresRunSummary> ceres;
  std::vector<std::string> warnings;
  EquationSampleSet equations;  ///< what the fit used (samples kept for the torque figure)
  std::vector<Vec4<double>> predicted_torque;  ///< model torque at each equation
  IdentificationMethod method = IdentificationMethod::kEquationError;
  std::size_t output_error_segments = 0;
  double seconds = 0.0;  ///< wall time of Identify()
};

/// The default parameter set (masses, inertias, viscous friction).
std::vector<int> DefaultIdentificationParameters();

/// Identifies the requested parameters from `log`, starting from and falling back on `prior`.
/// Throws InputError (see the header comment).
IdentificationResult Identify(const IdentificationLog& log,
                              const IdentifiedParameters<double>& prior,
                              const IdentificationOptions& options);

/// Equation-error residuals (unwhitened, 4 per equation) of `params` on `data`.
std::vector<Vec4<double>> EquationErrorResiduals(const EquationData& data,
                                                 const IdentifiedParameters<double>& params);

}  // namespace adrc
