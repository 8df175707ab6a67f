#pragma once
// The fuzzy-adrc / adrc law of K runs at once (StepAdrcLaw, adrc_law.h, on Lanes<K>): lane i
// gets the bits FuzzyAdrcController gives run i alone. Compiled for the instruction set chosen
// at run time (src/model/instruction_set.h).

#include "src/control/adrc_law.h"
#include "src/model/instruction_set.h"
#include "src/model/simd_lanes.h"

namespace adrc {

/// Lane `lane` of `lanes` takes the gains of `law`.
template <int K>
void SetAdrcLawLane(const AdrcLaw& law, int lane, AdrcLawOf<Lanes<K>>* lanes) {
  const auto set = [lane](Lanes<K>* to, double from) { to->Set(lane, from); };
  for (std::size_t i = 0; i < law.channels.size(); ++i) {
    const AdrcLawChannelOf<double>& c = law.channels[i];
    AdrcLawChannelOf<Lanes<K>>& l = lanes->channels[i];
    for (int r = 0; r < 3; ++r) {
      for (int s = 0; s < 2; ++s) set(&l.eso.gain[r][s], c.eso.gain[r][s]);
    }
    set(&l.eso.b0, c.eso.b0);
    set(&l.eso.h, c.eso.h);
    set(&l.theta1, c.theta1);
    set(&l.delta1, c.delta1);
    set(&l.slope1, c.slope1);
    set(&l.theta2, c.theta2);
    set(&l.delta2, c.delta2);
    set(&l.slope2, c.slope2);
    set(&l.b1, c.b1);
    set(&l.b2, c.b2);
    set(&l.fuzzy.ke, c.fuzzy.ke);
    set(&l.fuzzy.kec, c.fuzzy.kec);
    for (int j = 0; j < 7; ++j) set(&l.fuzzy.centre[j], c.fuzzy.centre[j]);
    for (int j = 0; j < 6; ++j) set(&l.fuzzy.inv_width[j], c.fuzzy.inv_width[j]);
    for (int j = 0; j < 7 * 7; ++j) {
      set(&l.fuzzy.delta_b1[j], c.fuzzy.delta_b1[j]);
      set(&l.fuzzy.delta_b2[j], c.fuzzy.delta_b2[j]);
    }
  }
  for (int i = 0; i < 4; ++i) set(&lanes->torque.torque_limit[i], law.torque.torque_limit[i]);
  set(&lanes->torque.dls_threshold, law.torque.dls_threshold);
  set(&lanes->torque.dls_max_damping, law.torque.dls_max_damping);
  lanes->fuzzy.Set(lane, law.fuzzy);
  lanes->feedforward.Set(lane, law.feedforward);
}

/// Lane `lane` of `lanes` starts its run at `point` (ResetAdrcLawState).
template <int K>
void ResetAdrcLawLane(const LinearizationPointOf<Lanes<K>>& point, int lane,
                      AdrcLawStateOf<Lanes<K>>* lanes) {
  for (int i = 0; i < 4; ++i) {
    lanes->z[i][0].Set(lane, point.task_position[i][lane]);
    lanes->z[i][1].Set(lane, point.task_velocity[i][lane]);
    lanes->z[i][2].Set(lane, 0.0);
    lanes->u_applied[i].Set(lane, 0.0);
  }
}

/// StepAdrcLaw on the lanes where `active` is set; the other lanes' state is left as it was
/// (their output is undefined).
template <int K>
void StepAdrcLawLanes(InstructionSet isa, const AdrcLawOf<Lanes<K>>& law,
                      const LinearizationPointOf<Lanes<K>>& point, const Vec4<Lanes<K>>& position,
                      const Vec4<Lanes<K>>& velocity, const Vec4<Lanes<K>>& acceleration,
                      Mask<K> active, AdrcLawStateOf<Lanes<K>>* state,
                      AdrcLawOutputOf<Lanes<K>>* out);

#define ADRC_DECLARE_ADRC_LAW_LANES(K)                                                   \
  extern template void StepAdrcLawLanes<K>(                                              \
      InstructionSet, const AdrcLawOf<Lanes<K>>&, const LinearizationPointOf<Lanes<K>>&, \
      const Vec4<Lanes<K>>&, const Vec4<Lanes<K>>&, const Vec4<Lanes<K>>&, Mask<K>,      \
      AdrcLawStateOf<Lanes<K>>*, AdrcLawOutputOf<Lanes<K>>*);
ADRC_DECLARE_ADRC_LAW_LANES(2)
ADRC_DECLARE_ADRC_LAW_LANES(4)
ADRC_DECLARE_ADRC_LAW_LANES(8)
#undef ADRC_DECLARE_ADRC_LAW_LANES

}  // namespace adrc
