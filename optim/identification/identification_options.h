#pragma once
// The options of `adrc identify` (identifier.h): the method, the robust loss and the settings
// of every stage. Parsing of the command-line forms ("equation-error", "huber:1.5") throws
// InputError naming the option and the accepted forms.

#include <string>
#include <vector>

#include "optim/identification/differentiator.h"
#include "optim/identification/identifiability.h"

namespace adrc {

enum class IdentificationMethod { kEquationError, kOutputError };
const char* IdentificationMethodName(IdentificationMethod method);
/// "equation-error" / "output-error"; throws InputError otherwise.
IdentificationMethod ParseIdentificationMethod(const std::string& name);

enum class LossKind { kNone, kHuber, kCauchy };
struct LossSpec {
  LossKind kind = LossKind::kNone;
  double scale = 0.0;  ///< K (whitened units)
  std::string ToString() const;
};
/// "none", "huber:K", "cauchy:K" (K > 0); throws InputError with the accepted forms.
LossSpec ParseLossSpec(const std::string& text);

/// "" when `value` is a finite number > 0, else "<flag> = <value>: must be a number > 0".
std::string NotPositiveNumber(const std::string& flag, double value);

struct IdentificationOptions {
  std::vector<int> parameters;  ///< indices (kIdentificationParameterNames); empty = default set
  IdentificationMethod method = IdentificationMethod::kEquationError;
  LossSpec loss;
  DifferentiatorOptions differentiator;
  IdentifiabilityOptions identifiability;
  double coulomb_velocity = 0.01;  ///< v_ε of the smooth Coulomb sign [rad/s]
  int max_iterations = 100;
  int threads = 2;
  bool strict = false;  ///< unidentifiable requested parameters are an error (InputError)
  // Output error.
  double segment_duration = 0.25;  ///< [s]
  int output_error_iterations = 30;
};

}  // namespace adrc
