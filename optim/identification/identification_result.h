#pragma once
// What `Identify()` (identifier.h) returns: the estimates with their standard deviations, the
// identifiability analysis, the fit statistics per coordinate and every Ceres solve.
// identified.json (src/io/reports/identification_json.cc) is written from this struct.

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "optim/identification/differentiator.h"
#include "optim/identification/identifiability.h"
#include "optim/identification/identification_options.h"
#include "optim/identification/identification_parameters.h"

namespace adrc {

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

}  // namespace adrc
