#pragma once
// The plant-parameter distribution an identification leaves (`--perturb-from identified.json`,
// docs/robustness.md "Plants from an identification").
//
// Identified parameters (the base set B of identifiability.h, k of them, in the covariance's
// order) are drawn from the multivariate normal of the estimate θ̂_B and its covariance Σ:
//   x = θ̂_B + L z,   z ~ N(0, I_k),   L = V Λ₊^{1/2}  with Σ = V Λ Vᵀ (symmetric eigen-
//   decomposition), Λ₊ = max(Λ, 0): a positive SEMI-definite Σ (a zero eigenvalue: an exact
//   combination) is sampled exactly, round-off negatives (λ ≥ −kPsdTolerance · λ_max) count as 0.
// Parameters reported not identifiable (dependent set D) follow the fallback
//   θ_j = θ̂_j (1 + F/100 · (2u − 1)),  u ~ U[0, 1),  F = fallback_percent (±20 % by default)
// around the file's value θ̂_j (the prior the identification held them at), and the base
// parameters that stand for a combination c_b = θ_b + Σ_j a_bj θ_j move with them so that the
// combination the data determined keeps its distribution:
//   θ_b = x_b − Σ_j a_bj (θ_j − θ̂_j).
// Truncation (every physical parameter stays positive): a draw is accepted when every strictly
// positive parameter (masses, lengths, inertias, r, b, d) is ≥ kMinFractionOfEstimate of its
// estimate; otherwise it is drawn again from fresh streams (at most kMaxDrawAttempts times, then
// the estimate itself). Non-negative parameters (viscous friction, l1) are clipped at 0. With
// standard deviations of a few percent (a good identification) no draw is rejected and the
// samples have exactly the mean θ̂ and covariance Σ.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "src/model/model_parameters.h"

namespace adrc {

struct IdentifiedPlantDistribution {
  struct Parameter {
    std::string name;  ///< one of kModelParameterNames, not g
    double estimate = 0.0;
  };
  std::vector<Parameter> identified;  ///< the multivariate normal's, in covariance order
  Eigen::MatrixXd covariance;         ///< k × k, parameter units
  std::vector<Parameter> fallback;    ///< not identifiable: uniform ±fallback_percent
  double fallback_percent = 20.0;
  /// k × |fallback|: a_bj of the combination base parameter b stands for (0: none).
  Eigen::MatrixXd coupling;

  /// Provenance: the file as given and FNV-1a-64 of its text (16 hex digits).
  std::string source;
  std::string source_fnv1a64;

  /// identified names, then fallback names (the order of a sample's draws).
  std::vector<std::string> Names() const;
};

inline constexpr double kPsdTolerance = 1e-9;          ///< relative to the largest eigenvalue
inline constexpr double kSymmetryTolerance = 1e-9;     ///< relative to √(Σ_aa Σ_bb)
inline constexpr double kMinFractionOfEstimate = 0.1;  ///< strictly positive parameters
inline constexpr int kMaxDrawAttempts = 100;
inline constexpr double kMaxFallbackPercent = 90.0;

/// Empty when valid, else a message naming the first bad field as a path of identified.json
/// ("covariance.matrix[0][1] = 2e-05: must equal covariance.matrix[1][0] = 1e-05 (a covariance
/// is symmetric)"): at least one identified parameter; names of the plant model (not g), none
/// twice; estimates in the parameter's range; a square, finite, symmetric, positive
/// semi-definite covariance with a non-negative diagonal; coupling of the right shape.
std::string ValidateIdentifiedDistribution(const IdentifiedPlantDistribution& d);

/// L with L Lᵀ = Σ₊ (see above). Precondition: the distribution validated.
Eigen::MatrixXd CovarianceFactor(const Eigen::MatrixXd& covariance);

/// One draw (identified, then fallback values, Names() order) from the standard normals z
/// (size k) and the uniforms u (size |fallback|), before truncation.
std::vector<double> IdentifiedDraw(const IdentifiedPlantDistribution& d, const Eigen::MatrixXd& l,
                                   const std::vector<double>& z, const std::vector<double>& u);

/// True when every strictly positive parameter of the draw is ≥ kMinFractionOfEstimate of its
/// estimate; clips the non-negative ones at 0.
bool AcceptIdentifiedDraw(const IdentifiedPlantDistribution& d, std::vector<double>* values);

/// The estimates, Names() order (the draw used when every attempt was rejected).
std::vector<double> IdentifiedEstimates(const IdentifiedPlantDistribution& d);

}  // namespace adrc
