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

}  // namespace

std::string ValidateControllerConfig(const ControllerConfig& c) {
  if (!Positive(c.sample_time)) return Bad("sample_time", c.sample_time, "must be > 0 [s]");
  const auto& lin = c.linearization;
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
  for (int ch = 0; ch < kChannels; ++ch) {
    const auto k = static_cast<std::size_t>(ch);
    const EsoGains& e = c.adrc.eso[k];
    const std::pair<const char*, double> eso_fields[] = {
        {"gamma1", e.gamma1}, {"gamma2", e.gamma2}, {"gamma3", e.gamma3}};
    for (const auto& [name, value] : eso_fields) {
      if (!Positive(value)) return Bad(Indexed("adrc.eso", ch, name), value, "must be > 0");
    }
    if (!NonNegative(e.eta1)) return Bad(Indexed("adrc.eso", ch, "eta1"), e.eta1, "must be >= 0");
    if (!NonNegative(e.eta2)) return Bad(Indexed("adrc.eso", ch, "eta2"), e.eta2, "must be >= 0");
    if (!(e.eta1 > 0.0 || e.eta2 > 0.0))
      return Bad(Indexed("adrc.eso", ch, "eta2"), e.eta2,
                 "eta1 and eta2 cannot both be 0 (z3 would never be corrected)");
    {
      const ExtendedStateObserver eso(
          ExtendedStateObserver::PaperGain(e.gamma1, e.gamma2, e.gamma3, e.eta1, e.eta2,
                                           c.sample_time),
          1.0, c.sample_time);
      const double rho = eso.ErrorSpectralRadius();
      if (!(rho < 1.0)) {
        std::ostringstream os;
        os.precision(6);
        os << "adrc.eso[" << ch << "] = {gamma1: " << e.gamma1 << ", gamma2: " << e.gamma2
           << ", gamma3: " << e.gamma3 << ", eta1: " << e.eta1 << ", eta2: " << e.eta2
           << "}: the discrete observer is unstable at sample_time = " << c.sample_time
           << " s (spectral radius " << rho << " >= 1); lower the gains or the sample time";
        return os.str();
      }
    }
    const NonlinearFeedbackGains& f = c.adrc.feedback[k];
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
    const FuzzyChannelParams& z = c.adrc.fuzzy[k];
    const std::pair<const char*, double> fuzzy_positive[] = {{"ke", z.ke},
                                                             {"kec", z.kec},
                                                             {"input_shape", z.input_shape},
                                                             {"output_shape", z.output_shape}};
    for (const auto& [name, value] : fuzzy_positive) {
      if (!Positive(value)) return Bad(Indexed("adrc.fuzzy", ch, name), value, "must be > 0");
    }
    if (!NonNegative(z.kb1)) return Bad(Indexed("adrc.fuzzy", ch, "kb1"), z.kb1, "must be >= 0");
    if (!NonNegative(z.kb2)) return Bad(Indexed("adrc.fuzzy", ch, "kb2"), z.kb2, "must be >= 0");
    const LadrcChannelGains& l = c.ladrc[k];
    if (!Positive(l.omega_o)) return Bad(Indexed("ladrc", ch, "omega_o"), l.omega_o, "must be > 0");
    if (!Positive(l.omega_c)) return Bad(Indexed("ladrc", ch, "omega_c"), l.omega_c, "must be > 0");
    if (!Positive(l.b0)) return Bad(Indexed("ladrc", ch, "b0"), l.b0, "must be > 0");
    const CtcPdChannelGains& p = c.ctc_pd[k];
    if (!NonNegative(p.kp)) return Bad(Indexed("ctc_pd", ch, "kp"), p.kp, "must be >= 0");
    if (!NonNegative(p.kd)) return Bad(Indexed("ctc_pd", ch, "kd"), p.kd, "must be >= 0");
  }
  const FuzzyRuleTable* tables[2] = {&c.adrc.rules.delta_b1, &c.adrc.rules.delta_b2};
  const char* table_names[2] = {"adrc.rules.delta_b1", "adrc.rules.delta_b2"};
  for (int t = 0; t < 2; ++t) {
    for (int i = 0; i < 7; ++i) {
      for (int j = 0; j < 7; ++j) {
        const int v = (*tables[t])[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
        if (v < -3 || v > 3)
          return Bad(std::string(table_names[t]) + "[" + std::to_string(i) + "][" +
                         std::to_string(j) + "]",
                     v, "must be a term index in -3..3 (NB..PB)");
      }
    }
  }
  return {};
}

}  // namespace adrc
