#pragma once
// Plain gain and option structs for every controller. No behaviour here beyond validation:
// the numerical core reads them, the io layer fills them from JSON.
//
// Channel order everywhere: [x_a, y_a, x_c, y_c] (see kChannelNames). Per-channel values are
// std::array<_, 4>; a scenario file may give a scalar (the same on every channel) or 4 values.

#include <array>
#include <limits>
#include <string>
#include <string_view>

#include "src/model/task_space.h"  // kChannels, PerChannel

namespace adrc {

/// Which control law. Names as on the command line.
enum class ControllerKind { kFuzzyAdrc, kAdrc, kLadrc, kCtcPd };
inline constexpr std::array<std::string_view, 4> kControllerNames = {"fuzzy-adrc", "adrc", "ladrc",
                                                                     "ctc-pd"};
std::string_view ControllerName(ControllerKind kind);
/// Returns false if `name` is not one of kControllerNames.
bool ParseControllerKind(std::string_view name, ControllerKind* kind);

/// Feedback linearization shared by every controller (paper eq. 8, written in v):
///   v̇_d = J^#(u − J̇ v),  τ = Mr v̇_d + h,
///   J^# = Jᵀ (J Jᵀ + λ² I)⁻¹,  λ² = λ_max² (1 − (σ_min/ε)²) if σ_min < ε, else 0.
struct FeedbackLinearizationOptions {
  double dls_threshold = 0.01;    ///< ε: damping starts below this σ_min(J) [m/rad]
  double dls_max_damping = 0.01;  ///< λ_max: damping at σ_min = 0 [m/rad]
  /// |τ_i| ≤ torque_limit[i] [N·m] for [τ_l, τ_r, τ1, τ2]; infinity = no limit.
  std::array<double, 4> torque_limit = {
      std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
      std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
};

/// ESO of the paper's eq. (11), per channel:
///   ż1 = γ1 ẽ1 + z2,  ż2 = γ2 ẽ2 + z3 + u,  ż3 = γ3 (η1 ẽ1 + η2 ẽ2),
///   ẽ1 = y − z1, ẽ2 = ẏ − z2.
/// Error characteristic polynomial: s³ + (γ1+γ2) s² + (γ1γ2 + γ3η2) s + γ3 (γ1η2 + η1).
/// Defaults (docs/controllers.md): a triple error pole at −ω_o, ω_o = 200 rad/s (ω_o h = 0.2 at
/// 1 kHz), from the family γ1 = ω_o/2, γ2 = 5ω_o/2, γ3 = ω_o², η1 = ω_o/8, η2 = 7/4.
struct EsoGains {
  double gamma1 = 100.0;    ///< [1/s]
  double gamma2 = 500.0;    ///< [1/s]
  double gamma3 = 40000.0;  ///< [1/s²]
  double eta1 = 25.0;       ///< [1/s]
  double eta2 = 1.75;       ///< [-]
};

/// Nonlinear error feedback of eq. (12)–(13): u0 = b1 fal(e1, θ1, δ1) + b2 fal(e2, θ2, δ2).
/// Defaults: in the linear zone of fal (|e| ≤ δ) the loop is ë + 2ω_c ė + ω_c² e = 0 with
/// ω_c = 25 rad/s (ω_o/8): b1 = ω_c² δ1^(1−θ1), b2 = 2ω_c δ2^(1−θ2).
struct NonlinearFeedbackGains {
  double b1 = 132.0;      ///< b'_1, initial proportional gain [m^(1−θ1)/s²]
  double b2 = 33.8;       ///< b'_2, initial derivative gain [m^(1−θ2)/s^(2−θ2)]
  double theta1 = 0.75;   ///< θ of fal(e1), in (0, 1)
  double delta1 = 0.002;  ///< δ of fal(e1), > 0 [m]
  double theta2 = 0.9;    ///< θ of fal(e2), in (0, 1)
  double delta2 = 0.02;   ///< δ of fal(e2), > 0 [m/s]
};

/// Rule table: consequent term (−3 = NB … 0 = ZO … +3 = PB) for each (e term, ė term), both
/// indexed 0 = NB … 6 = PB.
using FuzzyRuleTable = std::array<std::array<int, 7>, 7>;

/// Fuzzy correction of b1, b2 (eq. 14) on one channel. See FuzzyGainScheduler for the exact
/// inference; in short: ê = clamp(ke e, ±1), ê̇ = clamp(kec ė, ±1); 7 triangular terms per input
/// with centres sgn(j) (|j|/3)^input_shape, j = −3…3; zero-order Sugeno consequents
/// sgn(j) (|j|/3)^output_shape; product t-norm; weighted-average defuzzification;
/// Δb1 = kb1 · out1, Δb2 = kb2 · out2.
/// Defaults: full scale at |e| = 1 mm and |ė| = 10 mm/s (the size of the errors the paper's
/// disturbance causes), corrections of up to ±50 % of b'1, b'2.
struct FuzzyChannelParams {
  double ke = 1000.0;         ///< input scale of e1 [1/m]
  double kec = 100.0;         ///< input scale of e2 [s/m]
  double kb1 = 66.0;          ///< output scale of Δb1 (same unit as b1)
  double kb2 = 16.9;          ///< output scale of Δb2 (same unit as b2)
  double input_shape = 1.0;   ///< α > 0: 1 = evenly spaced terms, > 1 = finer near zero
  double output_shape = 1.0;  ///< β > 0: same for the output singletons
};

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

/// `ladrc`: linear ADRC with bandwidth parameterization (Gao 2003):
///   ESO gains [3ω_o, 3ω_o², ω_o³] on ẽ1 only, ż2 = z3 + b0 u + …,
///   u = (ω_c² (r − z1) + 2ω_c (ṙ − z2) + r̈ − z3) / b0.
/// Defaults: the same ω_o and ω_c as the ADRC defaults, so the comparison is like for like.
struct LadrcChannelGains {
  double omega_o = 200.0;  ///< observer bandwidth [rad/s]
  double omega_c = 25.0;   ///< controller bandwidth [rad/s]
  double b0 = 1.0;         ///< input gain estimate (1 after feedback linearization)
};

/// `ctc-pd`: computed torque with PD on the measured state, no observer:
///   u = Ẍ_d + kp (X_d − X) + kd (Ẋ_d − Ẋ).
/// Defaults: kp = ω_c², kd = 2ω_c with the same ω_c = 25 rad/s as the other controllers.
struct CtcPdChannelGains {
  double kp = 625.0;  ///< [1/s²]
  double kd = 50.0;   ///< [1/s]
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
/// the controller object, e.g. "adrc.feedback[1].theta1"), its value and what is allowed.
std::string ValidateControllerConfig(const ControllerConfig& config);

}  // namespace adrc
