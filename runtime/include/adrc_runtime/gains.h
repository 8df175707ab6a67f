#ifndef ADRC_RUNTIME_GAINS_H_
#define ADRC_RUNTIME_GAINS_H_
// adrc_runtime: the deployment controller of the adrc workbench (docs/deployment.md).
//
// Plain, constexpr-constructible parameter structs: the gains of the four control laws and the
// nominal model. The gain structs are the workbench's too (src/control/controller_gains.h names
// them by aliases), and their numeric fields are the rows of one table (gain_fields.h); the
// model mirrors src/model/model_parameters.h field for field (model_parameter_table.h). A gain
// set exported by `adrc export --format cpp-header` fills them one to one.
//
// C++17, standard library only (<array>, <limits>); no allocation, no exceptions.
//
// Channel order everywhere: [x_a, y_a, x_c, y_c] (end-effector x, y; platform point C x, y).
// Actuator order: [τ_l, τ_r, τ1, τ2] (left wheel, right wheel, turret, arm pitch).
// Units: SI (m, s, rad, kg, N·m).

#include <array>
#include <limits>

namespace adrc_runtime {

/// Version of this API (the structs below and Controller). A generated gains header checks it
/// with a static_assert, so a header made for another layout does not compile.
inline constexpr int kApiVersion = 1;

inline constexpr int kChannels = 4;

/// Which control law (same order and names as the workbench: "fuzzy-adrc", "adrc", "ladrc",
/// "ctc-pd").
enum class ControllerKind : int { kFuzzyAdrc = 0, kAdrc = 1, kLadrc = 2, kCtcPd = 3 };

/// Nominal model of the robot (the controller's belief; docs/model.md).
struct ModelParams {
  double m0 = 22.0;  ///< platform mass at C [kg]
  double m1 = 8.0;   ///< link-1 (turret) mass [kg]
  double m2 = 4.0;   ///< link-2 mass, centre at l2/2 [kg]
  double l1 = 0.5;   ///< link-1 height [m] (constant potential only; unused by the control)
  double l2 = 0.35;  ///< link-2 length, pivot to end effector [m]
  double J0 = 1.15;  ///< platform yaw inertia about C [kg·m²]
  double J1 = 0.04;  ///< link-1 inertia about its vertical axis [kg·m²]
  double J2 = 0.03;  ///< link-2 inertia about its centre [kg·m²]
  double r = 0.1;    ///< wheel radius [m]
  double b = 0.25;   ///< half-track [m]
  double d = 0.1;    ///< rear-axle midpoint lies d behind C [m]
  double g = 9.81;   ///< gravity [m/s²]
  /// Viscous friction on [θ̇_l, θ̇_r, θ̇1, θ̇2] [N·m·s/rad].
  std::array<double, 4> viscous = {0.0, 0.0, 0.0, 0.0};
};

/// Feedback linearization shared by every controller (paper eq. 8, written in v):
///   v̇_d = J^#(u − J̇ v),  τ = Mr v̇_d + h,
///   J^# = Jᵀ (J Jᵀ + λ² I)⁻¹,  λ² = λ_max² (1 − (σ_min/ε)²) if σ_min(J) < ε, else J^# = J⁻¹.
struct Linearization {
  double dls_threshold = 0.01;    ///< ε: damping starts below this σ_min(J) [m/rad]
  double dls_max_damping = 0.01;  ///< λ_max: damping at σ_min = 0 [m/rad]
  /// |τ_i| ≤ torque_limit[i] [N·m] for [τ_l, τ_r, τ1, τ2]; +infinity = no limit.
  std::array<double, 4> torque_limit = {
      std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
      std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
};

/// ESO of the paper's eq. (11), per channel (discrete gain L_d = h·[γ1 0; 0 γ2; γ3η1 γ3η2]):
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

/// Nonlinear error feedback of eqs. (12)–(13): u0 = b1 fal(e1, θ1, δ1) + b2 fal(e2, θ2, δ2).
/// Defaults: in the linear zone of fal (|e| ≤ δ) the loop is ë + 2ω_c ė + ω_c² e = 0 with
/// ω_c = 25 rad/s (ω_o/8): b1 = ω_c² δ1^(1−θ1), b2 = 2ω_c δ2^(1−θ2).
struct FeedbackGains {
  double b1 = 132.0;      ///< b'_1, initial proportional gain [m^(1−θ1)/s²]
  double b2 = 33.8;       ///< b'_2, initial derivative gain [m^(1−θ2)/s^(2−θ2)]
  double theta1 = 0.75;   ///< θ of fal(e1), in (0, 1)
  double delta1 = 0.002;  ///< δ of fal(e1), > 0 [m]
  double theta2 = 0.9;    ///< θ of fal(e2), in (0, 1)
  double delta2 = 0.02;   ///< δ of fal(e2), > 0 [m/s]
};

/// Fuzzy correction of b1, b2 (eq. 14) on one channel (see controller.h, and the workbench's
/// FuzzyGainScheduler for the exact inference): ê = clamp(ke e, ±1), ê̇ = clamp(kec ė, ±1);
/// 7 triangular terms per input with centres sgn(j) (|j|/3)^input_shape, j = −3…3; zero-order
/// Sugeno consequents sgn(j) (|j|/3)^output_shape; product t-norm; weighted-average
/// defuzzification; Δb1 = kb1 · out1, Δb2 = kb2 · out2.
/// Defaults: full scale at |e| = 1 mm and |ė| = 10 mm/s (the size of the errors the paper's
/// disturbance causes), corrections of up to ±50 % of b'1, b'2.
struct FuzzyParams {
  double ke = 1000.0;         ///< input scale of e1 [1/m]
  double kec = 100.0;         ///< input scale of e2 [s/m]
  double kb1 = 66.0;          ///< output scale of Δb1 (same unit as b1)
  double kb2 = 16.9;          ///< output scale of Δb2 (same unit as b2)
  double input_shape = 1.0;   ///< α > 0: 1 = evenly spaced terms, > 1 = finer near zero
  double output_shape = 1.0;  ///< β > 0: same for the output singletons
};

/// Rule table: consequent term −3 (NB) … 3 (PB) for (e term, ė term), both indexed 0 = NB …
/// 6 = PB.
using RuleTable = std::array<std::array<int, 7>, 7>;

/// The workbench's default tables (docs/fuzzy-rules.md).
inline constexpr RuleTable kDefaultRulesDeltaB1 = {{
    {{3, 3, 3, 3, 2, 1, 0}},
    {{3, 3, 2, 2, 1, 0, -1}},
    {{2, 1, 1, 0, -1, -1, -2}},
    {{0, 0, 0, 0, 0, 0, 0}},
    {{-2, -1, -1, 0, 1, 1, 2}},
    {{-1, 0, 1, 2, 2, 3, 3}},
    {{0, 1, 2, 3, 3, 3, 3}},
}};
inline constexpr RuleTable kDefaultRulesDeltaB2 = {{
    {{0, -1, -1, -2, -1, 0, 1}},
    {{0, 0, -1, -1, 0, 1, 2}},
    {{1, 1, 0, 0, 1, 2, 3}},
    {{2, 1, 0, 0, 0, 1, 2}},
    {{3, 2, 1, 0, 0, 1, 1}},
    {{2, 1, 0, -1, -1, 0, 0}},
    {{1, 0, -1, -2, -1, -1, 0}},
}};

/// `ladrc`: linear ADRC with bandwidth parameterization (Gao 2003):
///   ESO gains [3ω_o, 3ω_o², ω_o³] on ẽ1 only, ż2 = z3 + b0 u + …,
///   u = (ω_c² (r − z1) + 2ω_c (ṙ − z2) + r̈ − z3) / b0.
/// Defaults: the same ω_o and ω_c as the ADRC defaults, so the comparison is like for like.
struct LadrcGains {
  double omega_o = 200.0;  ///< observer bandwidth [rad/s]
  double omega_c = 25.0;   ///< controller bandwidth [rad/s]
  double b0 = 1.0;         ///< input gain estimate (1 after feedback linearization)
};

/// `ctc-pd`: computed torque with PD on the measured state, no observer:
///   u = Ẍ_d + kp (X_d − X) + kd (Ẋ_d − Ẋ).
/// Defaults: kp = ω_c², kd = 2ω_c with the same ω_c = 25 rad/s as the other controllers.
struct CtcPdGains {
  double kp = 625.0;  ///< [1/s²]
  double kd = 50.0;   ///< [1/s]
};

/// A complete gain set: everything a controller needs besides its nominal model. Only the
/// selected law's section is used; the others may keep their defaults.
struct Gains {
  ControllerKind kind = ControllerKind::kFuzzyAdrc;
  double sample_time = 1e-3;  ///< control period h [s]
  /// fuzzy-adrc and adrc: add Ẍ_d to u (our extension of eq. 12, off in the paper); ladrc and
  /// ctc-pd always contain Ẍ_d, the flag does not change them.
  bool feedforward = false;
  Linearization linearization;
  std::array<EsoGains, kChannels> eso{};
  std::array<FeedbackGains, kChannels> feedback{};
  std::array<FuzzyParams, kChannels> fuzzy{};
  RuleTable rules_delta_b1 = kDefaultRulesDeltaB1;  ///< shared by all channels
  RuleTable rules_delta_b2 = kDefaultRulesDeltaB2;
  std::array<LadrcGains, kChannels> ladrc{};
  std::array<CtcPdGains, kChannels> ctc_pd{};
};

}  // namespace adrc_runtime

#endif  // ADRC_RUNTIME_GAINS_H_
