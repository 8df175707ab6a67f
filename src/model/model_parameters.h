#pragma once
// Physical parameters of the wheeled mobile manipulator (see docs/model.md).
//
// Units: SI throughout (kg, m, kg·m², N·m·s/rad). The values marked "paper" are those of the
// paper's Section 3; `r`, `b`, `d` are not given there and are this project's choice.
//
// Templated on the scalar type so that the same model runs on `double` (simulation) and on
// `ceres::Jet` (identification).

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "src/model/model_parameter_table.h"

namespace adrc {

template <typename T>
struct ModelParameters {
  T m0 = T(22.0);  ///< platform mass at C [kg] (paper)
  T m1 = T(8.0);   ///< link-1 (turret) mass on the vertical axis through C [kg] (paper)
  T m2 = T(4.0);   ///< link-2 mass, centre at l2/2 [kg] (paper)
  T l1 = T(0.5);   ///< link-1 height [m] (paper; enters only a constant potential)
  T l2 = T(0.35);  ///< link-2 length, pivot to end effector [m] (paper)
  T J0 = T(1.15);  ///< platform yaw inertia about the vertical through C [kg·m²] (paper)
  T J1 = T(0.04);  ///< link-1 inertia about its vertical axis [kg·m²] (paper)
  T J2 = T(0.03);  ///< link-2 inertia about any axis through its centre ⟂ to it [kg·m²] (paper)
  T r = T(0.1);    ///< wheel radius [m] (not in the paper: our choice)
  T b = T(0.25);   ///< half-track, wheel to symmetry axis [m] (not in the paper: our choice)
  T d = T(0.1);    ///< rear-axle midpoint lies d behind C [m] (not in the paper: our choice)
  T g = T(9.81);   ///< gravity [m/s²]
  /// Viscous friction on each component of v = [θ̇_l, θ̇_r, θ̇1, θ̇2] [N·m·s/rad].
  std::array<T, 4> viscous = {T(0), T(0), T(0), T(0)};

  template <typename U>
  ModelParameters<U> Cast() const {
    ModelParameters<U> p;
    CopyModelParameters(*this, &p);
    return p;
  }
};

using ModelParams = ModelParameters<double>;

/// The parameter table (model_parameter_table.h) of ModelParams: names, units, ranges, groups.
inline constexpr const auto& kModelParameters = kModelParameterTable<ModelParams>;

/// Names of the scalar parameters in the order `ParameterByIndex` uses, as they appear in
/// scenario files ("viscous" is addressed per component as viscous_l, viscous_r, viscous_1,
/// viscous_2).
inline constexpr std::array<std::string_view, kNumModelParameters> kModelParameterNames = [] {
  std::array<std::string_view, kNumModelParameters> names{};
  for (std::size_t i = 0; i < names.size(); ++i) names[i] = kModelParameters[i].info.name;
  return names;
}();

/// Mutable access to a parameter by its index in kModelParameterNames.
template <typename T>
T& ParameterByIndex(ModelParameters<T>& p, int index) {
  return kModelParameterTable<ModelParameters<T>>[static_cast<std::size_t>(index)].Of(p);
}

/// Index of a parameter name in kModelParameterNames, or -1.
constexpr int ParameterIndex(std::string_view name) {
  for (std::size_t i = 0; i < kModelParameterNames.size(); ++i) {
    if (kModelParameterNames[i] == name) return static_cast<int>(i);
  }
  return -1;
}

/// The names of the parameters in `group`, in index order ({"m0", "m1", "m2"} for kMass).
std::vector<std::string> ParameterGroupMembers(ParameterGroup group);

/// Returns an empty string when the parameters are physically valid (each in its table range),
/// otherwise a message that names the first bad field, its value and what is allowed; the
/// parameters that must be > 0 are checked before those that must be >= 0.
std::string ValidateModelParameters(const ModelParams& p);

}  // namespace adrc
