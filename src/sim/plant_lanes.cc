#include "src/sim/plant_lanes.h"

namespace adrc {

template <int K>
void Rk4StepLanes(InstructionSet isa, const PlantLaneParameters<K>& p, double h,
                  const Vec4<Lanes<K>>& torque, const Vec2<Lanes<K>>& force,
                  PlantStateOf<Lanes<K>>* x) {
  // At K = 4 on AVX-512 with VL: 32 ymm registers, fewer spills (404 -> 379 ns alone); the
  // lane simulator's tests hold its bits against the single run.
  if constexpr (K == 4) {
    if (isa == InstructionSet::kAvx512) {
      instruction_set_detail::RunAvx512Vl(
          [&] { Rk4StepOf(p.model, p.constants, h, torque, force, x); });
      return;
    }
  }
  RunForInstructionSet(isa, [&] { Rk4StepOf(p.model, p.constants, h, torque, force, x); });
}

template void Rk4StepLanes<2>(InstructionSet, const PlantLaneParameters<2>&, double,
                              const Vec4<Lanes<2>>&, const Vec2<Lanes<2>>&,
                              PlantStateOf<Lanes<2>>*);
template void Rk4StepLanes<4>(InstructionSet, const PlantLaneParameters<4>&, double,
                              const Vec4<Lanes<4>>&, const Vec2<Lanes<4>>&,
                              PlantStateOf<Lanes<4>>*);
template void Rk4StepLanes<8>(InstructionSet, const PlantLaneParameters<8>&, double,
                              const Vec4<Lanes<8>>&, const Vec2<Lanes<8>>&,
                              PlantStateOf<Lanes<8>>*);

}  // namespace adrc
