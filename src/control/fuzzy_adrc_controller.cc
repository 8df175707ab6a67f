#include "src/control/fuzzy_adrc_controller.h"

#include "src/model/instruction_set.h"

namespace adrc {

FuzzyAdrcController::FuzzyAdrcController(const ControllerConfig& config, const ModelParams& nominal,
                                         bool use_fuzzy)
    : linearization_(nominal, config.linearization),
      law_(MakeAdrcLaw(config, use_fuzzy)),
      use_fuzzy_(use_fuzzy) {}

void FuzzyAdrcController::Reset(const ControllerInput& first) {
  linearization_.Prepare(first.q, first.v, &point_);
  ResetAdrcLawState(point_, &state_);
}

void FuzzyAdrcController::Compute(const ControllerInput& in, ControllerOutput* out) {
  linearization_.Prepare(in.q, in.v, &point_);
  Step(in, point_, out);
}

void FuzzyAdrcController::ComputeAt(const ControllerInput& in, const LinearizationPoint& point,
                                    ControllerOutput* out) {
  Step(in, point, out);
}

// The law inlined into one body compiled for this CPU's instruction set, as Prepare (the same
// operations in the same order, so the same bits; the damped inverse is out of line).
void FuzzyAdrcController::Step(const ControllerInput& in, const LinearizationPoint& point,
                               ControllerOutput* out) {
  RunForInstructionSet(ThisCpuInstructionSet(), [&] {
    StepAdrcLaw(law_, point, in.reference.position, in.reference.velocity,
                in.reference.acceleration, &state_, out);
  });
  out->jacobian_sigma_min = point.sigma_min;
  for (int i = 0; i < kChannels; ++i) {
    for (int j = 0; j < 3; ++j) out->eso_state(i, j) = state_.z[i][j];
  }
}

}  // namespace adrc
