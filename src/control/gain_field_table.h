#pragma once
// The one table of the controller's numeric gain fields, as the workbench uses it: the runtime's
// table (adrc_runtime/gain_fields.h: name, section, unit, range, layout, member pointers on the
// one set of gain structs) with where each field sits in the controller JSON object.
//
//   JSON path (under $.controller)     fields                            layout
//   sample_time                        (the field itself)                global
//   linearization.<name>               dls_threshold dls_max_damping     global
//                                      torque_limit (the plant's now)    per actuator
//   adrc.eso.<name>                    gamma1 … eta2                     per channel
//   adrc.feedback.<name>               b1 … delta2                       per channel
//   adrc.fuzzy.<name>                  ke … output_shape                 per channel
//   ladrc.<name>, ctc_pd.<name>        omega_o omega_c b0, kp kd         per channel
//
// The table drives the controller JSON reader and writer (src/io), ValidateControllerConfig,
// the tuner's parameter names (optim/tuner/search_space.cc: "adrc.eso.gamma1"), the exports
// (src/io/gain_export*) and ToRuntimeGains (runtime_controller_adapter.cc). A per-channel field
// is written in JSON as one number (every channel) or 4, in channel order.

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include "adrc_runtime/gain_fields.h"
#include "src/control/controller_gains.h"

namespace adrc {

using adrc_runtime::GainField;
using adrc_runtime::GainLayout;
using adrc_runtime::GainRange;
using adrc_runtime::GainSection;
using adrc_runtime::kGainFields;
using adrc_runtime::kNumGainFields;

/// Where a section of the table sits in the controller JSON object.
struct GainSectionJson {
  std::string_view parent;  ///< "adrc" for the ADRC sections, else "" (the controller object)
  std::string_view key;     ///< "eso", "linearization", "ladrc"; "" for kTop
  /// The ADRC sections, used by fuzzy-adrc and adrc (fuzzy: fuzzy-adrc only).
  constexpr bool UnderAdrc() const { return !parent.empty(); }
};

constexpr GainSectionJson SectionJson(GainSection section) {
  constexpr std::array<GainSectionJson, adrc_runtime::kNumGainSections> kSections = {{
      {"", ""},
      {"", "linearization"},
      {"adrc", "eso"},
      {"adrc", "feedback"},
      {"adrc", "fuzzy"},
      {"", "ladrc"},
      {"", "ctc_pd"},
  }};
  return kSections[static_cast<std::size_t>(section)];
}

/// "adrc.eso", "linearization", "ladrc"; "" for kTop: the dotted path of the section's object
/// under the controller object (and the prefix of the ROS 2 parameter names).
std::string SectionPath(GainSection section);
/// "adrc.eso.gamma1", "sample_time": the field's dotted path under the controller object (the
/// tuner's parameter name, the ROS 2 parameter name).
std::string FieldPath(const GainField& field);

/// The table's references into a ControllerConfig (whose ADRC sections are under .adrc).
constexpr adrc_runtime::GainRefs GainRefsOf(ControllerConfig& c) {
  return {c.sample_time, c.linearization, c.adrc.eso, c.adrc.feedback,
          c.adrc.fuzzy,  c.ladrc,         c.ctc_pd};
}
constexpr adrc_runtime::GainRefs GainRefsOf(const ControllerConfig& c) {
  return GainRefsOf(const_cast<ControllerConfig&>(c));  // read through it only
}

/// The field's value with index i (channel or actuator; ignored for a global field).
constexpr double& FieldOf(const GainField& field, ControllerConfig& c, std::size_t i) {
  return field.Of(GainRefsOf(c), i);
}
constexpr double FieldOf(const GainField& field, const ControllerConfig& c, std::size_t i) {
  return field.Of(GainRefsOf(c), i);
}

/// "> 0", ">= 0", "in (0, 1)": the range as ValidateControllerConfig and the JSON reader state
/// it after "must be " (torque_limit: "> 0"; +inf, "no limit", is written null in JSON).
std::string GainRangeText(const GainRange& range);

/// True for the rows a controller kind uses (the per-channel sections of its law; the fuzzy
/// section only for fuzzy-adrc). Global rows: used by every kind.
bool FieldUsedBy(const GainField& field, ControllerKind kind);

}  // namespace adrc
