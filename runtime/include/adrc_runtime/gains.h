#ifndef ADRC_RUNTIME_GAINS_H_
#define ADRC_RUNTIME_GAINS_H_
// adrc_runtime: the deployment controller of the adrc workbench (docs/deployment.md).
//
// Plain, constexpr-constructible parameter structs: the gains of the four control laws and the
// nominal model. They mirror the workbench's src/control/controller_gains.h and
// src/model/model_parameters.h field for field (same names, same units, same defaults), so that
// a gain set exported by `adrc export --format cpp-header` fills them one to one.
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

/// Feedback linearization τ = Mr J^#(u − J̇ v) + h with the damped-least-squares inverse
///   J^# = Jᵀ (J Jᵀ + λ² I)⁻¹,  λ² = λ_max² (1 − (σ_min/ε)²) if σ_min(J) < ε, else J^# = J⁻¹.
struct Linearization {
  double dls_threshold = 0.01;    ///< ε [m/rad]
  double dls_max_damping = 0.01;  ///< λ_max [m/rad]
  /// |τ_i| ≤ torque_limit[i] [N·m]; +infinity = no limit.
  std::array<double, 4> torque_limit = {
      std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
      std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
};

/// ESO of the paper's eq. (11) on one channel (discrete gain L_d = h·[γ1 0; 0 γ2; γ3η1 γ3η2]).
struct EsoGains {
  double gamma1 = 100.0;    ///< [1/s]
  double gamma2 = 500.0;    ///< [1/s]
  double gamma3 = 40000.0;  ///< [1/s²]
  double eta1 = 25.0;       ///< [1/s]
  double eta2 = 1.75;       ///< [-]
};

/// Nonlinear error feedback u0 = b1 fal(e1, θ1, δ1) + b2 fal(e2, θ2, δ2), eqs. (12)–(13).
struct FeedbackGains {
  double b1 = 132.0;      ///< b'1 [m^(1−θ1)/s²]
  double b2 = 33.8;       ///< b'2 [m^(1−θ2)/s^(2−θ2)]
  double theta1 = 0.75;   ///< in (0, 1)
  double delta1 = 0.002;  ///< > 0 [m]
  double theta2 = 0.9;    ///< in (0, 1)
  double delta2 = 0.02;   ///< > 0 [m/s]
};

/// Fuzzy correction Δb1, Δb2 of one channel (eq. 14; see controller.h for the inference).
struct FuzzyParams {
  double ke = 1000.0;         ///< input scale of e1 [1/m]
  double kec = 100.0;         ///< input scale of e2 [s/m]
  double kb1 = 66.0;          ///< output scale of Δb1
  double kb2 = 16.9;          ///< output scale of Δb2
  double input_shape = 1.0;   ///< α > 0: term centres sgn(j)(|j|/3)^α
  double output_shape = 1.0;  ///< β > 0: singletons sgn(m)(|m|/3)^β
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

/// `ladrc`: bandwidth-parameterized linear ADRC.
struct LadrcGains {
  double omega_o = 200.0;  ///< observer bandwidth [rad/s]
  double omega_c = 25.0;   ///< controller bandwidth [rad/s]
  double b0 = 1.0;         ///< input gain estimate
};

/// `ctc-pd`: computed torque with PD, u = Ẍ_d + kp (X_d − X) + kd (Ẋ_d − Ẋ).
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
