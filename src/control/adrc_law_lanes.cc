#include "src/control/adrc_law_lanes.h"

namespace adrc {

template <int K>
void StepAdrcLawLanes(InstructionSet isa, const AdrcLawOf<Lanes<K>>& law,
                      const LinearizationPointOf<Lanes<K>>& point, const Vec4<Lanes<K>>& position,
                      const Vec4<Lanes<K>>& velocity, const Vec4<Lanes<K>>& acceleration,
                      Mask<K> active, AdrcLawStateOf<Lanes<K>>* state,
                      AdrcLawOutputOf<Lanes<K>>* out) {
  RunForInstructionSet(isa, [&] {
    if (active.All()) return StepAdrcLaw(law, point, position, velocity, acceleration, state, out);
    AdrcLawStateOf<Lanes<K>> next = *state;
    StepAdrcLaw(law, point, position, velocity, acceleration, &next, out);
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 3; ++j) state->z[i][j] = Select(active, next.z[i][j], state->z[i][j]);
      state->u_applied[i] = Select(active, next.u_applied[i], state->u_applied[i]);
    }
  });
}

#define ADRC_DEFINE_ADRC_LAW_LANES(K)                                                             \
  template void StepAdrcLawLanes<K>(InstructionSet, const AdrcLawOf<Lanes<K>>&,                   \
                                    const LinearizationPointOf<Lanes<K>>&, const Vec4<Lanes<K>>&, \
                                    const Vec4<Lanes<K>>&, const Vec4<Lanes<K>>&, Mask<K>,        \
                                    AdrcLawStateOf<Lanes<K>>*, AdrcLawOutputOf<Lanes<K>>*);
ADRC_DEFINE_ADRC_LAW_LANES(2)
ADRC_DEFINE_ADRC_LAW_LANES(4)
ADRC_DEFINE_ADRC_LAW_LANES(8)
#undef ADRC_DEFINE_ADRC_LAW_LANES

}  // namespace adrc
