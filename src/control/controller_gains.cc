#include "src/control/controller_gains.h"

#include <sstream>

#include "src/common/number_format.h"
#include "src/control/extended_state_observer.h"
#include "src/control/gain_field_table.h"

namespace adrc {

std::string_view ControllerName(ControllerKind kind) {
  return kControllerNames[static_cast<std::size_t>(kind)];
}

bool ParseControllerKind(std::string_view name, ControllerKind* kind) {
  for (std::size_t i = 0; i < kControllerNames.size(); ++i) {
    if (kControllerNames[i] == name) {
      *kind = static_cast<ControllerKind>(i);
      return true;
    }
  }
  return false;
}

namespace {

// Builds "path = value: must be …" messages.
std::string Bad(const std::string& path, double value, const std::string& allowed) {
  return path + " = " + FormatNumber(value) + ": " + allowed;
}

// The message path of value i of a field: "sample_time", "linearization.torque_limit[2]",
// "adrc.eso[1].gamma2" (a per-channel field's index follows its section).
std::string MessagePath(const GainField& f, int i) {
  switch (f.layout()) {
    case GainLayout::kGlobal:
      return FieldPath(f);
    case GainLayout::kPerActuator:
      return FieldPath(f) + "[" + std::to_string(i) + "]";
    case GainLayout::kPerChannel:
      break;
  }
  return SectionPath(f.section) + "[" + std::to_string(i) + "]." + std::string(f.name);
}

// "must be > 0" from the table's range; the top-level field (sample_time) states its unit, a
// field that allows +inf (torque_limit) how JSON writes it.
std::string Allowed(const GainField& f) {
  std::string s = "must be " + GainRangeText(f.range);
  if (f.section == GainSection::kTop) s += " [" + std::string(f.unit) + "]";
  if (f.range.infinity_allowed) s += " (or null for no limit)";
  return s;
}

// The first value of the rows of `section` outside its range: for a per-channel section, on
// channel ch; for a global section, every value.
std::string ValidateSectionRanges(const ControllerConfig& c, GainSection section, int ch) {
  for (const GainField& f : kGainFields) {
    if (f.section != section) continue;
    const bool per_channel = f.layout() == GainLayout::kPerChannel;
    for (int i = per_channel ? ch : 0; i < (per_channel ? ch + 1 : f.size()); ++i) {
      const double value = FieldOf(f, c, static_cast<std::size_t>(i));
      if (!f.range.Contains(value)) return Bad(MessagePath(f, i), value, Allowed(f));
    }
  }
  return {};
}

// The discrete observer's error dynamics at `sample_time` must be stable (spectral radius < 1).
std::string ValidateEsoStability(const ControllerConfig& c, int ch) {
  const EsoGains& e = c.adrc.eso[static_cast<std::size_t>(ch)];
  const double sample_time = c.sample_time;
  const ExtendedStateObserver eso(
      ExtendedStateObserver::PaperGain(e.gamma1, e.gamma2, e.gamma3, e.eta1, e.eta2, sample_time),
      1.0, sample_time);
  const double rho = eso.ErrorSpectralRadius();
  if (rho < 1.0) return {};
  std::ostringstream os;
  os << "adrc.eso[" << ch << "] = {";
  const char* separator = "";
  for (const GainField& f : kGainFields) {
    if (f.section != GainSection::kEso) continue;
    os << separator << f.name << ": " << FormatNumber(FieldOf(f, c, static_cast<std::size_t>(ch)));
    separator = ", ";
  }
  os << "}: the discrete observer is unstable at sample_time = " << FormatNumber(sample_time)
     << " s (spectral radius " << FormatNumber(rho) << " >= 1); lower the gains or the sample time";
  return os.str();
}

// The rules that join fields of a section, after its ranges.
std::string ValidateJointRules(const ControllerConfig& c, GainSection section, int ch) {
  if (section != GainSection::kEso) return {};
  const EsoGains& e = c.adrc.eso[static_cast<std::size_t>(ch)];
  if (!(e.eta1 > 0.0 || e.eta2 > 0.0))
    return Bad("adrc.eso[" + std::to_string(ch) + "].eta2", e.eta2,
               "eta1 and eta2 cannot both be 0 (z3 would never be corrected)");
  return ValidateEsoStability(c, ch);
}

std::string ValidateRuleTable(const FuzzyRuleTable& table, const std::string& name) {
  for (std::size_t i = 0; i < 7; ++i) {
    for (std::size_t j = 0; j < 7; ++j) {
      const int v = table[i][j];
      if (v < -3 || v > 3)
        return Bad(name + "[" + std::to_string(i) + "][" + std::to_string(j) + "]", v,
                   "must be a term index in -3..3 (NB..PB)");
    }
  }
  return {};
}

}  // namespace

std::string ValidateControllerConfig(const ControllerConfig& c) {
  for (const GainSection s : {GainSection::kTop, GainSection::kLinearization}) {
    if (auto e = ValidateSectionRanges(c, s, 0); !e.empty()) return e;
  }
  for (int ch = 0; ch < kChannels; ++ch) {
    for (const GainSection s : {GainSection::kEso, GainSection::kFeedback, GainSection::kFuzzy,
                                GainSection::kLadrc, GainSection::kCtcPd}) {
      if (auto e = ValidateSectionRanges(c, s, ch); !e.empty()) return e;
      if (auto e = ValidateJointRules(c, s, ch); !e.empty()) return e;
    }
  }
  if (auto e = ValidateRuleTable(c.adrc.rules.delta_b1, "adrc.rules.delta_b1"); !e.empty())
    return e;
  return ValidateRuleTable(c.adrc.rules.delta_b2, "adrc.rules.delta_b2");
}

}  // namespace adrc
