#include "optim/identification/identification_options.h"

#include <cmath>
#include <cstdlib>

#include "src/common/closest_match.h"
#include "src/common/input_error.h"
#include "src/common/number_format.h"

namespace adrc {

const char* IdentificationMethodName(IdentificationMethod method) {
  return method == IdentificationMethod::kEquationError ? "equation-error" : "output-error";
}

IdentificationMethod ParseIdentificationMethod(const std::string& name) {
  if (name == "equation-error") return IdentificationMethod::kEquationError;
  if (name == "output-error") return IdentificationMethod::kOutputError;
  std::string msg = "--method = \"" + name + "\": unknown method";
  const std::string near = ClosestMatch(name, {"equation-error", "output-error"});
  if (!near.empty()) msg += " (did you mean \"" + near + "\"?)";
  throw InputError(msg + "; allowed: equation-error, output-error");
}

std::string NotPositiveNumber(const std::string& flag, double value) {
  if (std::isfinite(value) && value > 0.0) return "";
  return flag + " = " + FormatNumber(value) + ": must be a number > 0";
}

std::string LossSpec::ToString() const {
  switch (kind) {
    case LossKind::kNone:
      return "none";
    case LossKind::kHuber:
      return "huber:" + FormatNumber(scale);
    case LossKind::kCauchy:
      return "cauchy:" + FormatNumber(scale);
  }
  return "none";
}

LossSpec ParseLossSpec(const std::string& text) {
  LossSpec spec;
  if (text == "none") return spec;
  const std::size_t colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  const char* forms =
      "; allowed: none, huber:K, cauchy:K (K > 0, in units of the whitened "
      "residual, e.g. huber:1.5)";
  if (kind == "huber") {
    spec.kind = LossKind::kHuber;
  } else if (kind == "cauchy") {
    spec.kind = LossKind::kCauchy;
  } else {
    std::string msg = "--loss = \"" + text + "\": unknown loss";
    const std::string near = ClosestMatch(kind, {"none", "huber", "cauchy"});
    if (!near.empty()) msg += " (did you mean \"" + near + "\"?)";
    throw InputError(msg + forms);
  }
  if (colon == std::string::npos) {
    throw InputError("--loss = \"" + text + "\": the scale K is missing" + forms);
  }
  const std::string k = text.substr(colon + 1);
  char* end = nullptr;
  spec.scale = std::strtod(k.c_str(), &end);
  if (k.empty() || end != k.c_str() + k.size() || !std::isfinite(spec.scale) || !(spec.scale > 0)) {
    throw InputError("--loss = \"" + text + "\": K = \"" + k + "\" must be a number > 0" + forms);
  }
  return spec;
}

}  // namespace adrc
