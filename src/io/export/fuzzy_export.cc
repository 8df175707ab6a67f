#include "src/io/export/fuzzy_export.h"

#include <cmath>
#include <cstddef>

#include "src/common/number_format.h"
#include "src/control/fuzzy_gain_scheduler.h"

namespace adrc {

namespace {

// The shortest decimal text that reads back as the same double.
std::string Num(double x) { return FormatNumber(x); }

std::string SanitizedName(std::string_view name) {
  std::string out;
  for (const char c : name) {
    const bool ok =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    out += ok ? c : '_';
  }
  return out.empty() ? "adrc_fuzzy" : out;
}

// Output range [−|kb|, |kb|], or [−1, 1] when kb = 0 (tools reject an empty range).
double OutputHalfRange(double kb) { return kb == 0.0 ? 1.0 : std::abs(kb); }

// Physical term vertices of one input: centre_j / scale.
struct InputVariable {
  const char* name;
  const char* description;
  double scale;
};

std::array<double, 7> PhysicalCentres(const FuzzyGainScheduler& s, double scale) {
  std::array<double, 7> c{};
  for (std::size_t j = 0; j < 7; ++j) c[j] = s.centres()[j] / scale;
  return c;
}

const std::string& TermName(int term) {
  static const std::array<std::string, 7> names = [] {
    std::array<std::string, 7> n;
    for (std::size_t j = 0; j < 7; ++j) n[j] = std::string(kFuzzyTermNames[j]);
    return n;
  }();
  return names[static_cast<std::size_t>(term + 3)];
}

}  // namespace

std::string FuzzySystemToFll(const FuzzyChannelParams& params, const FuzzyRules& rules,
                             std::string_view engine_name) {
  const FuzzyGainScheduler scheduler(params, rules);
  const FuzzyRules& r = scheduler.rules();
  std::string s;
  s += "Engine: " + SanitizedName(engine_name) + "\n";
  s += "description: adrc fuzzy gain scheduler (paper eq. 14), physical units; "
       "input_shape = " +
       Num(params.input_shape) + ", output_shape = " + Num(params.output_shape) + "\n";
  const InputVariable inputs[2] = {{"e", "position error e1 [m]", params.ke},
                                   {"edot", "velocity error e2 [m/s]", params.kec}};
  for (const InputVariable& in : inputs) {
    const std::array<double, 7> c = PhysicalCentres(scheduler, in.scale);
    s += std::string("InputVariable: ") + in.name + "\n";
    s += std::string("  description: ") + in.description + "\n";
    s += "  enabled: true\n";
    s += "  range: " + Num(c[0]) + " " + Num(c[6]) + "\n";
    s += "  lock-range: true\n";
    // Shoulders as ramps: 1 beyond the outer centre, 0 from the neighbouring centre on.
    s += "  term: NB Ramp " + Num(c[1]) + " " + Num(c[0]) + "\n";
    for (std::size_t j = 1; j < 6; ++j) {
      s += "  term: " + std::string(kFuzzyTermNames[j]) + " Triangle " + Num(c[j - 1]) + " " +
           Num(c[j]) + " " + Num(c[j + 1]) + "\n";
    }
    s += "  term: PB Ramp " + Num(c[5]) + " " + Num(c[6]) + "\n";
  }
  const char* output_names[2] = {"delta_b1", "delta_b2"};
  const char* output_descriptions[2] = {"correction of the proportional gain b1",
                                        "correction of the derivative gain b2"};
  const double kb[2] = {params.kb1, params.kb2};
  for (int o = 0; o < 2; ++o) {
    const double half = OutputHalfRange(kb[o]);
    s += std::string("OutputVariable: ") + output_names[o] + "\n";
    s += std::string("  description: ") + output_descriptions[o] + "\n";
    s += "  enabled: true\n";
    s += "  range: " + Num(-half) + " " + Num(half) + "\n";
    s += "  lock-range: false\n";
    s += "  aggregation: none\n";
    s += "  defuzzifier: WeightedAverage TakagiSugeno\n";
    s += "  default: nan\n";
    s += "  lock-previous: false\n";
    for (std::size_t m = 0; m < 7; ++m) {
      s += "  term: " + std::string(kFuzzyTermNames[m]) + " Constant " +
           Num(kb[o] * scheduler.singletons()[m]) + "\n";
    }
  }
  s += "RuleBlock: rules\n";
  s += "  enabled: true\n";
  s += "  conjunction: AlgebraicProduct\n";
  s += "  disjunction: none\n";
  s += "  implication: AlgebraicProduct\n";
  s += "  activation: General\n";
  for (std::size_t i = 0; i < 7; ++i) {
    for (std::size_t k = 0; k < 7; ++k) {
      s += "  rule: if e is " + std::string(kFuzzyTermNames[i]) + " and edot is " +
           std::string(kFuzzyTermNames[k]) + " then delta_b1 is " + TermName(r.delta_b1[i][k]) +
           " and delta_b2 is " + TermName(r.delta_b2[i][k]) + "\n";
    }
  }
  return s;
}

std::string FuzzySystemToFis(const FuzzyChannelParams& params, const FuzzyRules& rules,
                             std::string_view engine_name) {
  const FuzzyGainScheduler scheduler(params, rules);
  const FuzzyRules& r = scheduler.rules();
  std::string s;
  s += "[System]\n";
  s += "Name='" + SanitizedName(engine_name) + "'\n";
  s += "Type='sugeno'\n";
  s += "Version=2.0\n";
  s += "NumInputs=2\n";
  s += "NumOutputs=2\n";
  s += "NumRules=49\n";
  s += "AndMethod='prod'\n";
  s += "OrMethod='probor'\n";
  s += "ImpMethod='prod'\n";
  s += "AggMethod='sum'\n";
  s += "DefuzzMethod='wtaver'\n";
  const InputVariable inputs[2] = {{"e", "", params.ke}, {"edot", "", params.kec}};
  for (int n = 0; n < 2; ++n) {
    const std::array<double, 7> c = PhysicalCentres(scheduler, inputs[n].scale);
    // Shoulders with four distinct vertices (Octave's trapmf refuses a == b or c == d): the
    // membership rises from 2e6 to 1e6 range widths beyond the range and is 1 from there to
    // the outer centre, so it is the same on the whole range as a true shoulder.
    const double far = 1e6 * (c[6] - c[0]);
    s += "\n[Input" + std::to_string(n + 1) + "]\n";
    s += std::string("Name='") + inputs[n].name + "'\n";
    s += "Range=[" + Num(c[0]) + " " + Num(c[6]) + "]\n";
    s += "NumMFs=7\n";
    s += "MF1='NB':'trapmf',[" + Num(c[0] - 2 * far) + " " + Num(c[0] - far) + " " + Num(c[0]) +
         " " + Num(c[1]) + "]\n";
    for (std::size_t j = 1; j < 6; ++j) {
      s += "MF" + std::to_string(j + 1) + "='" + std::string(kFuzzyTermNames[j]) + "':'trimf',[" +
           Num(c[j - 1]) + " " + Num(c[j]) + " " + Num(c[j + 1]) + "]\n";
    }
    s += "MF7='PB':'trapmf',[" + Num(c[5]) + " " + Num(c[6]) + " " + Num(c[6] + far) + " " +
         Num(c[6] + 2 * far) + "]\n";
  }
  const char* output_names[2] = {"delta_b1", "delta_b2"};
  const double kb[2] = {params.kb1, params.kb2};
  for (int o = 0; o < 2; ++o) {
    const double half = OutputHalfRange(kb[o]);
    s += "\n[Output" + std::to_string(o + 1) + "]\n";
    s += std::string("Name='") + output_names[o] + "'\n";
    s += "Range=[" + Num(-half) + " " + Num(half) + "]\n";
    s += "NumMFs=7\n";
    for (std::size_t m = 0; m < 7; ++m) {
      s += "MF" + std::to_string(m + 1) + "='" + std::string(kFuzzyTermNames[m]) +
           "':'constant',[" + Num(kb[o] * scheduler.singletons()[m]) + "]\n";
    }
  }
  s += "\n[Rules]\n";
  for (std::size_t i = 0; i < 7; ++i) {
    for (std::size_t k = 0; k < 7; ++k) {
      s += std::to_string(i + 1) + " " + std::to_string(k + 1) + ", " +
           std::to_string(r.delta_b1[i][k] + 4) + " " + std::to_string(r.delta_b2[i][k] + 4) +
           " (1) : 1\n";
    }
  }
  return s;
}

}  // namespace adrc
