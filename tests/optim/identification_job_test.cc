// The job layer of `adrc identify` and `adrc excite`: Validate() names the first bad field with
// the command-line option's message, the resolution into the solver options, the warnings of
// an excitation and the channel parser.

#include "optim/identification/identification_job.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "optim/identification/excitation_job.h"
#include "optim/identification/identifier.h"
#include "src/common/input_error.h"

namespace adrc {
namespace {

TEST(IdentificationJob, DefaultsAreValidAndResolveToTheDefaultSettings) {
  const IdentificationJob job;
  EXPECT_EQ(job.Validate(), "");
  const IdentificationOptions o = ResolveIdentificationOptions(job);
  EXPECT_EQ(o.parameters, DefaultIdentificationParameters());
  EXPECT_EQ(o.method, IdentificationMethod::kEquationError);
  EXPECT_EQ(o.loss.kind, LossKind::kNone);
  EXPECT_EQ(o.differentiator.hold, InputHold::kZeroOrderHold);
  EXPECT_GE(o.threads, 1);  // 0 = all cores, never 0 threads
}

TEST(IdentificationJob, ResolvesEveryField) {
  IdentificationJob job;
  job.params = "m0,J1";
  job.method = "output-error";
  job.loss = "huber:1.5";
  job.window = 0.2;
  job.order = 3;
  job.stride = 7;
  job.input_hold = "linear";
  job.max_relative_std = 0.25;
  job.segment = 0.5;
  job.coulomb_velocity = 0.02;
  job.threads = 3;
  job.strict = true;
  const IdentificationOptions o = ResolveIdentificationOptions(job);
  EXPECT_EQ(o.parameters.size(), 2u);
  EXPECT_EQ(o.method, IdentificationMethod::kOutputError);
  EXPECT_EQ(o.loss.ToString(), "huber:1.5");
  EXPECT_EQ(o.differentiator.window, 0.2);
  EXPECT_EQ(o.differentiator.order, 3);
  EXPECT_EQ(o.differentiator.stride, 7);
  EXPECT_EQ(o.differentiator.hold, InputHold::kLinear);
  EXPECT_EQ(o.identifiability.max_scaled_std, 0.25);
  EXPECT_EQ(o.segment_duration, 0.5);
  EXPECT_EQ(o.coulomb_velocity, 0.02);
  EXPECT_EQ(o.threads, 3);
  EXPECT_TRUE(o.strict);
}

TEST(IdentificationJob, ValidateNamesTheBadField) {
  const auto message = [](auto change) {
    IdentificationJob job;
    change(job);
    return job.Validate();
  };
  EXPECT_EQ(message([](auto& j) { j.window = 0; }), "--window = 0: must be a number > 0");
  EXPECT_EQ(message([](auto& j) { j.max_gap = -1; }), "--max-gap = -1: must be a number > 0");
  EXPECT_EQ(message([](auto& j) { j.max_relative_std = std::nan(""); }),
            "--max-relative-std = nan: must be a number > 0");
  EXPECT_EQ(message([](auto& j) { j.segment = 0; }), "--segment = 0: must be a number > 0");
  EXPECT_EQ(message([](auto& j) { j.coulomb_velocity = 0; }),
            "--coulomb-velocity = 0: must be a number > 0");
  EXPECT_EQ(message([](auto& j) { j.order = 5; }), "--order = 5: must be in 1 … 4");
  EXPECT_EQ(message([](auto& j) { j.stride = -1; }), "--stride = -1: must be >= 0");
  EXPECT_EQ(message([](auto& j) { j.threads = -1; }), "--threads must be >= 0");
  EXPECT_EQ(message([](auto& j) { j.input_hold = "foh"; }),
            "--input-hold = \"foh\": allowed: zoh, linear");
  EXPECT_NE(message([](auto& j) { j.params = "m3"; }).find("did you mean \"m0\"?"),
            std::string::npos);
  EXPECT_NE(message([](auto& j) { j.method = "ee"; }).find("--method = \"ee\": unknown method"),
            std::string::npos);
  EXPECT_NE(message([](auto& j) { j.loss = "huber"; }).find("the scale K is missing"),
            std::string::npos);
}

TEST(IdentificationJob, TheFirstBadFieldInTheDocumentedOrderIsReported) {
  IdentificationJob job;
  job.input_hold = "foh";
  job.threads = -1;
  job.order = 9;
  job.window = 0;
  EXPECT_EQ(job.Validate(), "--window = 0: must be a number > 0");
  job.method = "ee";  // the parsers come first
  EXPECT_NE(job.Validate().find("--method"), std::string::npos);
}

TEST(IdentificationJob, ResolveThrowsTheMessageOfValidate) {
  IdentificationJob job;
  job.segment = -2;
  try {
    ResolveIdentificationOptions(job);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), job.Validate());
  }
}

TEST(ExcitationJob, ValidateNamesTheBadField) {
  EXPECT_EQ(ExcitationJob{}.Validate(), "");
  const auto message = [](auto change) {
    ExcitationJob job;
    change(job);
    return job.Validate();
  };
  EXPECT_EQ(message([](auto& j) { j.limits.max_speed = 0; }),
            "--max-speed = 0: must be a number > 0");
  EXPECT_EQ(message([](auto& j) { j.limits.max_yaw_rate = -1; }),
            "--max-yaw-rate = -1: must be a number > 0");
  EXPECT_EQ(message([](auto& j) { j.limits.max_joint_rate = 0; }),
            "--max-joint-rate = 0: must be a number > 0");
  EXPECT_EQ(message([](auto& j) { j.gain = 0; }), "--gain = 0: must be a number > 0");
  EXPECT_EQ(message([](auto& j) { j.limits.max_torque[3] = -4; }),
            "--max-torque = -4: must be a number > 0");
  EXPECT_EQ(message([](auto& j) { j.design.duration = 0; }),
            "--duration = 0: must be a number > 0");
  EXPECT_EQ(message([](auto& j) { j.design.duration = 1.5; }),
            "--duration = 1.5 s: must be > 2 s (the motion fades in over the first 1 s and out "
            "over the last 1 s)");
  EXPECT_EQ(message([](auto& j) { j.design.period = 0; }), "--period must be > 0");
  EXPECT_EQ(message([](auto& j) { j.design.harmonics = 21; }), "--harmonics must be in 1 … 20");
  EXPECT_EQ(message([](auto& j) { j.design.budget = 0; }), "--budget must be >= 1");
  EXPECT_EQ(message([](auto& j) { j.design.starts = 0; }), "--starts = 0: must be >= 1");
  EXPECT_EQ(message([](auto& j) { j.design.points = 9; }),
            "the design needs at least 10 points per period");
  EXPECT_EQ(message([](auto& j) {
              j.design.enabled = {false, false, false, false};
            }),
            "the excitation has no enabled channel");
  // The limits come before the design options.
  EXPECT_EQ(message([](auto& j) {
              j.design.period = 0;
              j.gain = -1;
            }),
            "--gain = -1: must be a number > 0");
}

TEST(ExcitationJob, DesignExcitationRefusesWhatValidateRefuses) {
  ExcitationDesignOptions o;
  o.harmonics = 0;
  EXPECT_THROW(DesignExcitation(ModelParams{}, ExcitationLimits{}, o), InputError);
}

TEST(ExcitationJob, WarningsAtTheirThresholds) {
  ExcitationJobResult r;
  r.design.condition_number = 99.9;
  r.design.max_violation = 0.05;
  r.stats.saturated_steps = 0;
  EXPECT_TRUE(ExcitationWarnings(r).empty());
  r.design.condition_number = 100.0;
  r.design.max_violation = 0.25;
  r.stats.saturated_steps = 3;
  const std::vector<std::string> w = ExcitationWarnings(r);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w[0].rfind("the design is poorly conditioned (condition number 100;", 0), 0u) << w[0];
  EXPECT_EQ(w[1].rfind("the design exceeds the limits by 25 % (", 0), 0u) << w[1];
  EXPECT_EQ(w[2].rfind("the torque saturated on 3 control steps", 0), 0u) << w[2];
  r.design.condition_number = std::nan("");  // not "below 100" either
  r.design.max_violation = 0.0;
  r.stats.saturated_steps = 0;
  EXPECT_EQ(ExcitationWarnings(r).size(), 1u);
}

TEST(ExcitationJob, ParsesChannels) {
  EXPECT_EQ(ParseExcitationChannels("V,omega,theta1,theta2"),
            (std::array<bool, 4>{true, true, true, true}));
  EXPECT_EQ(ParseExcitationChannels("theta1"), (std::array<bool, 4>{false, false, true, false}));
  EXPECT_EQ(ParseExcitationChannels(""), (std::array<bool, 4>{false, false, false, false}));
  try {
    ParseExcitationChannels("V,omga");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--channels: unknown motion \"omga\" (did you mean \"omega\"?); allowed: V, omega, "
              "theta1, theta2");
  }
}

}  // namespace
}  // namespace adrc
