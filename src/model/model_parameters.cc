#include "src/model/model_parameters.h"

#include <cmath>
#include <sstream>

#include "src/common/number_format.h"

namespace adrc {

namespace {

bool InRange(ParameterRange range, double value) {
  if (!std::isfinite(value)) return false;
  return range == ParameterRange::kPositive ? value > 0.0 : value >= 0.0;
}

// The message for the first parameter whose range is `range` and whose value is outside it.
std::string FirstOutOfRange(const ModelParams& p, ParameterRange range) {
  for (const auto& field : kModelParameters) {
    if (field.info.range != range) continue;
    const double value = field.Of(p);
    if (InRange(range, value)) continue;
    std::ostringstream os;
    os << field.info.name << " = " << FormatNumber(value) << ": must be a finite number "
       << ParameterRangeText(range);
    return os.str();
  }
  return {};
}

}  // namespace

std::vector<std::string> ParameterGroupMembers(ParameterGroup group) {
  std::vector<std::string> names;
  for (const auto& field : kModelParameters) {
    if (field.info.group == group) names.emplace_back(field.info.name);
  }
  return names;
}

std::string ValidateModelParameters(const ModelParams& p) {
  if (std::string err = FirstOutOfRange(p, ParameterRange::kPositive); !err.empty()) return err;
  return FirstOutOfRange(p, ParameterRange::kNonNegative);
}

}  // namespace adrc
