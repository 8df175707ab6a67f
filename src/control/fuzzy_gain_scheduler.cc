#include "src/control/fuzzy_gain_scheduler.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "adrc_runtime/law_coefficients.h"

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
  return adrc_runtime::FuzzyTermValue(j, shape);
}

FuzzyGainScheduler::FuzzyGainScheduler() : FuzzyGainScheduler({}, DefaultFuzzyRules()) {}

FuzzyGainScheduler::FuzzyGainScheduler(const FuzzyChannelParams& params, const FuzzyRules& rules) {
  Configure(params, rules);
}

void FuzzyGainScheduler::Configure(const FuzzyChannelParams& params, const FuzzyRules& rules) {
  params_ = params;
  rules_ = rules;
  schedule_ = adrc_runtime::MakeFuzzySchedule(params, rules.delta_b1, rules.delta_b2);
  for (std::size_t c = 0; c < centre_.size(); ++c) centre_[c] = schedule_.centre[c];
  for (int j = -3; j <= 3; ++j) singleton_[Index(j)] = TermValue(j, params.output_shape);
  for (auto* table : {&rules_.delta_b1, &rules_.delta_b2}) {
    for (auto& row : *table) {
      for (int& m : row) m = std::clamp(m, -3, 3);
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
