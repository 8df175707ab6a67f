#include "optim/identification/identification_job.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include "optim/identification/identification_parameters.h"
#include "src/common/input_error.h"

namespace adrc {

namespace {

void CheckPositive(const char* flag, double value) {
  if (std::string err = NotPositiveNumber(flag, value); !err.empty()) throw InputError(err);
}

void CheckNumbers(const IdentificationJob& job) {
  CheckPositive("--window", job.window);
  CheckPositive("--max-gap", job.max_gap);
  CheckPositive("--max-relative-std", job.max_relative_std);
  CheckPositive("--segment", job.segment);
  CheckPositive("--coulomb-velocity", job.coulomb_velocity);
  if (job.order < 1 || job.order > 4)
    throw InputError("--order = " + std::to_string(job.order) + ": must be in 1 … 4");
  if (job.stride < 0)
    throw InputError("--stride = " + std::to_string(job.stride) + ": must be >= 0");
  if (job.threads < 0) throw InputError("--threads must be >= 0");
}

InputHold ParseInputHold(const std::string& text) {
  if (text == "zoh") return InputHold::kZeroOrderHold;
  if (text == "linear") return InputHold::kLinear;
  throw InputError("--input-hold = \"" + text + "\": allowed: zoh, linear");
}

}  // namespace

IdentificationOptions ResolveIdentificationOptions(const IdentificationJob& job) {
  IdentificationOptions opt;
  opt.parameters = ParseIdentificationParameterList(job.params);
  opt.method = ParseIdentificationMethod(job.method);
  opt.loss = ParseLossSpec(job.loss);
  CheckNumbers(job);
  opt.differentiator.hold = ParseInputHold(job.input_hold);
  opt.differentiator.window = job.window;
  opt.differentiator.order = job.order;
  opt.differentiator.stride = job.stride;
  opt.identifiability.max_scaled_std = job.max_relative_std;
  opt.segment_duration = job.segment;
  opt.coulomb_velocity = job.coulomb_velocity;
  opt.strict = job.strict;
  opt.threads = job.threads > 0
                    ? job.threads
                    : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return opt;
}

std::string IdentificationJob::Validate() const {
  try {
    ResolveIdentificationOptions(*this);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace adrc
