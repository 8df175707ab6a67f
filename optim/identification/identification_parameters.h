#pragma once
// The parameters `adrc identify` can estimate: the 16 scalars of ModelParameters
// (kModelParameterNames, in that order, src/model/model_parameter_table.h; g is known and never
// estimated: the table's one row that is not `uncertain`) followed by four Coulomb
// friction coefficients that the controller's model does not have:
//
//   index  0 … 15   m0 m1 m2 l1 l2 J0 J1 J2 r b d g viscous_l viscous_r viscous_1 viscous_2
//   index 16 … 19   coulomb_l coulomb_r coulomb_1 coulomb_2   [N·m]
//
// The Coulomb term added to the reduced dynamics is τ_c,i = F_c,i · tanh(v_i / v_ε) (a smooth
// sign, v_ε the "Coulomb velocity" of IdentificationOptions), so that the residual stays
// differentiable. Templated on the scalar (double and ceres::Jet).

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "src/model/model_parameters.h"

namespace adrc {

inline constexpr int kNumCoulombParameters = 4;
inline constexpr int kNumIdentificationParameters = kNumModelParameters + kNumCoulombParameters;
inline constexpr int kGravityIndex = ParameterIndex("g");

/// The Coulomb coefficients (indices 16 … 19) and their unit.
inline constexpr std::array<std::string_view, kNumCoulombParameters> kCoulombParameterNames = {
    "coulomb_l", "coulomb_r", "coulomb_1", "coulomb_2"};
inline constexpr std::string_view kCoulombUnit = "N m";

/// The model's names (kModelParameterNames), then kCoulombParameterNames.
inline constexpr std::array<std::string_view, kNumIdentificationParameters>
    kIdentificationParameterNames = [] {
      std::array<std::string_view, kNumIdentificationParameters> names{};
      for (int i = 0; i < kNumIdentificationParameters; ++i) {
        names[static_cast<std::size_t>(i)] =
            i < kNumModelParameters
                ? kModelParameterNames[static_cast<std::size_t>(i)]
                : kCoulombParameterNames[static_cast<std::size_t>(i - kNumModelParameters)];
      }
      return names;
    }();

/// Units of each parameter, in index order (for reports): the table's, then kCoulombUnit.
inline constexpr std::array<std::string_view, kNumIdentificationParameters>
    kIdentificationParameterUnits = [] {
      std::array<std::string_view, kNumIdentificationParameters> units{};
      for (int i = 0; i < kNumIdentificationParameters; ++i) {
        units[static_cast<std::size_t>(i)] =
            i < kNumModelParameters ? kModelParameters[static_cast<std::size_t>(i)].info.unit
                                    : kCoulombUnit;
      }
      return units;
    }();

template <typename T>
struct IdentifiedParameters {
  ModelParameters<T> model;
  std::array<T, 4> coulomb = {T(0), T(0), T(0), T(0)};  ///< F_c on [θ̇_l, θ̇_r, θ̇1, θ̇2] [N·m]

  template <typename U>
  IdentifiedParameters<U> Cast() const {
    IdentifiedParameters<U> p;
    p.model = model.template Cast<U>();
    for (int i = 0; i < 4; ++i) p.coulomb[i] = U(coulomb[i]);
    return p;
  }
};

/// Mutable access by index in kIdentificationParameterNames.
template <typename T>
T& IdentificationParameterByIndex(IdentifiedParameters<T>& p, int index) {
  if (index < kNumModelParameters) return ParameterByIndex(p.model, index);
  return p.coulomb[static_cast<std::size_t>(index - kNumModelParameters)];
}

template <typename T>
T IdentificationParameterValue(const IdentifiedParameters<T>& p, int index) {
  return IdentificationParameterByIndex(const_cast<IdentifiedParameters<T>&>(p), index);
}

/// `fixed` with the free parameters taken from scaled coordinates: p[free_i] = x_i · scale_i
/// (free: indices in kIdentificationParameterNames). T = double or ceres::Jet.
template <typename T>
IdentifiedParameters<T> WithFreeParameters(const IdentifiedParameters<double>& fixed,
                                           const std::vector<int>& free,
                                           const std::vector<double>& scale, const T* x) {
  IdentifiedParameters<T> p = fixed.template Cast<T>();
  for (std::size_t i = 0; i < free.size(); ++i) {
    IdentificationParameterByIndex(p, free[i]) = x[i] * T(scale[i]);
  }
  return p;
}

/// Index of a name in kIdentificationParameterNames, or -1.
int IdentificationParameterIndex(std::string_view name);

/// Parses a --params list: comma-separated names of kIdentificationParameterNames and groups
///   masses = m0,m1,m2   inertias = J0,J1,J2   viscous = viscous_l,…,viscous_2
///   coulomb = coulomb_l,…,coulomb_2   geometry = l2,r,b,d
///   default = masses,inertias,viscous   all = every parameter except g
/// Returns the indices in index order, without duplicates. Throws InputError for an unknown
/// name (with a "did you mean" suggestion), for g (known, never identified), or an empty list.
std::vector<int> ParseIdentificationParameterList(const std::string& list);

/// True for the geometric parameters r, b, d whose main evidence is the kinematics q̇ = S(q) v
/// (the identifier then adds the kinematic residuals): the table's `kinematic` rows.
inline bool IsKinematicParameter(int index) {
  return index < kNumModelParameters &&
         kModelParameters[static_cast<std::size_t>(index)].info.kinematic;
}

/// True for parameters that must stay > 0 (masses, l2, inertias, r, b, d: the table's range);
/// viscous and Coulomb coefficients must be ≥ 0 and l1 ≥ 0.
inline bool IsStrictlyPositiveParameter(int index) {
  return index < kNumModelParameters &&
         kModelParameters[static_cast<std::size_t>(index)].info.range == ParameterRange::kPositive;
}

}  // namespace adrc
