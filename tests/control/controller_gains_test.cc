// ValidateControllerConfig (src/control/controller_gains.h): the default config is valid; each
// section's first check names the field by its path, its value and what is allowed, in exactly
// the words the scenario and gain-set readers pass on to users; and the first bad field wins in
// field order (sample_time, linearization, then per channel eso, feedback, fuzzy, ladrc,
// ctc_pd, then the rule tables).
#include "src/control/controller_gains.h"

#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "src/common/number_format.h"

namespace adrc {
namespace {

TEST(ControllerGainsTest, TheDefaultConfigOfEveryKindIsValid) {
  for (const ControllerKind kind : {ControllerKind::kFuzzyAdrc, ControllerKind::kAdrc,
                                    ControllerKind::kLadrc, ControllerKind::kCtcPd}) {
    ControllerConfig c;
    c.kind = kind;
    EXPECT_EQ(ValidateControllerConfig(c), "") << ControllerName(kind);
  }
}

TEST(ControllerGainsTest, NoTorqueLimitIsValid) {
  ControllerConfig c;
  c.linearization.torque_limit.fill(std::numeric_limits<double>::infinity());
  EXPECT_EQ(ValidateControllerConfig(c), "");
  c.linearization.torque_limit[1] = 12.5;
  EXPECT_EQ(ValidateControllerConfig(c), "");
}

TEST(ControllerGainsTest, SampleTime) {
  ControllerConfig c;
  c.sample_time = 0.0;
  EXPECT_EQ(ValidateControllerConfig(c), "sample_time = 0: must be > 0 [s]");
  c.sample_time = std::numeric_limits<double>::infinity();
  EXPECT_EQ(ValidateControllerConfig(c), "sample_time = inf: must be > 0 [s]");
}

TEST(ControllerGainsTest, Linearization) {
  ControllerConfig c;
  c.linearization.dls_threshold = -0.5;
  EXPECT_EQ(ValidateControllerConfig(c), "linearization.dls_threshold = -0.5: must be >= 0");
  c = ControllerConfig{};
  c.linearization.dls_max_damping = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(ValidateControllerConfig(c), "linearization.dls_max_damping = nan: must be >= 0");
  c = ControllerConfig{};
  c.linearization.torque_limit[2] = 0.0;
  EXPECT_EQ(ValidateControllerConfig(c),
            "linearization.torque_limit[2] = 0: must be > 0 (or null for no limit)");
}

TEST(ControllerGainsTest, Eso) {
  ControllerConfig c;
  c.adrc.eso[1].gamma2 = 0.0;
  EXPECT_EQ(ValidateControllerConfig(c), "adrc.eso[1].gamma2 = 0: must be > 0");
  c = ControllerConfig{};
  c.adrc.eso[3].eta1 = -1.0;
  EXPECT_EQ(ValidateControllerConfig(c), "adrc.eso[3].eta1 = -1: must be >= 0");
  c = ControllerConfig{};
  c.adrc.eso[0].eta1 = 0.0;
  c.adrc.eso[0].eta2 = 0.0;
  EXPECT_EQ(ValidateControllerConfig(c),
            "adrc.eso[0].eta2 = 0: eta1 and eta2 cannot both be 0 (z3 would never be corrected)");
}

TEST(ControllerGainsTest, EsoUnstableAtTheSampleTime) {
  ControllerConfig c;
  c.adrc.eso[2].gamma1 = 5000.0;  // ω h far above 1: the discrete observer diverges
  const std::string err = ValidateControllerConfig(c);
  const std::string head =
      "adrc.eso[2] = {gamma1: 5000, gamma2: 500, gamma3: 40000, eta1: 25, eta2: 1.75}: the "
      "discrete observer is unstable at sample_time = 0.001 s (spectral radius ";
  const std::string tail = " >= 1); lower the gains or the sample time";
  ASSERT_GT(err.size(), head.size() + tail.size()) << err;
  EXPECT_EQ(err.substr(0, head.size()), head);
  EXPECT_EQ(err.substr(err.size() - tail.size()), tail);
  // The same gains are stable at a shorter period.
  c.sample_time = 1e-5;
  EXPECT_EQ(ValidateControllerConfig(c), "");
}

TEST(ControllerGainsTest, Feedback) {
  ControllerConfig c;
  c.adrc.feedback[2].theta1 = 1.0;
  EXPECT_EQ(ValidateControllerConfig(c), "adrc.feedback[2].theta1 = 1: must be in (0, 1)");
  c = ControllerConfig{};
  c.adrc.feedback[0].b1 = -2.0;
  EXPECT_EQ(ValidateControllerConfig(c), "adrc.feedback[0].b1 = -2: must be >= 0");
  c = ControllerConfig{};
  c.adrc.feedback[1].delta2 = 0.0;
  EXPECT_EQ(ValidateControllerConfig(c), "adrc.feedback[1].delta2 = 0: must be > 0");
}

TEST(ControllerGainsTest, Fuzzy) {
  ControllerConfig c;
  c.adrc.fuzzy[3].kb1 = -0.5;
  EXPECT_EQ(ValidateControllerConfig(c), "adrc.fuzzy[3].kb1 = -0.5: must be >= 0");
  c = ControllerConfig{};
  c.adrc.fuzzy[1].output_shape = 0.0;
  EXPECT_EQ(ValidateControllerConfig(c), "adrc.fuzzy[1].output_shape = 0: must be > 0");
}

TEST(ControllerGainsTest, Ladrc) {
  ControllerConfig c;
  c.ladrc[0].b0 = 0.0;
  EXPECT_EQ(ValidateControllerConfig(c), "ladrc[0].b0 = 0: must be > 0");
  c = ControllerConfig{};
  c.ladrc[2].omega_o = -200.0;
  EXPECT_EQ(ValidateControllerConfig(c), "ladrc[2].omega_o = -200: must be > 0");
}

TEST(ControllerGainsTest, CtcPd) {
  ControllerConfig c;
  c.ctc_pd[1].kd = -1.0;
  EXPECT_EQ(ValidateControllerConfig(c), "ctc_pd[1].kd = -1: must be >= 0");
  c.ctc_pd[1].kd = 0.0;  // a pure P law is allowed
  EXPECT_EQ(ValidateControllerConfig(c), "");
}

TEST(ControllerGainsTest, Rules) {
  ControllerConfig c;
  c.adrc.rules.delta_b2[3][4] = 4;
  EXPECT_EQ(ValidateControllerConfig(c),
            "adrc.rules.delta_b2[3][4] = 4: must be a term index in -3..3 (NB..PB)");
  c.adrc.rules.delta_b1[6][0] = -4;  // delta_b1 is checked first
  EXPECT_EQ(ValidateControllerConfig(c),
            "adrc.rules.delta_b1[6][0] = -4: must be a term index in -3..3 (NB..PB)");
}

TEST(ControllerGainsTest, TheFirstBadFieldInFieldOrderWins) {
  ControllerConfig c;
  c.adrc.rules.delta_b1[0][0] = 9;
  c.ctc_pd[3].kp = -1.0;
  EXPECT_EQ(ValidateControllerConfig(c), "ctc_pd[3].kp = -1: must be >= 0");  // before rules
  c.adrc.eso[3].gamma1 = 0.0;
  EXPECT_EQ(ValidateControllerConfig(c), "adrc.eso[3].gamma1 = 0: must be > 0");  // same channel
  c.ladrc[1].omega_c = 0.0;  // an earlier channel, a later section
  EXPECT_EQ(ValidateControllerConfig(c), "ladrc[1].omega_c = 0: must be > 0");
  c.linearization.dls_threshold = -1.0;
  EXPECT_EQ(ValidateControllerConfig(c), "linearization.dls_threshold = -1: must be >= 0");
  c.sample_time = -1.0;
  EXPECT_EQ(ValidateControllerConfig(c), "sample_time = -1: must be > 0 [s]");
}

TEST(ControllerGainsTest, EveryFamilyIsCheckedWhateverTheKind) {
  // A ctc-pd config still carries ESO gains; they are validated too (the config is one object).
  ControllerConfig c;
  c.kind = ControllerKind::kCtcPd;
  c.adrc.fuzzy[0].ke = 0.0;
  EXPECT_EQ(ValidateControllerConfig(c), "adrc.fuzzy[0].ke = 0: must be > 0");
}

// docs/fuzzy-rules.md § Scales states the fuzzy and feedback defaults: they must be the code's.
TEST(ControllerGainsDocs, TheFuzzyRulesPageStatesTheCodeDefaults) {
  std::ifstream in(std::string(ADRC_SOURCE_DIR) + "/docs/fuzzy-rules.md");
  ASSERT_TRUE(in) << "docs/fuzzy-rules.md not found";
  std::stringstream text;
  text << in.rdbuf();
  const FuzzyChannelParams fuzzy;
  const NonlinearFeedbackGains feedback;
  const std::pair<const char*, double> stated[] = {
      {"`ke = ", fuzzy.ke},   {"`kec = ", fuzzy.kec},   {"`kb1 = ", fuzzy.kb1},
      {"`kb2 = ", fuzzy.kb2}, {"`b'1 = ", feedback.b1}, {"`b'2 = ", feedback.b2}};
  for (const auto& [prefix, value] : stated) {
    const std::string expected = prefix + FormatNumber(value);
    EXPECT_NE(text.str().find(expected), std::string::npos) << expected << " not in the page";
  }
}

}  // namespace
}  // namespace adrc
