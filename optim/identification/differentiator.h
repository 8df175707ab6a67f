#pragma once
// The smoothing differentiator of the equation-error method and the filtered equations
// (docs/identification.md §2).
//
// Savitzky–Golay on the actual sample times. For an equation centred at sample k with the
// 2L + 1 samples i = k − L … k + L of one contiguous log segment, fit a polynomial of degree n
// (least squares in s = (t_i − t_k)/H, H = max |t_i − t_k|) and take its derivative at t_k:
//
//   ẋ̂_k = Σ_i d_i x_i,    d_i = (e₁ᵀ (ΦᵀΦ)⁻¹ φ(s_i)) / H,   φ(s) = (1, s, …, sⁿ)
//
// which is exact for polynomials up to degree n, so Σ d_i = 0 and Σ d_i t_i = 1 for any time
// steps (irregular steps are handled exactly). By summation by parts
//
//   ẋ̂_k = Σ_{j=k−L}^{k+L−1} w_j a_j,   a_j = (x_{j+1} − x_j)/(t_{j+1} − t_j),
//   w_j = −(Σ_{i≤j} d_i)(t_{j+1} − t_j),   Σ_j w_j = 1:
//
// the derivative estimate is a weighted mean of the interval mean rates a_j, and since
// x_{j+1} − x_j = ∫ ẋ dt over the interval exactly, v̇ is estimated as the w-weighted mean of v̇
// over the window (for n = 2 the weights form a parabola: a smooth, zero-phase low-pass).
// The identifier applies the same kernel to the whole equation of motion, evaluated on each
// interval by the midpoint rule (identification_model.h):
//
//   Σ_j w_j [Mr(q_j) a_j + h(q_j, v_j) − J_aᵀ(q_j) F_j] + F_c ⊙ Σ_j w_j tanh(v_j/v_ε) = Σ_j w_j τ_j
//
// so the filter introduces no approximation beyond O(Δt²) per interval, whatever the window
// length: a long window suppresses measurement noise (the noise of a_j enters as the
// Savitzky–Golay derivative of the noise, variance ∝ σ_v² / (Δt² L³)) without distorting the
// dynamics. τ_j, F_j are the inputs on interval j: the values logged at t_j under a zero-order
// hold (the logged command is held until the next row, as the simulator and most digital
// controllers do) or the mean of both ends for sampled (linearly interpolated) inputs.
//
// Angles φ, θ1, θ2 are unwrapped (±2π jumps between consecutive rows removed) first.
//
// Equations are formed every `stride` samples; the default stride is the window length 2L + 1,
// so that consecutive windows are disjoint and the equation errors due to white measurement
// noise are independent — the condition under which the least-squares covariance
// σ̂² (JᵀJ)⁻¹ is honest (Gautier's "parallel decimation"). A smaller stride uses overlapping
// windows (more equations, correlated errors: the reported standard deviations are then too
// small by up to √(window/stride); the report says so).

#include <array>
#include <cstddef>
#include <vector>

#include "optim/identification/identification_log.h"
#include "optim/identification/identification_model.h"

namespace adrc {

enum class InputHold { kZeroOrderHold, kLinear };

struct DifferentiatorOptions {
  double window = 0.1;  ///< window length [s]: L = round(window / (2 × median step))
  int order = 2;        ///< polynomial degree n (1 … 4)
  int stride = 0;       ///< samples between equations; 0 = the window length (disjoint windows)
  InputHold hold = InputHold::kZeroOrderHold;
};

struct EquationSampleSet {
  EquationData data;   ///< intervals, weights and the equations
  int half_width = 0;  ///< L
  int stride = 0;
  double window_seconds = 0.0;  ///< (2L) × median step
  bool unwrapped = false;       ///< some angle had a ±2π jump removed
  /// Estimated white measurement-noise standard deviation of φ, θ1, θ2, θ̇_l, θ̇_r, θ̇1, θ̇2 (from
  /// the second differences of the samples, robust: 1.4826 · median |Δ²x| / √6).
  std::array<double, 7> noise_std{};
  /// Mean noise gains of the kernel: white noise of standard deviation σ on v gives σ ×
  /// value_noise_gain on v̄ and σ × derivative_noise_gain on v̇.
  double value_noise_gain = 0.0;
  double derivative_noise_gain = 0.0;
};

/// Builds the equations. Throws InputError when no segment is long enough for one window.
EquationSampleSet BuildEquationSamples(const IdentificationLog& log,
                                       const DifferentiatorOptions& options,
                                       double coulomb_velocity = 0.01);

/// Unwrapped copy of the angles q_phi, q_theta1, q_theta2 of every sample (segment by segment).
std::vector<Vec5<double>> UnwrappedConfigurations(const IdentificationLog& log, bool* unwrapped);

/// The derivative weights d_i (size 2L + 1) of the fit centred at `times[L]`; also the
/// smoothing weights s_i (the fitted value at the centre) when `smooth` is not null.
void SavitzkyGolayWeights(const double* times, int half_width, int order, double* d,
                          double* smooth);

}  // namespace adrc
