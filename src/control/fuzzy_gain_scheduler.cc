#include "src/control/fuzzy_gain_scheduler.h"

#include <cmath>
#include <cstddef>

namespace adrc {

namespace {

// Term shorthands for the tables below (NB happens not to be used by the defaults).
[[maybe_unused]] constexpr int NB = -3;
constexpr int NM = -2, NS = -1, ZO = 0, PS = 1, PM = 2, PB = 3;

std::size_t Index(int term) { return static_cast<std::size_t>(term + 3); }

}  // namespace

// Rows e = NB…PB, columns ė = NB…PB. The reasoning is in docs/fuzzy-rules.md; both tables are
// even (R[6 − i][6 − k] = R[i][k]) and zero at (ZO, ZO).
FuzzyRules DefaultFuzzyRules() {
  FuzzyRules rules;
  rules.delta_b1 = {{
      // ė:  NB  NM  NS  ZO  PS  PM  PB
      {{PB, PB, PB, PB, PM, PS, ZO}},  // e = NB
      {{PB, PB, PM, PM, PS, ZO, NS}},  // e = NM
      {{PM, PS, PS, ZO, NS, NS, NM}},  // e = NS
      {{ZO, ZO, ZO, ZO, ZO, ZO, ZO}},  // e = ZO
      {{NM, NS, NS, ZO, PS, PS, PM}},  // e = PS
      {{NS, ZO, PS, PM, PM, PB, PB}},  // e = PM
      {{ZO, PS, PM, PB, PB, PB, PB}},  // e = PB
  }};
  rules.delta_b2 = {{
      // ė:  NB  NM  NS  ZO  PS  PM  PB
      {{ZO, NS, NS, NM, NS, ZO, PS}},  // e = NB
      {{ZO, ZO, NS, NS, ZO, PS, PM}},  // e = NM
      {{PS, PS, ZO, ZO, PS, PM, PB}},  // e = NS
      {{PM, PS, ZO, ZO, ZO, PS, PM}},  // e = ZO
      {{PB, PM, PS, ZO, ZO, PS, PS}},  // e = PS
      {{PM, PS, ZO, NS, NS, ZO, ZO}},  // e = PM
      {{PS, ZO, NS, NM, NS, NS, ZO}},  // e = PB
  }};
  return rules;
}

double FuzzyGainScheduler::TermValue(int j, double shape) {
  if (j == 0) return 0.0;
  const double magnitude = (j == 3 || j == -3) ? 1.0 : std::pow(std::abs(j) / 3.0, shape);
  return j > 0 ? magnitude : -magnitude;
}

FuzzyGainScheduler::FuzzyGainScheduler() : FuzzyGainScheduler({}, DefaultFuzzyRules()) {}

FuzzyGainScheduler::FuzzyGainScheduler(const FuzzyChannelParams& params, const FuzzyRules& rules) {
  Configure(params, rules);
}

void FuzzyGainScheduler::Configure(const FuzzyChannelParams& params, const FuzzyRules& rules) {
  params_ = params;
  rules_ = rules;
  schedule_.ke = params.ke;
  schedule_.kec = params.kec;
  // Positive side computed once and mirrored, so the centres are exactly antisymmetric.
  centre_[Index(0)] = 0.0;
  singleton_[Index(0)] = 0.0;
  for (int j = 1; j <= 3; ++j) {
    const double c = TermValue(j, params.input_shape);
    const double o = TermValue(j, params.output_shape);
    centre_[Index(j)] = c;
    centre_[Index(-j)] = -c;
    singleton_[Index(j)] = o;
    singleton_[Index(-j)] = -o;
  }
  for (std::size_t c = 0; c < centre_.size(); ++c) schedule_.centre[c] = centre_[c];
  for (std::size_t c = 0; c + 1 < centre_.size(); ++c) {
    schedule_.inv_width[c] = 1.0 / (centre_[c + 1] - centre_[c]);
  }
  for (std::size_t i = 0; i < 7; ++i) {
    for (std::size_t k = 0; k < 7; ++k) {
      const int m1 = std::clamp(rules.delta_b1[i][k], -3, 3);
      const int m2 = std::clamp(rules.delta_b2[i][k], -3, 3);
      rules_.delta_b1[i][k] = m1;
      rules_.delta_b2[i][k] = m2;
      schedule_.delta_b1[7 * i + k] = params.kb1 * singleton_[Index(m1)];
      schedule_.delta_b2[7 * i + k] = params.kb2 * singleton_[Index(m2)];
    }
  }
}

std::array<double, 7> FuzzyGainScheduler::Memberships(double x) const {
  std::array<double, 7> mu{};
  x = std::clamp(x, -1.0, 1.0);
  const int c = adrc_runtime::FuzzyCellIndexOf(schedule_, x);
  const double u = (x - centre_[static_cast<std::size_t>(c)]) * schedule_.inv_width[c];
  mu[static_cast<std::size_t>(c)] = 1.0 - u;
  mu[static_cast<std::size_t>(c) + 1] = u;
  return mu;
}

}  // namespace adrc
