#ifndef ADRC_RUNTIME_GAIN_FIELDS_H_
#define ADRC_RUNTIME_GAIN_FIELDS_H_
// adrc_runtime: the one table of the numeric gain fields of Gains (gains.h).
//
// One row per numeric field, in the order of Gains' members:
//
//   section        fields                                        layout        range
//   (top)          sample_time                                   global        > 0
//   linearization  dls_threshold dls_max_damping                 global        >= 0
//                  torque_limit                                  per actuator  > 0, +inf = none
//   eso            gamma1 gamma2 gamma3 | eta1 eta2              per channel   > 0 | >= 0
//   feedback       b1 b2 | theta1 delta1 theta2 delta2           per channel   >= 0 | (0,1), > 0
//   fuzzy          ke kec | kb1 kb2 | input_shape output_shape   per channel   > 0 | >= 0 | > 0
//   ladrc          omega_o omega_c b0                            per channel   > 0
//   ctc_pd         kp kd                                         per channel   >= 0
//
// A field's name is its member in Gains (and in the workbench's ControllerConfig, whose gain
// structs are these), its key in the workbench's JSON, and the last part of its ROS 2 parameter
// name. Every reader, writer, validator and converter of gains iterates this table instead of
// naming the fields: Controller::Configure() checks the ranges, the workbench
// (src/control/gain_field_table.h) adds the JSON paths and reads, writes, validates, tunes and
// exports by it. The rules that join fields (eta1 and eta2 not both 0, a stable discrete
// observer) are written where they are checked.
//
// C++17, standard library only; everything here is constexpr.

#include <array>
#include <cstddef>
#include <limits>
#include <string_view>

#include "adrc_runtime/gains.h"

namespace adrc_runtime {

/// Where a field lives in Gains, in the order of Gains' members (and of every check).
enum class GainSection : int {
  kTop,            ///< a member of Gains itself (sample_time)
  kLinearization,  ///< Gains::linearization
  kEso,            ///< Gains::eso[channel]
  kFeedback,       ///< Gains::feedback[channel]
  kFuzzy,          ///< Gains::fuzzy[channel]
  kLadrc,          ///< Gains::ladrc[channel]
  kCtcPd,          ///< Gains::ctc_pd[channel]
};
inline constexpr int kNumGainSections = 7;

/// The member of Gains that holds a section ("" for kTop): "linearization", "eso", ….
constexpr std::string_view GainSectionMember(GainSection section) {
  constexpr std::array<std::string_view, kNumGainSections> kMembers = {
      "", "linearization", "eso", "feedback", "fuzzy", "ladrc", "ctc_pd"};
  return kMembers[static_cast<std::size_t>(section)];
}

/// How many values a field has and what indexes them.
enum class GainLayout : int {
  kGlobal,       ///< one value
  kPerChannel,   ///< one per task channel [x_a, y_a, x_c, y_c]
  kPerActuator,  ///< one per actuator [τ_l, τ_r, τ1, τ2] (torque_limit)
};

/// The allowed values of a field: the interval from lo to hi, each end open or closed, and
/// finite unless `infinity_allowed` (torque_limit: +infinity is "no limit"). NaN is never
/// allowed.
struct GainRange {
  double lo = 0.0;
  double hi = std::numeric_limits<double>::infinity();
  bool lo_closed = false;
  bool hi_closed = true;
  bool infinity_allowed = false;

  constexpr bool Contains(double x) const {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    if (!(x == x) || x == -kInf || (x == kInf && !infinity_allowed)) return false;  // NaN, ±inf
    const bool above = lo_closed ? x >= lo : x > lo;
    const bool below = hi_closed ? x <= hi : x < hi;
    return above && below;
  }
};

inline constexpr GainRange kPositiveGain = {};                                ///< > 0
inline constexpr GainRange kNonNegativeGain = {0.0, kPositiveGain.hi, true};  ///< >= 0
inline constexpr GainRange kOpenUnitGain = {0.0, 1.0, false, false};          ///< in (0, 1)
/// > 0, +infinity allowed (no limit).
inline constexpr GainRange kPositiveOrInfinityGain = {0.0, kPositiveGain.hi, false, true, true};

/// References to the members of a gain set the table addresses, named as Gains' members: of
/// Gains itself (GainRefsOf), or of a struct that arranges the same members differently (the
/// workbench's ControllerConfig keeps the ADRC sections under `.adrc`).
struct GainRefs {
  double& sample_time;
  Linearization& linearization;
  std::array<EsoGains, kChannels>& eso;
  std::array<FeedbackGains, kChannels>& feedback;
  std::array<FuzzyParams, kChannels>& fuzzy;
  std::array<LadrcGains, kChannels>& ladrc;
  std::array<CtcPdGains, kChannels>& ctc_pd;
};

constexpr GainRefs GainRefsOf(Gains& g) {
  return {g.sample_time, g.linearization, g.eso, g.feedback, g.fuzzy, g.ladrc, g.ctc_pd};
}

/// One row of the table: what the field is and where its value lives. Exactly one of the
/// member pointers is set, except for the one kTop field (sample_time), which has none.
struct GainField {
  std::string_view name;  ///< member, JSON key: "gamma1"
  GainSection section;
  std::string_view unit;  ///< ASCII SI unit: "1/s^2", "N m"; "-" dimensionless
  GainRange range;
  std::string_view doc;  ///< one line with the unit, as the exports write it
  double Linearization::*linearization = nullptr;
  std::array<double, 4> Linearization::*linearization_array = nullptr;
  double EsoGains::*eso = nullptr;
  double FeedbackGains::*feedback = nullptr;
  double FuzzyParams::*fuzzy = nullptr;
  double LadrcGains::*ladrc = nullptr;
  double CtcPdGains::*ctc_pd = nullptr;

  constexpr GainLayout layout() const {
    if (section == GainSection::kTop || linearization != nullptr) return GainLayout::kGlobal;
    if (linearization_array != nullptr) return GainLayout::kPerActuator;
    return GainLayout::kPerChannel;
  }
  /// 1 for a global field, else 4 (channels or actuators).
  constexpr int size() const { return layout() == GainLayout::kGlobal ? 1 : kChannels; }

  /// The value with index i (channel or actuator; ignored for a global field).
  constexpr double& Of(const GainRefs& g, std::size_t i) const {
    switch (section) {
      case GainSection::kTop:
        return g.sample_time;
      case GainSection::kLinearization:
        return linearization != nullptr ? g.linearization.*linearization
                                        : (g.linearization.*linearization_array)[i];
      case GainSection::kEso:
        return g.eso[i].*eso;
      case GainSection::kFeedback:
        return g.feedback[i].*feedback;
      case GainSection::kFuzzy:
        return g.fuzzy[i].*fuzzy;
      case GainSection::kLadrc:
        return g.ladrc[i].*ladrc;
      case GainSection::kCtcPd:
        break;
    }
    return g.ctc_pd[i].*ctc_pd;
  }
  constexpr double& Of(Gains& g, std::size_t i) const { return Of(GainRefsOf(g), i); }
  constexpr double Of(const Gains& g, std::size_t i) const {
    return Of(const_cast<Gains&>(g), i);  // NOLINT: read only
  }
};

inline constexpr int kNumGainFields = 26;

namespace gain_fields_detail {

constexpr std::array<GainField, kNumGainFields> MakeTable() {
  using S = GainSection;
  auto lin = [](double Linearization::*m, std::string_view name, std::string_view unit,
                std::string_view doc) {
    GainField f{name, S::kLinearization, unit, kNonNegativeGain, doc};
    f.linearization = m;
    return f;
  };
  auto eso = [](double EsoGains::*m, std::string_view name, std::string_view unit, GainRange range,
                std::string_view doc) {
    GainField f{name, S::kEso, unit, range, doc};
    f.eso = m;
    return f;
  };
  auto fb = [](double FeedbackGains::*m, std::string_view name, std::string_view unit,
               GainRange range, std::string_view doc) {
    GainField f{name, S::kFeedback, unit, range, doc};
    f.feedback = m;
    return f;
  };
  auto fz = [](double FuzzyParams::*m, std::string_view name, std::string_view unit,
               GainRange range, std::string_view doc) {
    GainField f{name, S::kFuzzy, unit, range, doc};
    f.fuzzy = m;
    return f;
  };
  auto la = [](double LadrcGains::*m, std::string_view name, std::string_view unit,
               std::string_view doc) {
    GainField f{name, S::kLadrc, unit, kPositiveGain, doc};
    f.ladrc = m;
    return f;
  };
  auto pd = [](double CtcPdGains::*m, std::string_view name, std::string_view unit,
               std::string_view doc) {
    GainField f{name, S::kCtcPd, unit, kNonNegativeGain, doc};
    f.ctc_pd = m;
    return f;
  };
  GainField torque_limit{"torque_limit", S::kLinearization, "N m", kPositiveOrInfinityGain,
                         "[N*m] |tau_i| limit for [tau_l, tau_r, tau_1, tau_2]; .inf = no limit"};
  torque_limit.linearization_array = &Linearization::torque_limit;
  using E = EsoGains;
  using F = FeedbackGains;
  using Z = FuzzyParams;
  using L = LadrcGains;
  using P = CtcPdGains;
  // clang-format off
  return {{
      {"sample_time", S::kTop, "s", kPositiveGain, "[s] control period h (call the controller every h)"},
      lin(&Linearization::dls_threshold, "dls_threshold", "m/rad",
          "[m/rad] epsilon: damped least squares below this smallest singular value of J"),
      lin(&Linearization::dls_max_damping, "dls_max_damping", "m/rad",
          "[m/rad] lambda_max: damping at sigma_min(J) = 0"),
      torque_limit,
      eso(&E::gamma1, "gamma1", "1/s",   kPositiveGain,    "[1/s] ESO gain gamma1 (eq. 11)"),
      eso(&E::gamma2, "gamma2", "1/s",   kPositiveGain,    "[1/s] ESO gain gamma2"),
      eso(&E::gamma3, "gamma3", "1/s^2", kPositiveGain,    "[1/s^2] ESO gain gamma3"),
      eso(&E::eta1,   "eta1",   "1/s",   kNonNegativeGain, "[1/s] ESO gain eta1"),
      eso(&E::eta2,   "eta2",   "-",     kNonNegativeGain, "[-] ESO gain eta2"),
      fb(&F::b1,     "b1",     "m^(1-theta1)/s^2",          kNonNegativeGain,
         "b'1, proportional gain of the NLSEF (eq. 12)"),
      fb(&F::b2,     "b2",     "m^(1-theta2)/s^(2-theta2)", kNonNegativeGain,
         "b'2, derivative gain of the NLSEF"),
      fb(&F::theta1, "theta1", "-",   kOpenUnitGain, "[-] fal exponent of e1, in (0, 1)"),
      fb(&F::delta1, "delta1", "m",   kPositiveGain,  "[m] fal linear zone of e1"),
      fb(&F::theta2, "theta2", "-",   kOpenUnitGain, "[-] fal exponent of e2, in (0, 1)"),
      fb(&F::delta2, "delta2", "m/s", kPositiveGain,  "[m/s] fal linear zone of e2"),
      fz(&Z::ke,  "ke",  "1/m", kPositiveGain, "[1/m] fuzzy input scale of e1 (eq. 14)"),
      fz(&Z::kec, "kec", "s/m", kPositiveGain, "[s/m] fuzzy input scale of e2"),
      fz(&Z::kb1, "kb1", "as b1", kNonNegativeGain, "output scale of delta b1 (same unit as b1)"),
      fz(&Z::kb2, "kb2", "as b2", kNonNegativeGain, "output scale of delta b2 (same unit as b2)"),
      fz(&Z::input_shape,  "input_shape",  "-", kPositiveGain,
         "[-] alpha: input term centres sgn(j)(|j|/3)^alpha"),
      fz(&Z::output_shape, "output_shape", "-", kPositiveGain,
         "[-] beta: output singletons sgn(m)(|m|/3)^beta"),
      la(&L::omega_o, "omega_o", "rad/s", "[rad/s] LADRC observer bandwidth"),
      la(&L::omega_c, "omega_c", "rad/s", "[rad/s] LADRC controller bandwidth"),
      la(&L::b0,      "b0",      "-",     "[-] LADRC input gain estimate"),
      pd(&P::kp, "kp", "1/s^2", "[1/s^2] computed-torque proportional gain"),
      pd(&P::kd, "kd", "1/s",   "[1/s] computed-torque derivative gain"),
  }};
  // clang-format on
}

}  // namespace gain_fields_detail

/// The table, in the order above.
inline constexpr std::array<GainField, kNumGainFields> kGainFields =
    gain_fields_detail::MakeTable();

/// The number of doubles the rows of `section` hold (a per-channel row counts once: the
/// doubles of one channel's struct).
constexpr std::size_t GainSectionDoubles(GainSection section) {
  std::size_t n = 0;
  for (const GainField& f : kGainFields) {
    if (f.section != section) continue;
    n += f.layout() == GainLayout::kPerActuator ? static_cast<std::size_t>(kChannels) : 1u;
  }
  return n;
}

// No numeric field outside the table: each struct is exactly the doubles of its rows.
static_assert(sizeof(Linearization) ==
                  GainSectionDoubles(GainSection::kLinearization) * sizeof(double),
              "a member of Linearization is missing from kGainFields");
static_assert(sizeof(EsoGains) == GainSectionDoubles(GainSection::kEso) * sizeof(double),
              "a member of EsoGains is missing from kGainFields");
static_assert(sizeof(FeedbackGains) == GainSectionDoubles(GainSection::kFeedback) * sizeof(double),
              "a member of FeedbackGains is missing from kGainFields");
static_assert(sizeof(FuzzyParams) == GainSectionDoubles(GainSection::kFuzzy) * sizeof(double),
              "a member of FuzzyParams is missing from kGainFields");
static_assert(sizeof(LadrcGains) == GainSectionDoubles(GainSection::kLadrc) * sizeof(double),
              "a member of LadrcGains is missing from kGainFields");
static_assert(sizeof(CtcPdGains) == GainSectionDoubles(GainSection::kCtcPd) * sizeof(double),
              "a member of CtcPdGains is missing from kGainFields");
static_assert(GainSectionDoubles(GainSection::kTop) == 1,
              "Gains has one numeric member: sample_time");

namespace gain_fields_detail {

// True when no two rows (and indices) address the same value: each written a distinct number,
// each reads its own back. With the size checks above, every member is exactly one row.
constexpr bool EveryRowHasItsOwnMember() {
  Gains g{};
  double id = 1.0;
  for (const GainField& f : kGainFields) {
    for (int i = 0; i < f.size(); ++i) f.Of(g, static_cast<std::size_t>(i)) = id++;
  }
  id = 1.0;
  for (const GainField& f : kGainFields) {
    for (int i = 0; i < f.size(); ++i) {
      if (f.Of(g, static_cast<std::size_t>(i)) != id++) return false;
    }
  }
  return true;
}

}  // namespace gain_fields_detail

static_assert(gain_fields_detail::EveryRowHasItsOwnMember(),
              "two rows of kGainFields address the same member");

/// Copies every field of the table from `from` to `to` (the non-numeric members, kind,
/// feedforward and the rule tables, are not rows and are not copied).
constexpr void CopyGainFields(const GainRefs& from, const GainRefs& to) {
  for (const GainField& f : kGainFields) {
    for (int i = 0; i < f.size(); ++i) {
      const auto k = static_cast<std::size_t>(i);
      f.Of(to, k) = f.Of(from, k);
    }
  }
}

}  // namespace adrc_runtime

#endif  // ADRC_RUNTIME_GAIN_FIELDS_H_
