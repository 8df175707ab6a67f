#pragma once
// The plant's RK4 step (plant_step.h) on K runs at once: lane i advances run i with its own
// parameters, torque and force, with the bits Rk4Step gives run i alone. Compiled for the
// instruction set chosen at run time (src/model/instruction_set.h). K = 2, 4 or 8.

#include "src/model/instruction_set.h"
#include "src/model/lane_parameters.h"
#include "src/model/simd_lanes.h"
#include "src/sim/plant_step.h"

namespace adrc {

/// The plants' parameters per lane.
template <int K>
using PlantLaneParameters = LaneModel<K>;

/// x ← one RK4 step of length h with τ and F held, every lane.
template <int K>
void Rk4StepLanes(InstructionSet isa, const PlantLaneParameters<K>& p, double h,
                  const Vec4<Lanes<K>>& torque, const Vec2<Lanes<K>>& force,
                  PlantStateOf<Lanes<K>>* x);

extern template void Rk4StepLanes<2>(InstructionSet, const PlantLaneParameters<2>&, double,
                                     const Vec4<Lanes<2>>&, const Vec2<Lanes<2>>&,
                                     PlantStateOf<Lanes<2>>*);
extern template void Rk4StepLanes<4>(InstructionSet, const PlantLaneParameters<4>&, double,
                                     const Vec4<Lanes<4>>&, const Vec2<Lanes<4>>&,
                                     PlantStateOf<Lanes<4>>*);
extern template void Rk4StepLanes<8>(InstructionSet, const PlantLaneParameters<8>&, double,
                                     const Vec4<Lanes<8>>&, const Vec2<Lanes<8>>&,
                                     PlantStateOf<Lanes<8>>*);

}  // namespace adrc
