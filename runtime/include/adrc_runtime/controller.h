#ifndef ADRC_RUNTIME_CONTROLLER_H_
#define ADRC_RUNTIME_CONTROLLER_H_
// adrc_runtime::Controller — the controller that runs on the robot (docs/deployment.md).
//
// C++17, standard library only (no Eigen, no JSON), fixed-size arrays. Configure() does all
// the transcendental precomputation (pow, exp) and the validation; Reset() and Step() are
// noexcept, allocate nothing, throw nothing, and have no virtual calls.
//
// One call of Step() per control period h (= Gains::sample_time) with the measured
//   q = [x_c, y_c, φ, θ1, θ2]  [m, m, rad, rad, rad],   v = [θ̇_l, θ̇_r, θ̇1, θ̇2]  [rad/s]
// and the desired task sample X_d, Ẋ_d, Ẍ_d (channels [x_a, y_a, x_c, y_c], [m], [m/s], [m/s²])
// returns the torque τ = [τ_l, τ_r, τ1, τ2] [N·m], to be held until the next call.
//
// The laws (identical to the workbench's src/control/, see docs/controllers.md):
//
//   nominal model at (q, v):  X(q), J(q), J̇v, Mr(q), h(q, v) (src/model/mobile_manipulator.h),
//                             Ẋ = J v, σ_min(J) (Laguerre on the characteristic polynomial of JᵀJ)
//   fuzzy-adrc / adrc, per channel i:
//     ESO (current estimator):  p = A_d z + B_d u⁻_i,  z = p + L_d ([X_i, Ẋ_i] − [p1, p2])
//                               A_d = [1 h h²/2; 0 1 h; 0 0 1], B_d = [h²/2, h, 0]ᵀ,
//                               L_d = h [γ1 0; 0 γ2; γ3η1 γ3η2]
//     errors:                   e1 = X_d,i − z1,  e2 = Ẋ_d,i − z2
//     fuzzy (fuzzy-adrc only):  b1 = max(0, b'1 + Δb1(e1, e2)),  b2 = max(0, b'2 + Δb2(e1, e2))
//                               (7 triangular terms per input, 49 rules, zero-order Sugeno;
//                               evaluated as the bilinear interpolation it reduces to)
//     NLSEF:                    u_i = b1 fal(e1, θ1, δ1) + b2 fal(e2, θ2, δ2) − z3
//                               (+ Ẍ_d,i with Gains::feedforward, our extension)
//                               fal(ξ) = |ξ|^θ sgn ξ if |ξ| > δ, else ξ δ^(θ−1)
//   ladrc:   ESO with L_d placing the poles at e^{−ω_o h} (position only), b0;
//            u_i = (ω_c² (X_d,i − z1) + 2ω_c (Ẋ_d,i − z2) + Ẍ_d,i − z3) / b0
//   ctc-pd:  u = Ẍ_d + kp (X_d − X) + kd (Ẋ_d − Ẋ)
//   linearization:  v̇_d = J^#(u − J̇ v),  τ = Mr v̇_d + h,  clipped to ±torque_limit;
//                   J^# = J⁻¹ (two 2×2 solves) if σ_min ≥ ε, else Jᵀ (J Jᵀ + λ² I)⁻¹ (Cholesky)
//                   with λ² = λ_max² (1 − (σ_min/ε)²)
//   The observers are fed the task acceleration the model predicts for the torque actually
//   sent: u⁻ = J v̇_a + J̇ v, v̇_a = Mr⁻¹ (τ_clipped − h) (= J v̇_d + J̇ v when nothing clips).
//
// Agreement with the workbench: the model, the solves, the observer, fal, the fuzzy look-up and
// the laws are the workbench's own code, standard-library-only templates in this folder
// (nominal_model.h, linear_solve.h, torque_law.h, adrc_law.h, small_matrix.h) that the
// workbench instantiates on Eigen matrices of double and of its lanes. The 4×4 products,
// reductions, determinant and the damped inverse's Cholesky solve are written in the summation
// order Eigen 3.4 uses with SSE2 (small_matrix.h, linear_solve.h), and the trigonometry and
// fal's |ξ|^θ are FastSinCos and FastPower (libm-independent), so the torques are bit-for-bit
// the workbench's (tests/runtime/). Configure()'s pow/exp come from the C library, whose last
// bit may differ on another platform.
//
// Cost (bench/runtime_controller_bench.cc, one core of the 2-core reference machine): about
// 0.3 µs of CPU time per Step() for fuzzy-adrc; Step()'s object code is about 11 KB of text at
// -O2 (8 KB at -Os). sizeof(Controller) = 5688 bytes, no heap.

#include <array>

#include "adrc_runtime/adrc_law.h"
#include "adrc_runtime/gains.h"
#include "adrc_runtime/nominal_model.h"
#include "adrc_runtime/small_matrix.h"

namespace adrc_runtime {

/// Result of Configure(): kOk, or the group of the first invalid value.
enum class Status : int {
  kOk = 0,
  kNotConfigured,     ///< Configure() was never called successfully
  kBadKind,           ///< Gains::kind is not one of the four laws
  kBadSampleTime,     ///< sample_time must be finite and > 0
  kBadLinearization,  ///< dls_threshold, dls_max_damping ≥ 0 finite; torque_limit > 0
  kBadEso,            ///< γ1..γ3 > 0, η1, η2 ≥ 0 and not both 0, all finite
  kBadFeedback,       ///< b1, b2 ≥ 0; θ in (0, 1); δ > 0
  kBadFuzzy,          ///< ke, kec, shapes > 0; kb1, kb2 ≥ 0
  kBadRules,          ///< rule entries in −3…3
  kBadLadrc,          ///< ω_o, ω_c, b0 > 0
  kBadCtcPd,          ///< kp, kd ≥ 0
  kBadModel,          ///< masses, lengths, inertias, r, b, d > 0; l1, g, viscous ≥ 0
};

/// A short English description of a Status ("ok", "sample_time must be > 0", …).
const char* StatusMessage(Status status) noexcept;

/// Measured state.
struct Measurement {
  std::array<double, 5> q{};  ///< [x_c, y_c, φ, θ1, θ2] [m, m, rad, rad, rad]
  std::array<double, 4> v{};  ///< [θ̇_l, θ̇_r, θ̇1, θ̇2] [rad/s]
};

/// Desired task trajectory at the current instant.
struct Reference {
  std::array<double, 4> position{};      ///< X_d [m]
  std::array<double, 4> velocity{};      ///< Ẋ_d [m/s]
  std::array<double, 4> acceleration{};  ///< Ẍ_d [m/s²] (ladrc, ctc-pd; adrc with feedforward)
};

/// What Step() returns: the torque plus internals for logging.
struct Output {
  std::array<double, 4> torque{};  ///< τ after the limits [N·m]
  std::array<double, 4> u{};       ///< auxiliary input (desired Ẍ) [m/s²]
  /// ESO states z1, z2, z3 per channel (NaN for ctc-pd, which has no observer).
  std::array<std::array<double, 3>, 4> eso{};
  std::array<double, 4> b1{};  ///< gains used: fuzzy-corrected b1 / b'1 / kp; NaN for ladrc
  std::array<double, 4> b2{};  ///< b2 / b'2 / kd; NaN for ladrc
  double sigma_min = 0.0;      ///< σ_min(J) at the measured q [m/rad]
  bool saturated = false;      ///< a torque limit was active
};

class Controller {
 public:
  Controller() noexcept = default;

  /// Validates and precomputes everything Step() needs (the only place that calls pow/exp).
  /// On failure the controller stays (or becomes) unconfigured and Step() outputs zero torque.
  Status Configure(const Gains& gains, const ModelParams& nominal) noexcept;
  Status status() const noexcept { return status_; }
  const Gains& gains() const noexcept { return gains_; }
  const ModelParams& model() const noexcept { return model_; }

  /// Starts the observers at the first measurement: z = [X_i, Ẋ_i, 0], u⁻ = 0. Step() calls it
  /// itself if it was never called since Configure().
  void Reset(const Measurement& first) noexcept;

  /// One control period (see the file comment). Writes every field of `out`.
  void Step(const Measurement& measured, const Reference& reference, Output* out) noexcept;
  /// Convenience form returning the torque only.
  std::array<double, 4> Step(const Measurement& measured, const Reference& reference) noexcept {
    Output out;
    Step(measured, reference, &out);
    return out.torque;
  }

 private:
  // Per-channel precomputed values (adrc_law.h): L_d, b0, h; fal's (θ, δ, δ^(θ−1)); b'1, b'2
  // (adrc) or kp, kd (ladrc: ω_c², 2ω_c; ctc-pd); the fuzzy schedule. And the ESO state z.
  struct Channel : AdrcLawChannelOf<double> {
    double z[3] = {};
  };
  // The nominal model evaluated at (q, v) (nominal_model.h's PrepareLinearizationPoint).
  struct Point {
    Vector4Of<double> task_position;          // X
    Vector4Of<double> task_velocity;          // Ẋ = J v
    Matrix4Of<double> jacobian;               // J (row, column)
    Vector4Of<double> jacobian_rate_times_v;  // J̇ v
    struct {
      Matrix4Of<double> mass;  // Mr
      Vector4Of<double> bias;  // h
    } dynamics;
    double sigma_min;
  };

  void Prepare(const Measurement& m, Point* p) const noexcept;

  Gains gains_{};
  ModelParams model_{};
  ReducedDynamicsConstants<double> constants_{ModelParams{}};  // of model_, set by Reset()
  Status status_ = Status::kNotConfigured;
  bool reset_ = false;
  std::array<Channel, 4> channels_{};
  double last_u_applied_[4] = {};
};

}  // namespace adrc_runtime

#endif  // ADRC_RUNTIME_CONTROLLER_H_
