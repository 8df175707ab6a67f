#include "src/control/gain_field_table.h"

#include <cmath>

#include "src/common/number_format.h"

namespace adrc {

std::string SectionPath(GainSection section) {
  const GainSectionJson json = SectionJson(section);
  if (json.parent.empty()) return std::string(json.key);
  return std::string(json.parent) + "." + std::string(json.key);
}

std::string FieldPath(const GainField& field) {
  const std::string section = SectionPath(field.section);
  return section.empty() ? std::string(field.name) : section + "." + std::string(field.name);
}

std::string GainRangeText(const GainRange& range) {
  if (!std::isfinite(range.hi)) {
    return std::string(range.lo_closed ? ">= " : "> ") + FormatNumber(range.lo);
  }
  return std::string("in ") + (range.lo_closed ? "[" : "(") + FormatNumber(range.lo) + ", " +
         FormatNumber(range.hi) + (range.hi_closed ? "]" : ")");
}

bool FieldUsedBy(const GainField& field, ControllerKind kind) {
  switch (field.section) {
    case GainSection::kTop:
    case GainSection::kLinearization:
      return true;
    case GainSection::kEso:
    case GainSection::kFeedback:
      return kind == ControllerKind::kFuzzyAdrc || kind == ControllerKind::kAdrc;
    case GainSection::kFuzzy:
      return kind == ControllerKind::kFuzzyAdrc;
    case GainSection::kLadrc:
      return kind == ControllerKind::kLadrc;
    case GainSection::kCtcPd:
      return kind == ControllerKind::kCtcPd;
  }
  return false;
}

}  // namespace adrc
