// The search space: the unit cube maps to the bounds (linear and log scale) and back, values
// outside the bounds are clipped, a point writes its gains into the channels it names, and a
// bad space file is refused with the JSON path of the entry at fault (also behind an entry
// that "channels" expands into several dimensions).
#include "optim/tuner/search_space.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/io/inputs/search_space_json.h"
#include "tests/optim/search_space_test_util.h"

namespace adrc {
namespace {

SearchSpace SpaceFromText(const std::string& text) {
  return SearchSpaceFromJson(nlohmann::json::parse(text), "space.json");
}

std::string SpaceError(const std::string& text) {
  try {
    SpaceFromText(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SearchSpace, RejectsBadSpaceFilesNamingTheField) {
  const std::string head = R"({"schema": "adrc.space/1", "controller": "adrc", "dimensions": [)";
  EXPECT_NE(SpaceError(head + R"({"parameter": "adrc.eso.gama1", "lower": 1, "upper": 2}]})")
                .find("did you mean \"adrc.eso.gamma1\""),
            std::string::npos);
  EXPECT_NE(SpaceError(head + R"({"parameter": "adrc.eso.gamma1", "lower": 5, "upper": 2}]})")
                .find("dimensions[0].lower = 5: must be < upper = 2"),
            std::string::npos);
  EXPECT_NE(
      SpaceError(head + R"({"parameter": "adrc.eso.gamma1", "lower": 1, "upper": 2, "start": 3}]})")
          .find("dimensions[0].start = 3: outside the bounds [1, 2]"),
      std::string::npos);
  EXPECT_NE(SpaceError(head + R"({"parameter": "adrc.fuzzy.ke", "lower": 1, "upper": 2}]})")
                .find("not a parameter of adrc"),
            std::string::npos);
  EXPECT_NE(SpaceError(head +
                       R"({"parameter": "adrc.eso.gamma1", "lower": 0, "upper": 2, "log": true}]})")
                .find("must be > 0 for a log-scale dimension"),
            std::string::npos);
  EXPECT_NE(SpaceError(R"({"schema": "adrc.space/2", "controller": "adrc", "dimensions": []})")
                .find("unsupported schema"),
            std::string::npos);
}

TEST(SearchSpace, MapsTheUnitCubeToTheBoundsAndBack) {
  const SearchSpace space = SpaceFromText(
      R"({"schema": "adrc.space/1", "controller": "adrc", "dimensions": [
          {"parameter": "adrc.eso.gamma1", "lower": 10, "upper": 1000, "log": true},
          {"parameter": "adrc.feedback.b1", "lower": 0, "upper": 50, "channels": "each"}]})");
  ASSERT_EQ(space.size(), 5);
  EXPECT_DOUBLE_EQ(space.ToValue(0, 0.5), 100.0);
  EXPECT_DOUBLE_EQ(space.ToValue(1, 0.2), 10.0);
  EXPECT_NEAR(space.ToUnit(0, 100.0), 0.5, 1e-15);
  const ControllerConfig c = space.Apply(ControllerConfig{}, {0.5, 0.1, 0.2, 0.3, 0.4});
  for (int ch = 0; ch < 4; ++ch) EXPECT_DOUBLE_EQ(c.adrc.eso[ch].gamma1, 100.0);
  EXPECT_DOUBLE_EQ(c.adrc.feedback[2].b1, 15.0);
}

TEST(SearchSpace, ShippedDefaultSpacesLoadAndContainTheDefaults) {
  for (std::size_t k = 0; k < kControllerNames.size(); ++k) {
    const auto kind = static_cast<ControllerKind>(k);
    const SearchSpace space = LoadSearchSpaceFile(DefaultSearchSpacePath(kind));
    EXPECT_EQ(space.controller, kind);
    EXPECT_EQ(ValidateSearchSpaceStart(space, ControllerConfig{}), "") << kControllerNames[k];
  }
}

using search_space_test::Dimension;

// ladrc.omega_o on [20, 600] (log), ladrc.b0 on [0.5, 2] (linear).
SearchSpace LadrcSpace() {
  SearchSpace space;
  space.controller = ControllerKind::kLadrc;
  space.dimensions = {Dimension("ladrc.omega_o", 20.0, 600.0, true),
                      Dimension("ladrc.b0", 0.5, 2.0, false)};
  return space;
}

TEST(SearchSpace, UnitCoordinatesRoundTripThroughValues) {
  const SearchSpace space = LadrcSpace();
  ASSERT_EQ(ValidateSearchSpace(space), "");
  for (int d = 0; d < space.size(); ++d) {
    for (double x : {0.0, 0.125, 1.0 / 3.0, 0.5, 0.9, 1.0}) {
      EXPECT_NEAR(space.ToUnit(d, space.ToValue(d, x)), x, 1e-14) << d << " " << x;
    }
    EXPECT_EQ(space.ToValue(d, 0.0), space.dimensions[static_cast<std::size_t>(d)].lower);
    EXPECT_NEAR(space.ToValue(d, 1.0), space.dimensions[static_cast<std::size_t>(d)].upper, 1e-12);
  }
  // Values to the cube and back.
  for (double v : {20.0, 47.5, 300.0, 600.0})
    EXPECT_NEAR(space.ToValue(0, space.ToUnit(0, v)), v, 1e-12 * v);
}

TEST(SearchSpace, LogScaleDimensionsStepByEqualRatios) {
  const SearchSpace space = LadrcSpace();
  // The midpoint of a log dimension is the geometric mean, of a linear one the arithmetic mean.
  EXPECT_NEAR(space.ToValue(0, 0.5), std::sqrt(20.0 * 600.0), 1e-9);
  EXPECT_DOUBLE_EQ(space.ToValue(1, 0.5), 1.25);
  // Equal steps in x multiply the gain by the same factor (30^0.25 for a quarter).
  const double q = std::pow(600.0 / 20.0, 0.25);
  for (double x : {0.0, 0.25, 0.5, 0.75}) {
    EXPECT_NEAR(space.ToValue(0, x + 0.25) / space.ToValue(0, x), q, 1e-12) << x;
  }
}

TEST(SearchSpace, ClipsCoordinatesAndValuesToTheBounds) {
  const SearchSpace space = LadrcSpace();
  EXPECT_EQ(space.ToValue(0, -0.5), 20.0);
  EXPECT_NEAR(space.ToValue(0, 1.7), 600.0, 1e-12);
  EXPECT_EQ(space.ToValue(1, -1.0), 0.5);
  EXPECT_EQ(space.ToValue(1, 2.0), 2.0);
  EXPECT_EQ(space.ToUnit(0, 5.0), 0.0);
  EXPECT_EQ(space.ToUnit(0, 1e6), 1.0);
  EXPECT_EQ(space.ToUnit(1, 0.1), 0.0);
  EXPECT_EQ(space.ToUnit(1, 3.0), 1.0);
  // A start gain outside the bounds is clipped into the start point, and
  // ValidateSearchSpaceStart says so.
  ControllerConfig base;
  for (auto& l : base.ladrc) l.omega_o = 1000.0;
  EXPECT_EQ(space.StartPoint(base)[0], 1.0);
  EXPECT_NE(ValidateSearchSpaceStart(space, base)
                .find("dimensions[0] (ladrc.omega_o): the start "
                      "value from the scenario's gains, 1000, "
                      "is outside the bounds [20, 600]"),
            std::string::npos)
      << ValidateSearchSpaceStart(space, base);
}

TEST(SearchSpace, ApplyWritesSharedAndPerChannelGainsAndTheControllerKind) {
  SearchSpace space = LadrcSpace();
  space.dimensions[1].channel = 2;  // b0 of x_c only
  ControllerConfig base;
  base.kind = ControllerKind::kAdrc;
  const ControllerConfig c = space.Apply(base, {0.5, 1.0});
  EXPECT_EQ(c.kind, ControllerKind::kLadrc);
  for (int ch = 0; ch < 4; ++ch) {
    EXPECT_NEAR(c.ladrc[static_cast<std::size_t>(ch)].omega_o, std::sqrt(20.0 * 600.0), 1e-9);
    if (ch != 2) {
      EXPECT_EQ(c.ladrc[static_cast<std::size_t>(ch)].b0, base.ladrc[0].b0) << ch;
    }
  }
  EXPECT_EQ(c.ladrc[2].b0, 2.0);
  // The start point of the applied configuration gives back the point.
  const std::vector<double> x = space.StartPoint(c);
  EXPECT_NEAR(x[0], 0.5, 1e-14);
  EXPECT_EQ(x[1], 1.0);
}

TEST(SearchSpace, ErrorsNameTheJsonPathOfTheFileEntryBehindExpandedChannels) {
  // Entry 0 expands into four dimensions (one per channel); the bad entry is still entry 1.
  const std::string head = R"({"schema": "adrc.space/1", "controller": "adrc", "dimensions": [
      {"parameter": "adrc.feedback.b1", "lower": 1, "upper": 100, "channels": "each"},)";
  EXPECT_EQ(SpaceError(head + R"({"parameter": "adrc.eso.gamma1", "lower": 5, "upper": 2}]})"),
            "space.json: $.dimensions[1].lower = 5: must be < upper = 2");
  EXPECT_EQ(SpaceError(head + R"({"parameter": "adrc.feedback.b1", "lower": 1, "upper": 2}]})"),
            "space.json: $.dimensions[1].parameter = \"adrc.feedback.b1\": overlaps "
            "dimensions[0] (adrc.feedback.b1[x_a])");
  // The start check of a loaded space names the file's entry too.
  const SearchSpace space =
      SpaceFromText(head + R"({"parameter": "adrc.eso.gamma1", "lower": 1, "upper": 2}]})");
  ASSERT_EQ(space.size(), 5);
  ControllerConfig base;
  for (auto& f : base.adrc.feedback) f.b1 = 10.0;
  EXPECT_EQ(ValidateSearchSpaceStart(space, base).rfind("dimensions[1] (adrc.eso.gamma1)", 0), 0u)
      << ValidateSearchSpaceStart(space, base);
  // A space built in code names its own dimensions.
  SearchSpace built = LadrcSpace();
  built.dimensions[1].lower = 3.0;
  EXPECT_EQ(ValidateSearchSpace(built), "dimensions[1].lower = 3: must be < upper = 2");
}

}  // namespace
}  // namespace adrc
