// The identification parameters: the model table's 16 rows followed by the four Coulomb
// coefficients, with the table's units and flags, and the --params groups as documented in
// identification_parameters.h (members, order of the "allowed" list).
#include "optim/identification/identification_parameters.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "src/common/input_error.h"

namespace adrc {
namespace {

std::vector<int> Range(int from, int to) {
  std::vector<int> out;
  for (int i = from; i < to; ++i) out.push_back(i);
  return out;
}

TEST(IdentificationParameters, AreTheModelTableThenCoulomb) {
  ASSERT_EQ(kNumIdentificationParameters, 20);
  for (int i = 0; i < kNumModelParameters; ++i) {
    const auto k = static_cast<std::size_t>(i);
    EXPECT_EQ(kIdentificationParameterNames[k], kModelParameterNames[k]);
    EXPECT_EQ(kIdentificationParameterUnits[k], kModelParameters[k].info.unit);
  }
  EXPECT_EQ(kIdentificationParameterNames[16], "coulomb_l");
  EXPECT_EQ(kIdentificationParameterNames[19], "coulomb_2");
  EXPECT_EQ(kIdentificationParameterUnits[19], "N m");
  EXPECT_EQ(kGravityIndex, 11);
  IdentifiedParameters<double> p;
  for (int i = 0; i < kNumIdentificationParameters; ++i) IdentificationParameterByIndex(p, i) = i;
  EXPECT_EQ(p.model.g, 11.0);
  EXPECT_EQ(p.model.viscous[3], 15.0);
  EXPECT_EQ(p.coulomb[0], 16.0);
  EXPECT_EQ(p.coulomb[3], 19.0);
}

TEST(IdentificationParameters, FlagsComeFromTheTable) {
  std::vector<int> kinematic, positive;
  for (int i = 0; i < kNumIdentificationParameters; ++i) {
    if (IsKinematicParameter(i)) kinematic.push_back(i);
    if (IsStrictlyPositiveParameter(i)) positive.push_back(i);
  }
  EXPECT_EQ(kinematic, (std::vector<int>{8, 9, 10}));                      // r b d
  EXPECT_EQ(positive, (std::vector<int>{0, 1, 2, 4, 5, 6, 7, 8, 9, 10}));  // not l1, g, friction
}

TEST(IdentificationParameters, GroupsExpandAsDocumented) {
  EXPECT_EQ(ParseIdentificationParameterList("masses"), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(ParseIdentificationParameterList("inertias"), (std::vector<int>{5, 6, 7}));
  EXPECT_EQ(ParseIdentificationParameterList("viscous"), Range(12, 16));
  EXPECT_EQ(ParseIdentificationParameterList("coulomb"), Range(16, 20));
  EXPECT_EQ(ParseIdentificationParameterList("geometry"), (std::vector<int>{4, 8, 9, 10}));
  EXPECT_EQ(ParseIdentificationParameterList("default"),
            (std::vector<int>{0, 1, 2, 5, 6, 7, 12, 13, 14, 15}));
  std::vector<int> all = Range(0, 20);
  all.erase(all.begin() + kGravityIndex);
  EXPECT_EQ(ParseIdentificationParameterList("all"), all);
}

TEST(IdentificationParameters, UnknownNameListsEveryNameThenTheGroups) {
  std::string message;
  try {
    ParseIdentificationParameterList("m3");
  } catch (const InputError& e) {
    message = e.what();
  }
  EXPECT_EQ(message,
            "--params: unknown parameter \"m3\" (did you mean \"m0\"?); allowed: m0 m1 m2 l1 l2 "
            "J0 J1 J2 r b d viscous_l viscous_r viscous_1 viscous_2 coulomb_l coulomb_r "
            "coulomb_1 coulomb_2 masses inertias viscous coulomb geometry default all");
}

}  // namespace
}  // namespace adrc
