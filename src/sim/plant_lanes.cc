#include "src/sim/plant_lanes.h"

namespace adrc {

namespace {

// The AVX-512 entry point with AVX-512VL for the 4-lane step: 32 ymm registers instead of 16,
// fewer spills (K = 4 alone 404 -> 379 ns). Only here: in the nominal point's entry point VL let
// GCC 12 fuse a·b − c·d into vfmaddsub despite -ffp-contract=off (docs/speed.md).
template <typename Body>
[[gnu::flatten, gnu::target("avx512f,avx512dq,avx512vl")]] void RunAvx512Vl(const Body& body) {
  body();
}

}  // namespace

template <int K>
void Rk4StepLanes(InstructionSet isa, const PlantLaneParameters<K>& p, double h,
                  const Vec4<Lanes<K>>& torque, const Vec2<Lanes<K>>& force,
                  PlantStateOf<Lanes<K>>* x) {
  if constexpr (K == 4) {
    if (isa == InstructionSet::kAvx512) {
      RunAvx512Vl([&] { Rk4StepOf(p.model, p.constants, h, torque, force, x); });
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
