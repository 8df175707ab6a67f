// The gain-field table (src/control/gain_field_table.h over adrc_runtime/gain_fields.h): its
// paths, its range texts, and that the workbench's ValidateControllerConfig and the runtime's
// Configure refuse exactly the values outside each row's range, on every channel.
#include "src/control/gain_field_table.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "adrc_runtime/controller.h"
#include "src/control/runtime_controller_adapter.h"

namespace adrc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(GainFieldTableTest, PathsAndLayouts) {
  std::vector<std::string> paths;
  for (const GainField& f : kGainFields) paths.push_back(FieldPath(f));
  ASSERT_EQ(paths.size(), 26u);
  EXPECT_EQ(paths[0], "sample_time");
  EXPECT_EQ(paths[1], "linearization.dls_threshold");
  EXPECT_EQ(paths[3], "linearization.torque_limit");
  EXPECT_EQ(paths[6], "adrc.eso.gamma3");
  EXPECT_EQ(paths[13], "adrc.feedback.theta2");
  EXPECT_EQ(paths[20], "adrc.fuzzy.output_shape");
  EXPECT_EQ(paths[23], "ladrc.b0");
  EXPECT_EQ(paths[25], "ctc_pd.kd");
  EXPECT_EQ(kGainFields[0].layout(), GainLayout::kGlobal);
  EXPECT_EQ(kGainFields[3].layout(), GainLayout::kPerActuator);
  EXPECT_EQ(kGainFields[6].layout(), GainLayout::kPerChannel);
}

TEST(GainFieldTableTest, RangeTexts) {
  EXPECT_EQ(GainRangeText(adrc_runtime::kPositiveGain), "> 0");
  EXPECT_EQ(GainRangeText(adrc_runtime::kNonNegativeGain), ">= 0");
  EXPECT_EQ(GainRangeText(adrc_runtime::kOpenUnitGain), "in (0, 1)");
  EXPECT_TRUE(adrc_runtime::kPositiveOrInfinityGain.Contains(kInf));
  EXPECT_FALSE(adrc_runtime::kPositiveGain.Contains(kInf));
  EXPECT_FALSE(adrc_runtime::kPositiveOrInfinityGain.Contains(kNaN));
  EXPECT_FALSE(adrc_runtime::kPositiveOrInfinityGain.Contains(-kInf));
}

TEST(GainFieldTableTest, ValuesThroughTheTableAreTheMembers) {
  ControllerConfig c;
  c.adrc.eso[2].gamma3 = 123.0;
  c.ctc_pd[1].kd = 7.0;
  c.linearization.torque_limit[3] = 9.0;
  EXPECT_EQ(FieldOf(kGainFields[6], c, 2), 123.0);
  EXPECT_EQ(FieldOf(kGainFields[25], c, 1), 7.0);
  EXPECT_EQ(FieldOf(kGainFields[3], c, 3), 9.0);
  const adrc_runtime::Gains g = ToRuntimeGains(c);
  EXPECT_EQ(g.eso[2].gamma3, 123.0);
  EXPECT_EQ(g.ctc_pd[1].kd, 7.0);
  EXPECT_EQ(g.linearization.torque_limit[3], 9.0);
}

// For every row and index: a value just outside the range (and NaN, and +inf where it is not
// allowed) is refused by both validators, the workbench naming the field.
TEST(GainFieldTableTest, BothValidatorsRefuseExactlyTheValuesOutsideEachRange) {
  for (const GainField& f : kGainFields) {
    const GainRange& r = f.range;
    std::vector<double> bad = {kNaN, -kInf};
    if (!r.infinity_allowed) bad.push_back(kInf);
    bad.push_back(r.lo_closed ? r.lo - 0.5 : r.lo);
    if (r.hi != kInf) bad.push_back(r.hi_closed ? r.hi + 0.5 : r.hi);
    for (int i = 0; i < f.size(); ++i) {
      const auto k = static_cast<std::size_t>(i);
      for (const double value : bad) {
        ControllerConfig c;
        FieldOf(f, c, k) = value;
        const std::string err = ValidateControllerConfig(c);
        EXPECT_NE(err, "") << FieldPath(f) << "[" << i << "] = " << value;
        EXPECT_NE(err.find(std::string(f.name)), std::string::npos) << err;
        adrc_runtime::Controller runtime;
        EXPECT_NE(runtime.Configure(ToRuntimeGains(c), adrc_runtime::ModelParams{}),
                  adrc_runtime::Status::kOk)
            << FieldPath(f) << "[" << i << "] = " << value;
      }
    }
  }
}

}  // namespace
}  // namespace adrc
