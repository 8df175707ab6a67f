// The model-parameter table: every member of ModelParameters (and of the runtime's
// ModelParams) is one row, Cast<Jet> keeps every value, the ranges are the validation's, and
// the groups, flags and JSON keys are those the header documents.
#include "src/model/model_parameter_table.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "adrc_runtime/gains.h"
#include "src/control/runtime_controller_adapter.h"
#include "src/model/model_parameters.h"

namespace adrc {
namespace {

// A parameter set with value 1 + i at index i (each distinct), set through the table.
ModelParams Distinct() {
  ModelParams p;
  for (int i = 0; i < kNumModelParameters; ++i) ParameterByIndex(p, i) = 1.0 + i;
  return p;
}

// The members of p written out, in declaration order (the one place outside the table that
// lists them, so that the table is checked against the struct).
template <typename P>
std::vector<double> MembersInOrder(const P& p) {
  return {p.m0, p.m1, p.m2, p.l1, p.l2,         p.J0,         p.J1,         p.J2,
          p.r,  p.b,  p.d,  p.g,  p.viscous[0], p.viscous[1], p.viscous[2], p.viscous[3]};
}

std::vector<double> OneToSixteen() {
  std::vector<double> v;
  for (int i = 0; i < kNumModelParameters; ++i) v.push_back(1.0 + i);
  return v;
}

TEST(ModelParameterTable, EveryMemberIsExactlyOneRow) {
  // No member outside the table (the struct holds nothing else) …
  static_assert(sizeof(ModelParams) == kNumModelParameters * sizeof(double));
  static_assert(sizeof(adrc_runtime::ModelParams) == kNumModelParameters * sizeof(double));
  // … and each row addresses its own member: distinct values written through the table come
  // back, each in its place, when the struct is read member by member.
  EXPECT_EQ(MembersInOrder(Distinct()), OneToSixteen());
  std::set<std::string_view> names(kModelParameterNames.begin(), kModelParameterNames.end());
  EXPECT_EQ(names.size(), static_cast<std::size_t>(kNumModelParameters));
  for (int i = 0; i < kNumModelParameters; ++i) {
    EXPECT_EQ(ParameterIndex(kModelParameterNames[static_cast<std::size_t>(i)]), i);
  }
  EXPECT_EQ(ParameterIndex("m3"), -1);
}

TEST(ModelParameterTable, RuntimeModelIsFilledFromTheTable) {
  EXPECT_EQ(MembersInOrder(ToRuntimeModel(Distinct())), OneToSixteen());
}

TEST(ModelParameterTable, CastToJetAndBackKeepsEveryValueAndDerivative) {
  using Jet = ceres::Jet<double, 2>;
  const ModelParams p = Distinct();
  ModelParameters<Jet> j = p.Cast<Jet>();
  for (int i = 0; i < kNumModelParameters; ++i) {
    EXPECT_EQ(ParameterByIndex(j, i).a, 1.0 + i);
    EXPECT_EQ(ParameterByIndex(j, i).v.norm(), 0.0);
  }
  ParameterByIndex(j, 14).v[1] = 3.0;  // viscous_1
  const ModelParameters<Jet> copy = j.Cast<Jet>();
  EXPECT_EQ(copy.viscous[2].v[1], 3.0);
  ModelParams back;
  for (int i = 0; i < kNumModelParameters; ++i)
    ParameterByIndex(back, i) = ParameterByIndex(j, i).a;
  EXPECT_EQ(MembersInOrder(back), OneToSixteen());
}

TEST(ModelParameterTable, RangesAreTheValidationRules) {
  EXPECT_EQ(ValidateModelParameters(ModelParams{}), "");
  for (const auto& field : kModelParameters) {
    const ModelParameterInfo& info = field.info;
    const std::string name(info.name);
    const bool positive = info.range == ParameterRange::kPositive;
    const std::string rule = positive ? "> 0" : ">= 0";
    ModelParams p;
    field.Of(p) = 0.0;
    EXPECT_EQ(ValidateModelParameters(p),
              positive ? name + " = 0: must be a finite number > 0" : "")
        << name;
    field.Of(p) = -1.5;
    EXPECT_EQ(ValidateModelParameters(p), name + " = -1.5: must be a finite number " + rule);
    field.Of(p) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(ValidateModelParameters(p), name + " = nan: must be a finite number " + rule);
  }
}

TEST(ModelParameterTable, ValidationNamesAPositiveParameterBeforeANonNegativeOne) {
  ModelParams p;
  p.l1 = -1.0;  // >= 0, earlier in the table
  p.J2 = -2.0;  // > 0
  EXPECT_EQ(ValidateModelParameters(p), "J2 = -2: must be a finite number > 0");
}

TEST(ModelParameterTable, GroupsAndFlagsAreTheDocumentedOnes) {
  using V = std::vector<std::string>;
  EXPECT_EQ(ParameterGroupMembers(ParameterGroup::kMass), (V{"m0", "m1", "m2"}));
  EXPECT_EQ(ParameterGroupMembers(ParameterGroup::kInertia), (V{"J0", "J1", "J2"}));
  EXPECT_EQ(ParameterGroupMembers(ParameterGroup::kGeometry), (V{"l2", "r", "b", "d"}));
  EXPECT_EQ(ParameterGroupMembers(ParameterGroup::kViscous),
            (V{"viscous_l", "viscous_r", "viscous_1", "viscous_2"}));
  EXPECT_EQ(ParameterGroupMembers(ParameterGroup::kNone), (V{"l1", "g"}));
  EXPECT_EQ(ParameterGroupName(ParameterGroup::kMass), "masses");
  EXPECT_EQ(ParameterGroupName(ParameterGroup::kInertia), "inertias");
  EXPECT_EQ(ParameterGroupName(ParameterGroup::kGeometry), "geometry");
  EXPECT_EQ(ParameterGroupName(ParameterGroup::kViscous), "viscous");
  EXPECT_EQ(ParameterGroupName(ParameterGroup::kNone), "");
  V certain, kinematic, non_negative;
  for (const auto& field : kModelParameters) {
    const ModelParameterInfo& info = field.info;
    if (!info.uncertain) certain.emplace_back(info.name);
    if (info.kinematic) kinematic.emplace_back(info.name);
    if (info.range == ParameterRange::kNonNegative) non_negative.emplace_back(info.name);
  }
  EXPECT_EQ(certain, (V{"g"}));
  EXPECT_EQ(kinematic, (V{"r", "b", "d"}));
  EXPECT_EQ(non_negative, (V{"l1", "g", "viscous_l", "viscous_r", "viscous_1", "viscous_2"}));
}

TEST(ModelParameterTable, JsonKeysAreTheMembersWithViscousAsOneArray) {
  std::vector<std::string> keys;
  for (const auto& field : kModelParameters) {
    const ModelParameterInfo& info = field.info;
    if (info.FirstOfKey()) keys.emplace_back(info.key);
    if (info.IsComponent()) {
      EXPECT_EQ(info.key, "viscous");
      EXPECT_EQ(info.name, std::string("viscous_") + "lr12"[info.component]);
    } else {
      EXPECT_EQ(info.key, info.name);
    }
  }
  EXPECT_EQ(keys, (std::vector<std::string>{"m0", "m1", "m2", "l1", "l2", "J0", "J1", "J2", "r",
                                            "b", "d", "g", "viscous"}));
}

TEST(ModelParameterTable, UnitsAreSiInAscii) {
  std::vector<std::string> units;
  for (const auto& field : kModelParameters) units.emplace_back(field.info.unit);
  EXPECT_EQ(units, (std::vector<std::string>{"kg", "kg", "kg", "m", "m", "kg m^2", "kg m^2",
                                             "kg m^2", "m", "m", "m", "m/s^2", "N m s/rad",
                                             "N m s/rad", "N m s/rad", "N m s/rad"}));
}

TEST(ModelParameterTable, MessagesPrintTheValueInItsShortestForm) {
  ModelParams p;
  p.m2 = -0.35;       // 6 significant digits would do here, 17 would not
  p.J0 = 1.23456789;  // but not here
  EXPECT_EQ(ValidateModelParameters(p).rfind("m2 = -0.35:", 0), 0u) << ValidateModelParameters(p);
  p.m2 = 4;
  p.J0 = -1.23456789;
  EXPECT_EQ(ValidateModelParameters(p).rfind("J0 = -1.23456789:", 0), 0u)
      << ValidateModelParameters(p);
}

}  // namespace
}  // namespace adrc
