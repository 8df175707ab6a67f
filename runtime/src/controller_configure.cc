// adrc_runtime::Controller::Configure(): validation and the precomputation Step() relies on
// (observer gains, fal slopes, fuzzy centres and consequent tables). Not real-time critical,
// but still noexcept and allocation-free.

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "adrc_runtime/controller.h"
#include "adrc_runtime/gain_fields.h"
#include "adrc_runtime/law_coefficients.h"

namespace adrc_runtime {

namespace {

bool Positive(double x) { return std::isfinite(x) && x > 0.0; }
bool NonNegative(double x) { return std::isfinite(x) && x >= 0.0; }

// Schur–Cohn/Jury test: all roots of z³ + a2 z² + a1 z + a0 strictly inside the unit circle.
bool CubicIsSchurStable(double a2, double a1, double a0) {
  const double p_plus = 1.0 + a2 + a1 + a0;    // p(1)
  const double p_minus = -1.0 + a2 - a1 + a0;  // p(−1)
  return p_plus > 0.0 && p_minus < 0.0 && std::abs(a0) < 1.0 &&
         std::abs(a0 * a0 - 1.0) > std::abs(a0 * a2 - a1);
}

// The discrete ESO error dynamics e ← (I − L_d C) A_d e converge (the workbench checks the
// same with an eigenvalue solver: spectral radius < 1).
bool EsoIsStable(const double L[3][2], double h) {
  const double Ad[3][3] = {{1.0, h, 0.5 * h * h}, {0.0, 1.0, h}, {0.0, 0.0, 1.0}};
  double E[3][3];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      // (I − L C)_ik with C = [1 0 0; 0 1 0]: column k < 2 subtracts L(i, k).
      double s = 0.0;
      for (int k = 0; k < 3; ++k) {
        const double m = (i == k ? 1.0 : 0.0) - (k < 2 ? L[i][k] : 0.0);
        s += m * Ad[k][j];
      }
      E[i][j] = s;
    }
  }
  const double trace = E[0][0] + E[1][1] + E[2][2];
  const double minors = E[0][0] * E[1][1] - E[0][1] * E[1][0] + E[0][0] * E[2][2] -
                        E[0][2] * E[2][0] + E[1][1] * E[2][2] - E[1][2] * E[2][1];
  const double det = E[0][0] * (E[1][1] * E[2][2] - E[1][2] * E[2][1]) -
                     E[0][1] * (E[1][0] * E[2][2] - E[1][2] * E[2][0]) +
                     E[0][2] * (E[1][0] * E[2][1] - E[1][1] * E[2][0]);
  // det(zI − E) = z³ − tr z² + minors z − det.
  return CubicIsSchurStable(-trace, minors, -det);
}

// The Status that names a section of the gain table.
Status SectionStatus(GainSection section) {
  switch (section) {
    case GainSection::kTop:
      return Status::kBadSampleTime;
    case GainSection::kLinearization:
      return Status::kBadLinearization;
    case GainSection::kEso:
      return Status::kBadEso;
    case GainSection::kFeedback:
      return Status::kBadFeedback;
    case GainSection::kFuzzy:
      return Status::kBadFuzzy;
    case GainSection::kLadrc:
      return Status::kBadLadrc;
    case GainSection::kCtcPd:
      break;
  }
  return Status::kBadCtcPd;
}

// Every value of the rows of `section` with index i (all of a global or per-actuator row) is
// in its range (gain_fields.h).
bool SectionInRange(const Gains& g, GainSection section, std::size_t i) {
  for (const GainField& f : kGainFields) {
    if (f.section != section) continue;
    if (f.layout() == GainLayout::kPerChannel) {
      if (!f.range.Contains(f.Of(g, i))) return false;
      continue;
    }
    for (int k = 0; k < f.size(); ++k) {
      if (!f.range.Contains(f.Of(g, static_cast<std::size_t>(k)))) return false;
    }
  }
  return true;
}

Status Validate(const Gains& g, const ModelParams& p) {
  const int kind = static_cast<int>(g.kind);
  if (kind < 0 || kind > 3) return Status::kBadKind;
  for (const GainSection s : {GainSection::kTop, GainSection::kLinearization}) {
    if (!SectionInRange(g, s, 0)) return SectionStatus(s);
  }
  for (std::size_t i = 0; i < 4; ++i) {
    for (const GainSection s : {GainSection::kEso, GainSection::kFeedback, GainSection::kFuzzy,
                                GainSection::kLadrc, GainSection::kCtcPd}) {
      if (!SectionInRange(g, s, i)) return SectionStatus(s);
      // The one rule that joins two fields (the observer's stability is checked by Configure).
      if (s == GainSection::kEso && !(g.eso[i].eta1 > 0.0 || g.eso[i].eta2 > 0.0))
        return Status::kBadEso;
    }
  }
  for (const RuleTable* t : {&g.rules_delta_b1, &g.rules_delta_b2}) {
    for (const auto& row : *t) {
      for (int v : row) {
        if (v < -3 || v > 3) return Status::kBadRules;
      }
    }
  }
  const double positive[] = {p.m0, p.m1, p.m2, p.l2, p.J0, p.J1, p.J2, p.r, p.b, p.d};
  for (double x : positive) {
    if (!Positive(x)) return Status::kBadModel;
  }
  if (!NonNegative(p.l1) || !NonNegative(p.g)) return Status::kBadModel;
  for (double x : p.viscous) {
    if (!NonNegative(x)) return Status::kBadModel;
  }
  return Status::kOk;
}

}  // namespace

const char* StatusMessage(Status status) noexcept {
  switch (status) {
    case Status::kOk:
      return "ok";
    case Status::kNotConfigured:
      return "not configured";
    case Status::kBadKind:
      return "unknown controller kind";
    case Status::kBadSampleTime:
      return "sample_time must be finite and > 0";
    case Status::kBadLinearization:
      return "linearization: dls_threshold and dls_max_damping must be finite and >= 0, "
             "torque_limit > 0 (+inf = no limit)";
    case Status::kBadEso:
      return "eso: gamma1..3 must be > 0, eta1, eta2 >= 0 and not both 0, and the discrete "
             "observer must be stable at this sample_time";
    case Status::kBadFeedback:
      return "feedback: b1, b2 must be >= 0, theta1, theta2 in (0, 1), delta1, delta2 > 0";
    case Status::kBadFuzzy:
      return "fuzzy: ke, kec, input_shape, output_shape must be > 0, kb1, kb2 >= 0";
    case Status::kBadRules:
      return "rules: every entry must be a term index in -3..3";
    case Status::kBadLadrc:
      return "ladrc: omega_o, omega_c, b0 must be > 0";
    case Status::kBadCtcPd:
      return "ctc_pd: kp, kd must be >= 0";
    case Status::kBadModel:
      return "model: masses, l2, inertias, r, b, d must be > 0; l1, g, viscous >= 0";
  }
  return "unknown status";
}

Status Controller::Configure(const Gains& gains, const ModelParams& nominal) noexcept {
  status_ = Status::kNotConfigured;
  reset_ = false;
  Status s = Validate(gains, nominal);
  if (s != Status::kOk) {
    status_ = s;
    return s;
  }
  const double h = gains.sample_time;
  for (std::size_t i = 0; i < 4; ++i) {
    Channel& c = channels_[i];
    c = Channel{};
    c.eso.h = h;
    switch (gains.kind) {
      case ControllerKind::kFuzzyAdrc:
      case ControllerKind::kAdrc:
        static_cast<AdrcLawChannelOf<double>&>(c) =
            MakeAdrcLawChannel(gains.eso[i], gains.feedback[i], gains.fuzzy[i],
                               gains.rules_delta_b1, gains.rules_delta_b2, h);
        if (!EsoIsStable(c.eso.gain, h)) s = Status::kBadEso;
        break;
      case ControllerKind::kLadrc: {
        const LadrcGains& l = gains.ladrc[i];
        c.eso = BandwidthEsoCoefficients(l.omega_o, l.b0, h);
        if (!EsoIsStable(c.eso.gain, h)) s = Status::kBadEso;
        c.b1 = l.omega_c * l.omega_c;
        c.b2 = 2.0 * l.omega_c;
        break;
      }
      case ControllerKind::kCtcPd:
        c.b1 = gains.ctc_pd[i].kp;
        c.b2 = gains.ctc_pd[i].kd;
        break;
    }
  }
  if (s != Status::kOk) {
    status_ = s;
    return s;
  }
  gains_ = gains;
  model_ = nominal;
  for (double& u : last_u_applied_) u = 0.0;
  status_ = Status::kOk;
  return status_;
}

}  // namespace adrc_runtime
