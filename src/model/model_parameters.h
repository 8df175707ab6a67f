#pragma once
// Physical parameters of the wheeled mobile manipulator (see docs/model.md).
//
// Units: SI throughout (kg, m, kg·m², N·m·s/rad). The values marked "paper" are those of the
// paper's Section 3; `r`, `b`, `d` are not given there and are this project's choice.
//
// Templated on the scalar type so that the same model runs on `double` (simulation) and on
// `ceres::Jet` (identification).

#include <array>
#include <string>
#include <string_view>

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
    p.m0 = U(m0);
    p.m1 = U(m1);
    p.m2 = U(m2);
    p.l1 = U(l1);
    p.l2 = U(l2);
    p.J0 = U(J0);
    p.J1 = U(J1);
    p.J2 = U(J2);
    p.r = U(r);
    p.b = U(b);
    p.d = U(d);
    p.g = U(g);
    for (int i = 0; i < 4; ++i) p.viscous[i] = U(viscous[i]);
    return p;
  }
};

using ModelParams = ModelParameters<double>;

/// Names of the scalar parameters in the order `ParameterByIndex` uses, as they appear in
/// scenario files ("viscous" is addressed per component as viscous_l, viscous_r, viscous_1,
/// viscous_2).
inline constexpr std::array<std::string_view, 16> kModelParameterNames = {
    "m0", "m1", "m2", "l1", "l2",        "J0",        "J1",        "J2",
    "r",  "b",  "d",  "g",  "viscous_l", "viscous_r", "viscous_1", "viscous_2"};

/// Mutable access to a parameter by its index in kModelParameterNames.
template <typename T>
T& ParameterByIndex(ModelParameters<T>& p, int index) {
  switch (index) {
    case 0:
      return p.m0;
    case 1:
      return p.m1;
    case 2:
      return p.m2;
    case 3:
      return p.l1;
    case 4:
      return p.l2;
    case 5:
      return p.J0;
    case 6:
      return p.J1;
    case 7:
      return p.J2;
    case 8:
      return p.r;
    case 9:
      return p.b;
    case 10:
      return p.d;
    case 11:
      return p.g;
    default:
      return p.viscous[static_cast<std::size_t>(index - 12)];
  }
}

/// Index of a parameter name in kModelParameterNames, or -1.
inline int ParameterIndex(std::string_view name) {
  for (std::size_t i = 0; i < kModelParameterNames.size(); ++i) {
    if (kModelParameterNames[i] == name) return static_cast<int>(i);
  }
  return -1;
}

/// Returns an empty string when the parameters are physically valid, otherwise a message that
/// names the first bad field, its value and what is allowed.
std::string ValidateModelParameters(const ModelParams& p);

}  // namespace adrc
