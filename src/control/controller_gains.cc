#include "src/control/controller_gains.h"

#include <cmath>
#include <sstream>

#include "src/common/number_format.h"
#include "src/control/extended_state_observer.h"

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
std::string Bad(const std::string& path, double value, const char* allowed) {
  return path + " = " + FormatNumber(value) + ": " + allowed;
}

std::string Indexed(const char* group, int channel, const char* field) {
  return std::string(group) + "[" + std::to_string(channel) + "]." + field;
}

bool Positive(double x) { return std::isfinite(x) && x > 0.0; }
bool NonNegative(double x) { return std::isfinite(x) && x >= 0.0; }
bool OpenUnit(double x) { return std::isfinite(x) && x > 0.0 && x < 1.0; }

// Each section's validator returns the first bad field's message, or "" when the section is
// valid; ValidateControllerConfig calls them in the order of the fields (per channel: eso,
// feedback, fuzzy, ladrc, ctc_pd; then the rule tables).

std::string ValidateLinearization(const FeedbackLinearizationOptions& lin) {
  if (!NonNegative(lin.dls_threshold))
    return Bad("linearization.dls_threshold", lin.dls_threshold, "must be >= 0");
  if (!NonNegative(lin.dls_max_damping))
    return Bad("linearization.dls_max_damping", lin.dls_max_damping, "must be >= 0");
  for (int i = 0; i < 4; ++i) {
    const double lim = lin.torque_limit[static_cast<std::size_t>(i)];
    if (!(lim > 0.0))  // +inf allowed (no limit)
      return Bad("linearization.torque_limit[" + std::to_string(i) + "]", lim,
                 "must be > 0 (or null for no limit)");
  }
  return {};
}

// The discrete observer's error dynamics at `sample_time` must be stable (spectral radius < 1).
std::string ValidateEsoStability(const EsoGains& e, int ch, double sample_time) {
  const ExtendedStateObserver eso(
      ExtendedStateObserver::PaperGain(e.gamma1, e.gamma2, e.gamma3, e.eta1, e.eta2, sample_time),
      1.0, sample_time);
  const double rho = eso.ErrorSpectralRadius();
  if (rho < 1.0) return {};
  std::ostringstream os;
  os << "adrc.eso[" << ch << "] = {gamma1: " << FormatNumber(e.gamma1)
     << ", gamma2: " << FormatNumber(e.gamma2) << ", gamma3: " << FormatNumber(e.gamma3)
     << ", eta1: " << FormatNumber(e.eta1) << ", eta2: " << FormatNumber(e.eta2)
     << "}: the discrete observer is unstable at sample_time = " << FormatNumber(sample_time)
     << " s (spectral radius " << FormatNumber(rho) << " >= 1); lower the gains or the sample time";
  return os.str();
}

std::string ValidateEso(const EsoGains& e, int ch, double sample_time) {
  const std::pair<const char*, double> positive[] = {
      {"gamma1", e.gamma1}, {"gamma2", e.gamma2}, {"gamma3", e.gamma3}};
  for (const auto& [name, value] : positive) {
    if (!Positive(value)) return Bad(Indexed("adrc.eso", ch, name), value, "must be > 0");
  }
  if (!NonNegative(e.eta1)) return Bad(Indexed("adrc.eso", ch, "eta1"), e.eta1, "must be >= 0");
  if (!NonNegative(e.eta2)) return Bad(Indexed("adrc.eso", ch, "eta2"), e.eta2, "must be >= 0");
  if (!(e.eta1 > 0.0 || e.eta2 > 0.0))
    return Bad(Indexed("adrc.eso", ch, "eta2"), e.eta2,
               "eta1 and eta2 cannot both be 0 (z3 would never be corrected)");
  return ValidateEsoStability(e, ch, sample_time);
}

std::string ValidateFeedback(const NonlinearFeedbackGains& f, int ch) {
  if (!NonNegative(f.b1)) return Bad(Indexed("adrc.feedback", ch, "b1"), f.b1, "must be >= 0");
  if (!NonNegative(f.b2)) return Bad(Indexed("adrc.feedback", ch, "b2"), f.b2, "must be >= 0");
  if (!OpenUnit(f.theta1))
    return Bad(Indexed("adrc.feedback", ch, "theta1"), f.theta1, "must be in (0, 1)");
  if (!OpenUnit(f.theta2))
    return Bad(Indexed("adrc.feedback", ch, "theta2"), f.theta2, "must be in (0, 1)");
  if (!Positive(f.delta1))
    return Bad(Indexed("adrc.feedback", ch, "delta1"), f.delta1, "must be > 0");
  if (!Positive(f.delta2))
    return Bad(Indexed("adrc.feedback", ch, "delta2"), f.delta2, "must be > 0");
  return {};
}

std::string ValidateFuzzy(const FuzzyChannelParams& z, int ch) {
  const std::pair<const char*, double> positive[] = {{"ke", z.ke},
                                                     {"kec", z.kec},
                                                     {"input_shape", z.input_shape},
                                                     {"output_shape", z.output_shape}};
  for (const auto& [name, value] : positive) {
    if (!Positive(value)) return Bad(Indexed("adrc.fuzzy", ch, name), value, "must be > 0");
  }
  if (!NonNegative(z.kb1)) return Bad(Indexed("adrc.fuzzy", ch, "kb1"), z.kb1, "must be >= 0");
  if (!NonNegative(z.kb2)) return Bad(Indexed("adrc.fuzzy", ch, "kb2"), z.kb2, "must be >= 0");
  return {};
}

std::string ValidateLadrc(const LadrcChannelGains& l, int ch) {
  if (!Positive(l.omega_o)) return Bad(Indexed("ladrc", ch, "omega_o"), l.omega_o, "must be > 0");
  if (!Positive(l.omega_c)) return Bad(Indexed("ladrc", ch, "omega_c"), l.omega_c, "must be > 0");
  if (!Positive(l.b0)) return Bad(Indexed("ladrc", ch, "b0"), l.b0, "must be > 0");
  return {};
}

std::string ValidateCtcPd(const CtcPdChannelGains& p, int ch) {
  if (!NonNegative(p.kp)) return Bad(Indexed("ctc_pd", ch, "kp"), p.kp, "must be >= 0");
  if (!NonNegative(p.kd)) return Bad(Indexed("ctc_pd", ch, "kd"), p.kd, "must be >= 0");
  return {};
}

// Every section of one channel, in field order.
std::string ValidateChannel(const ControllerConfig& c, int ch) {
  const auto k = static_cast<std::size_t>(ch);
  if (auto e = ValidateEso(c.adrc.eso[k], ch, c.sample_time); !e.empty()) return e;
  if (auto e = ValidateFeedback(c.adrc.feedback[k], ch); !e.empty()) return e;
  if (auto e = ValidateFuzzy(c.adrc.fuzzy[k], ch); !e.empty()) return e;
  if (auto e = ValidateLadrc(c.ladrc[k], ch); !e.empty()) return e;
  return ValidateCtcPd(c.ctc_pd[k], ch);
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
  if (!Positive(c.sample_time)) return Bad("sample_time", c.sample_time, "must be > 0 [s]");
  if (auto e = ValidateLinearization(c.linearization); !e.empty()) return e;
  for (int ch = 0; ch < kChannels; ++ch) {
    if (auto e = ValidateChannel(c, ch); !e.empty()) return e;
  }
  if (auto e = ValidateRuleTable(c.adrc.rules.delta_b1, "adrc.rules.delta_b1"); !e.empty())
    return e;
  return ValidateRuleTable(c.adrc.rules.delta_b2, "adrc.rules.delta_b2");
}

}  // namespace adrc
