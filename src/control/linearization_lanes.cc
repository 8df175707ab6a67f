#include "src/control/linearization_lanes.h"

#include "src/control/feedback_linearization.h"

namespace adrc {

template <int K>
void PrepareLinearizationLanes(InstructionSet isa, const NominalLaneParameters<K>& p,
                               const Vec5<Lanes<K>>& q, const Vec4<Lanes<K>>& v,
                               LinearizationPointOf<Lanes<K>>* point) {
  RunForInstructionSet(isa, [&] { PrepareLinearizationPoint(p.model, p.constants, q, v, point); });
}

template <int K>
void ExtractLane(const LinearizationPointOf<Lanes<K>>& lanes, int lane, LinearizationPoint* point) {
  for (int i = 0; i < 4; ++i) {
    point->task_position[i] = lanes.task_position[i][lane];
    point->task_velocity[i] = lanes.task_velocity[i][lane];
    point->jacobian_rate_times_v[i] = lanes.jacobian_rate_times_v[i][lane];
    point->dynamics.bias[i] = lanes.dynamics.bias[i][lane];
    for (int j = 0; j < 4; ++j) {
      point->jacobian(i, j) = lanes.jacobian(i, j)[lane];
      point->dynamics.mass(i, j) = lanes.dynamics.mass(i, j)[lane];
    }
  }
  point->sigma_min = lanes.sigma_min[lane];
}

#define ADRC_DEFINE_LINEARIZATION_LANES(K)                                                    \
  template void PrepareLinearizationLanes<K>(InstructionSet, const NominalLaneParameters<K>&, \
                                             const Vec5<Lanes<K>>&, const Vec4<Lanes<K>>&,    \
                                             LinearizationPointOf<Lanes<K>>*);                \
  template void ExtractLane<K>(const LinearizationPointOf<Lanes<K>>&, int, LinearizationPoint*);
ADRC_DEFINE_LINEARIZATION_LANES(2)
ADRC_DEFINE_LINEARIZATION_LANES(4)
ADRC_DEFINE_LINEARIZATION_LANES(8)
#undef ADRC_DEFINE_LINEARIZATION_LANES

}  // namespace adrc
