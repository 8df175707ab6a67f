#pragma once
// The nominal model at the measured (q, v) of K runs at once (PrepareLinearizationPoint,
// linearization_point.h): lane i gets the bits FeedbackLinearization::Prepare gives run i.
// Compiled for the instruction set chosen at run time (src/model/instruction_set.h).

#include "src/control/linearization_point.h"
#include "src/model/instruction_set.h"
#include "src/model/lane_parameters.h"
#include "src/model/simd_lanes.h"

namespace adrc {

/// The controllers' nominal models, per lane.
template <int K>
using NominalLaneParameters = LaneModel<K>;

template <int K>
void PrepareLinearizationLanes(InstructionSet isa, const NominalLaneParameters<K>& p,
                               const Vec5<Lanes<K>>& q, const Vec4<Lanes<K>>& v,
                               LinearizationPointOf<Lanes<K>>* point);

/// Lane `lane` of a lane point, as the scalar point.
template <int K>
void ExtractLane(const LinearizationPointOf<Lanes<K>>& lanes, int lane, LinearizationPoint* point);

#define ADRC_DECLARE_LINEARIZATION_LANES(K)                                       \
  extern template void PrepareLinearizationLanes<K>(                              \
      InstructionSet, const NominalLaneParameters<K>&, const Vec5<Lanes<K>>&,     \
      const Vec4<Lanes<K>>&, LinearizationPointOf<Lanes<K>>*);                    \
  extern template void ExtractLane<K>(const LinearizationPointOf<Lanes<K>>&, int, \
                                      LinearizationPoint*);
ADRC_DECLARE_LINEARIZATION_LANES(2)
ADRC_DECLARE_LINEARIZATION_LANES(4)
ADRC_DECLARE_LINEARIZATION_LANES(8)
#undef ADRC_DECLARE_LINEARIZATION_LANES

}  // namespace adrc
