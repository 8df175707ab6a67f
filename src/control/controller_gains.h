#pragma once
// Plain gain and option structs for every controller. No behaviour here beyond validation:
// the numerical core reads them, the io layer fills them from JSON. The per-channel gain structs
// and the linearization options are the deployment runtime's (adrc_runtime/gains.h), so the
// workbench and the runtime share one definition; their numeric fields are the rows of one
// table (src/control/gain_field_table.h).
//
// Channel order everywhere: [x_a, y_a, x_c, y_c] (see kChannelNames). Per-channel values are
// std::array<_, 4>; a scenario file may give a scalar (the same on every channel) or 4 values.

#include <array>
#include <string>
#include <string_view>

#include "adrc_runtime/gains.h"
#include "src/model/task_space.h"  // kChannels, PerChannel

namespace adrc {

/// Which control law (the runtime's enum). Names as on the command line.
using ControllerKind = adrc_runtime::ControllerKind;
inline constexpr std::array<std::string_view, 4> kControllerNames = {"fuzzy-adrc", "adrc", "ladrc",
                                                                     "ctc-pd"};
std::string_view ControllerName(ControllerKind kind);
/// Returns false if `name` is not one of kControllerNames.
bool ParseControllerKind(std::string_view name, ControllerKind* kind);

// The gain structs are the deployment runtime's (runtime/include/adrc_runtime/gains.h, where
// their fields, units and defaults are documented); the workbench's names for them:

/// Feedback linearization shared by every controller (paper eq. 8).
using FeedbackLinearizationOptions = adrc_runtime::Linearization;
/// ESO of the paper's eq. (11), per channel.
using EsoGains = adrc_runtime::EsoGains;
/// Nonlinear error feedback of eqs. (12)–(13).
using NonlinearFeedbackGains = adrc_runtime::FeedbackGains;
/// Fuzzy correction of b1, b2 (eq. 14) on one channel. See FuzzyGainScheduler for the exact
/// inference.
using FuzzyChannelParams = adrc_runtime::FuzzyParams;
/// `ladrc`: linear ADRC with bandwidth parameterization (Gao 2003).
using LadrcChannelGains = adrc_runtime::LadrcGains;
/// `ctc-pd`: computed torque with PD on the measured state, no observer.
using CtcPdChannelGains = adrc_runtime::CtcPdGains;

/// Rule table: consequent term (−3 = NB … 0 = ZO … +3 = PB) for each (e term, ė term), both
/// indexed 0 = NB … 6 = PB.
using FuzzyRuleTable = adrc_runtime::RuleTable;

struct FuzzyRules {
  FuzzyRuleTable delta_b1;
  FuzzyRuleTable delta_b2;
};
/// The documented default rule tables (docs/fuzzy-rules.md).
FuzzyRules DefaultFuzzyRules();

/// `fuzzy-adrc` (fuzzy = true) and `adrc` (fuzzy = false).
struct AdrcGains {
  PerChannel<EsoGains> eso;
  PerChannel<NonlinearFeedbackGains> feedback;
  PerChannel<FuzzyChannelParams> fuzzy;
  FuzzyRules rules = DefaultFuzzyRules();
};

/// Everything a controller needs besides its nominal model.
struct ControllerConfig {
  ControllerKind kind = ControllerKind::kFuzzyAdrc;
  double sample_time = 1e-3;  ///< control period [s]
  /// Ẍ_d feed-forward (our extension of eq. 12, off in the paper): fuzzy-adrc and adrc use
  /// u = b1 fal(e1) + b2 fal(e2) − z3 + Ẍ_d. No effect on ladrc and ctc-pd, whose textbook
  /// laws always contain Ẍ_d (docs/controllers.md).
  bool feedforward = false;
  FeedbackLinearizationOptions linearization;
  AdrcGains adrc;
  PerChannel<LadrcChannelGains> ladrc;
  PerChannel<CtcPdChannelGains> ctc_pd;
};

/// Empty when valid, otherwise a message naming the first bad field (as its path relative to
/// the controller object, e.g. "adrc.feedback[1].theta1"), its value and what is allowed. The
/// fields are checked in the order of the gain table (src/control/gain_field_table.h):
/// sample_time, linearization, then per channel eso, feedback, fuzzy, ladrc, ctc_pd (each
/// section's ranges, then its joint rules), then the rule tables.
std::string ValidateControllerConfig(const ControllerConfig& config);

}  // namespace adrc
