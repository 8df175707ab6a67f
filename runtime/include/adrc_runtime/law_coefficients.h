#pragma once
// What the laws of adrc_law.h precompute from a gain set, once per configuration: the one
// implementation, used by the runtime's Configure() and by the workbench (MakeAdrcLaw,
// FuzzyGainScheduler, ExtendedStateObserver, LinearAdrcController). Per channel, h the control
// period [s]:
//
//   paper ESO (eq. 11):  L_d = h [γ1 0; 0 γ2; γ3η1 γ3η2],  b0 = 1
//   bandwidth ESO:       β = e^{−ω_o h},  L_d = [1 − β³, 0; 3(1 − β)²(1 + β)/(2h), 0;
//                        (1 − β)³/h², 0] (the three discrete poles at β), b0 given
//   fal:                 the slope δ^(θ−1) of the linear zone
//   fuzzy schedule:      term centres c_j = sgn(j)(|j|/3)^α, singletons o_m = sgn(m)(|m|/3)^β
//                        (j, m in −3…3; the positive side computed and mirrored, so exactly
//                        antisymmetric), inverse cell widths 1/(c_{j+1} − c_j), consequents
//                        kb1 o_{R1[i][k]}, kb2 o_{R2[i][k]} (rule entries clamped to −3…3)
//
// C++17, standard library only; pow and exp from the C library.

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "adrc_runtime/adrc_law.h"
#include "adrc_runtime/gains.h"

namespace adrc_runtime {

/// sgn(j)(|j|/3)^shape for j in −3…3 (a term centre or an output singleton).
inline double FuzzyTermValue(int j, double shape) {
  if (j == 0) return 0.0;
  const double magnitude = (j == 3 || j == -3) ? 1.0 : std::pow(std::abs(j) / 3.0, shape);
  return j > 0 ? magnitude : -magnitude;
}

/// The fuzzy schedule of one channel (the header comment).
inline FuzzyScheduleOf<double> MakeFuzzySchedule(const FuzzyParams& params,
                                                 const RuleTable& rules_delta_b1,
                                                 const RuleTable& rules_delta_b2) {
  FuzzyScheduleOf<double> s;
  s.ke = params.ke;
  s.kec = params.kec;
  double singleton[7] = {};
  for (int j = 1; j <= 3; ++j) {
    const double c = FuzzyTermValue(j, params.input_shape);
    const double o = FuzzyTermValue(j, params.output_shape);
    s.centre[j + 3] = c;
    s.centre[-j + 3] = -c;
    singleton[j + 3] = o;
    singleton[-j + 3] = -o;
  }
  for (int w = 0; w < 6; ++w) s.inv_width[w] = 1.0 / (s.centre[w + 1] - s.centre[w]);
  for (std::size_t a = 0; a < 7; ++a) {
    for (std::size_t b = 0; b < 7; ++b) {
      const int m1 = std::clamp(rules_delta_b1[a][b], -3, 3);
      const int m2 = std::clamp(rules_delta_b2[a][b], -3, 3);
      s.delta_b1[7 * a + b] = params.kb1 * singleton[m1 + 3];
      s.delta_b2[7 * a + b] = params.kb2 * singleton[m2 + 3];
    }
  }
  return s;
}

/// The paper's ESO (eq. 11) discretized with period h (b0 = 1).
inline EsoCoefficientsOf<double> PaperEsoCoefficients(const EsoGains& g, double h) {
  EsoCoefficientsOf<double> c;
  c.gain[0][0] = g.gamma1 * h;
  c.gain[0][1] = 0.0 * h;
  c.gain[1][0] = 0.0 * h;
  c.gain[1][1] = g.gamma2 * h;
  c.gain[2][0] = g.gamma3 * g.eta1 * h;
  c.gain[2][1] = g.gamma3 * g.eta2 * h;
  c.b0 = 1.0;
  c.h = h;
  return c;
}

/// The bandwidth-parameterized ESO (position only) with its poles at e^{−ω_o h}.
inline EsoCoefficientsOf<double> BandwidthEsoCoefficients(double omega_o, double b0, double h) {
  EsoCoefficientsOf<double> c;
  const double beta = std::exp(-omega_o * h);
  const double a = 1.0 - beta;
  c.gain[0][0] = 1.0 - beta * beta * beta;
  c.gain[1][0] = 1.5 * a * a * (1.0 + beta) / h;
  c.gain[2][0] = a * a * a / (h * h);
  c.b0 = b0;
  c.h = h;
  return c;
}

/// One channel of the fuzzy-adrc / adrc law (StepAdrcChannel's gains).
inline AdrcLawChannelOf<double> MakeAdrcLawChannel(const EsoGains& eso,
                                                   const FeedbackGains& feedback,
                                                   const FuzzyParams& fuzzy,
                                                   const RuleTable& rules_delta_b1,
                                                   const RuleTable& rules_delta_b2, double h) {
  AdrcLawChannelOf<double> c;
  c.eso = PaperEsoCoefficients(eso, h);
  c.theta1 = feedback.theta1;
  c.delta1 = feedback.delta1;
  c.slope1 = std::pow(feedback.delta1, feedback.theta1 - 1.0);
  c.theta2 = feedback.theta2;
  c.delta2 = feedback.delta2;
  c.slope2 = std::pow(feedback.delta2, feedback.theta2 - 1.0);
  c.b1 = feedback.b1;
  c.b2 = feedback.b2;
  c.fuzzy = MakeFuzzySchedule(fuzzy, rules_delta_b1, rules_delta_b2);
  return c;
}

}  // namespace adrc_runtime
