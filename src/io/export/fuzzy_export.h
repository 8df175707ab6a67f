#pragma once
// Export of one channel's fuzzy gain scheduler (FuzzyGainScheduler) to the formats of other
// fuzzy-logic tools, so that it can be inspected and independently evaluated there:
//   FLL — fuzzylite 6 (`fuzzylite -i x.fll -of fld -d inputs.fld -o out.fld`),
//   FIS — MATLAB Fuzzy Logic Toolbox (also importable by fuzzylite with `-if fis`).
//
// Both describe the scheduler IN PHYSICAL UNITS, so that evaluating them at (e, ė) gives
// (Δb1, Δb2) = FuzzyGainScheduler::Evaluate(e, ė) up to rounding:
//   inputs   `e` on [−1/ke, 1/ke], `edot` on [−1/kec, 1/kec]; term j (NB…PB) is the triangle
//            (c_{j−1}, c_j, c_{j+1}) / k of the normalized centres c_j = sgn(j)(|j|/3)^α;
//            the edge terms are shoulders that stay at 1 beyond the range, which reproduces
//            the clamp of ê (FLL: NB/PB are `Ramp` terms and the inputs also have
//            `lock-range: true`, i.e. fuzzylite clips them to the range; FIS: NB/PB are
//            `trapmf` rising from 2e6 to 1e6 range widths beyond the range, four distinct
//            vertices as GNU Octave's fuzzy-logic-toolkit requires (a < b ≤ c < d); Octave's
//            evalfis refuses inputs outside Range, so callers clamp to it);
//   outputs  `delta_b1`, `delta_b2` with constant terms NB…PB = kb·o_m,
//            o_m = sgn(m)(|m|/3)^β; weighted-average defuzzification (zero-order Sugeno);
//   rules    49, "if e is Ti and edot is Tk then delta_b1 is R1[i][k] and delta_b2 is
//            R2[i][k]", product conjunction (FLL: AlgebraicProduct, activation General;
//            FIS: AndMethod 'prod').
// Numbers are the shortest text that reads back as the same double (FormatNumber). The engine name
// is sanitized to [A-Za-z0-9_] (other characters become '_'; empty gives "adrc_fuzzy").
// Preconditions as for FuzzyGainScheduler (ke, kec > 0, shapes > 0).

#include <string>
#include <string_view>

#include "src/control/controller_gains.h"

namespace adrc {

/// fuzzylite 6 FLL text of the scheduler (see the header comment).
std::string FuzzySystemToFll(const FuzzyChannelParams& params, const FuzzyRules& rules,
                             std::string_view engine_name);

/// MATLAB .fis text (Sugeno, trimf / shoulder trapmf, constant outputs, prod, wtaver).
std::string FuzzySystemToFis(const FuzzyChannelParams& params, const FuzzyRules& rules,
                             std::string_view engine_name);

}  // namespace adrc
