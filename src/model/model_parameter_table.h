#pragma once
// The one table of the robot's model parameters (see model_parameters.h and docs/model.md).
//
// One row per scalar parameter, in the order of ModelParameters' members and of the index that
// ParameterByIndex uses:
//
//   index  name        JSON key   unit         range  group
//    0 1 2 m0 m1 m2    (same)     kg           > 0    masses
//    3     l1          l1         m            >= 0   (none: enters only a constant potential)
//    4     l2          l2         m            > 0    geometry
//    5 6 7 J0 J1 J2    (same)     kg m^2       > 0    inertias
//    8 9 10 r b d      (same)     m            > 0    geometry (the kinematics q̇ = S(q) v)
//   11     g           g          m/s^2        >= 0   (none: known, never perturbed/identified)
//   12…15  viscous_l, viscous_r,  N m s/rad    >= 0   viscous
//          viscous_1, viscous_2   (JSON key "viscous": one number or 4, components 0…3)
//
// The table is generic over the struct P it addresses (ModelParameters<double>,
// ModelParameters<ceres::Jet>, the runtime's adrc_runtime::ModelParams: the same member names),
// so every reader, writer, converter and validator iterates it instead of naming the fields.
// Units are written in ASCII ("kg m^2"); a writer that wants "kg·m²" or "kg*m^2" respells them.

#include <array>
#include <cstddef>
#include <string_view>
#include <type_traits>
#include <utility>

namespace adrc {

/// The allowed range of a parameter (a finite number in either case).
enum class ParameterRange {
  kPositive,     ///< > 0
  kNonNegative,  ///< >= 0
};

/// "> 0", ">= 0".
constexpr std::string_view ParameterRangeText(ParameterRange range) {
  return range == ParameterRange::kPositive ? "> 0" : ">= 0";
}

/// The named groups of parameters that command lines and perturbation specs accept.
enum class ParameterGroup {
  kNone,      ///< l1 (a constant potential only) and g (known)
  kMass,      ///< "masses": m0, m1, m2
  kInertia,   ///< "inertias": J0, J1, J2
  kGeometry,  ///< "geometry": l2, r, b, d
  kViscous,   ///< "viscous": viscous_l, viscous_r, viscous_1, viscous_2
};

/// "masses", "inertias", "geometry", "viscous"; "" for kNone.
constexpr std::string_view ParameterGroupName(ParameterGroup group) {
  switch (group) {
    case ParameterGroup::kMass:
      return "masses";
    case ParameterGroup::kInertia:
      return "inertias";
    case ParameterGroup::kGeometry:
      return "geometry";
    case ParameterGroup::kViscous:
      return "viscous";
    case ParameterGroup::kNone:
      break;
  }
  return "";
}

/// What is known about one scalar parameter, independent of the struct that holds it.
struct ModelParameterInfo {
  std::string_view name;         ///< "m0", "viscous_l": the name on command lines and in specs
  std::string_view key;          ///< JSON key and struct member: "m0", "viscous"
  int component = -1;            ///< -1: a scalar member; 0…3: element of the array member
  std::string_view unit;         ///< ASCII SI unit: "kg", "kg m^2", "N m s/rad"
  std::string_view description;  ///< of the member `key` ("platform mass"), for exports
  ParameterRange range = ParameterRange::kPositive;
  ParameterGroup group = ParameterGroup::kNone;
  /// A property of the robot that may be uncertain: perturbed by robustness studies and
  /// estimated by identification (every parameter except the gravity g).
  bool uncertain = true;
  /// Appears in the kinematics q̇ = S(q) v (r, b, d), so wheel-odometry residuals inform it.
  bool kinematic = false;

  /// True for the row that stands for the whole JSON key / member: a scalar, or component 0.
  constexpr bool FirstOfKey() const { return component <= 0; }
  /// True for a component of the array member `key` ("viscous").
  constexpr bool IsComponent() const { return component >= 0; }
};

/// A row of the table for the struct P: the info and where the value lives in P.
template <typename P>
struct ModelParameterField {
  using Scalar = std::remove_cvref_t<decltype(std::declval<P&>().m0)>;
  using Array = std::remove_cvref_t<decltype(std::declval<P&>().viscous)>;

  ModelParameterInfo info;
  Scalar P::*scalar = nullptr;  ///< the member, for a scalar parameter
  Array P::*array = nullptr;    ///< the array member, for a component (info.component)

  constexpr Scalar& Of(P& p) const {
    return scalar != nullptr ? p.*scalar : (p.*array)[static_cast<std::size_t>(info.component)];
  }
  constexpr const Scalar& Of(const P& p) const { return Of(const_cast<P&>(p)); }
};

inline constexpr int kNumModelParameters = 16;

namespace model_parameter_table_detail {

template <typename P>
constexpr std::array<ModelParameterField<P>, kNumModelParameters> MakeTable() {
  using F = ModelParameterField<P>;
  using G = ParameterGroup;
  constexpr ParameterRange kPos = ParameterRange::kPositive;
  constexpr ParameterRange kNonNeg = ParameterRange::kNonNegative;
  constexpr bool kUncertain = true;  // ModelParameterInfo::uncertain
  constexpr bool kKnown = false;
  constexpr bool kKinematic = true;  // ModelParameterInfo::kinematic
  auto scalar = [](typename F::Scalar P::*member, std::string_view name, std::string_view unit,
                   ParameterRange range, ParameterGroup group, std::string_view description,
                   bool uncertain = true, bool kinematic = false) {
    return F{{name, name, -1, unit, description, range, group, uncertain, kinematic}, member};
  };
  auto viscous = [=](std::string_view name, int component) {
    return F{{name, "viscous", component, "N m s/rad",
              "viscous friction on [wheel_l, wheel_r, joint_1, joint_2]", kNonNeg, G::kViscous},
             nullptr,
             &P::viscous};
  };
  // clang-format off
  return {{
      scalar(&P::m0, "m0", "kg",     kPos,    G::kMass,     "platform mass"),
      scalar(&P::m1, "m1", "kg",     kPos,    G::kMass,     "link-1 (turret) mass"),
      scalar(&P::m2, "m2", "kg",     kPos,    G::kMass,     "link-2 mass"),
      scalar(&P::l1, "l1", "m",      kNonNeg, G::kNone,     "link-1 height"),
      scalar(&P::l2, "l2", "m",      kPos,    G::kGeometry, "link-2 length"),
      scalar(&P::J0, "J0", "kg m^2", kPos,    G::kInertia,  "platform yaw inertia"),
      scalar(&P::J1, "J1", "kg m^2", kPos,    G::kInertia,  "link-1 inertia"),
      scalar(&P::J2, "J2", "kg m^2", kPos,    G::kInertia,  "link-2 inertia about its centre"),
      scalar(&P::r,  "r",  "m",      kPos,    G::kGeometry, "wheel radius",
             kUncertain, kKinematic),
      scalar(&P::b,  "b",  "m",      kPos,    G::kGeometry, "half-track",
             kUncertain, kKinematic),
      scalar(&P::d,  "d",  "m",      kPos,    G::kGeometry, "rear-axle midpoint behind C",
             kUncertain, kKinematic),
      scalar(&P::g,  "g",  "m/s^2",  kNonNeg, G::kNone,     "gravity", kKnown),
      viscous("viscous_l", 0),
      viscous("viscous_r", 1),
      viscous("viscous_1", 2),
      viscous("viscous_2", 3),
  }};
  // clang-format on
}

}  // namespace model_parameter_table_detail

/// The table for the struct P (ModelParameters<T> or adrc_runtime::ModelParams).
template <typename P>
inline constexpr std::array<ModelParameterField<P>, kNumModelParameters> kModelParameterTable =
    model_parameter_table_detail::MakeTable<P>();

/// Copies every parameter of `from` into `to`, converting the scalar (To's Scalar from From's).
template <typename From, typename To>
constexpr void CopyModelParameters(const From& from, To* to) {
  using ToScalar = typename ModelParameterField<To>::Scalar;
  for (int i = 0; i < kNumModelParameters; ++i) {
    const auto k = static_cast<std::size_t>(i);
    kModelParameterTable<To>[k].Of(*to) = ToScalar(kModelParameterTable<From>[k].Of(from));
  }
}

}  // namespace adrc
