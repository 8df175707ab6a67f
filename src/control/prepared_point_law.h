#pragma once
// What the batched loop (src/sim/lane_simulator.h) needs of a control law beyond Controller,
// kept out of the interface that the simulator, the tuner and the runtime adapter share:
//
//   linearization_model()   the nominal model whose point PrepareLinearizationPoint evaluates at
//                           the measured (q, v) first thing in every Compute(); the batched loop
//                           evaluates the points of K runs at once, in SIMD lanes;
//   ComputeAt(in, point)    Compute() with that point already evaluated: the same output, bit
//                           for bit;
//   adrc_law()              the gains of a fuzzy-adrc / adrc law (adrc_law.h), or null; the
//                           batched loop then runs the law itself for K runs at once
//                           (StepAdrcLawLanes), with the same bits.
//
// A law that has none of this (the runtime adapter) simply does not implement the interface:
// its runs then take the single-run path.

#include "src/control/controller.h"
#include "src/control/linearization_point.h"

namespace adrc {

template <typename T>
struct AdrcLawOf;
using AdrcLaw = AdrcLawOf<double>;  // adrc_law.h

class PreparedPointLaw {
 public:
  virtual ~PreparedPointLaw() = default;
  virtual const ModelParams& linearization_model() const = 0;
  virtual void ComputeAt(const ControllerInput& in, const LinearizationPoint& point,
                         ControllerOutput* out) = 0;
  virtual const AdrcLaw* adrc_law() const { return nullptr; }
};

/// The controller's PreparedPointLaw, or null when it has none.
inline PreparedPointLaw* AsPreparedPointLaw(Controller& controller) {
  return dynamic_cast<PreparedPointLaw*>(&controller);
}

}  // namespace adrc
