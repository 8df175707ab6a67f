#pragma once
// One control period of K runs whose drives delay the command by a period
// (ClosedLoopRun::delays_command): the controllers' nominal point and the fuzzy-adrc / adrc law
// at t_k, and the plant's RK4 step over [t_k, t_k+1], in one kernel. With the delay, the torque
// the drives apply over the period was computed at t_k−1, so the two are independent:
//
//   point, law:  (q̃, ṽ)(t_k), X_d(t_k)  →  τ_c(t_k)            (PrepareLinearizationPoint,
//                                                                StepAdrcLaw)
//   plant:       x(t_k), τ_a, F          →  x(t_k+1)             (Rk4StepOf)
//
// Written one after the other, each waits on its own chain of dependent operations (the
// Cholesky solves of RK4, σ_min's iteration) and the other's cannot start before it ends,
// since the out-of-order window is far shorter than a kernel. Here the point comes between
// RK4's first and second derivative and the law between its second and third, so that both
// chains are in flight together. The operations of each are those of their own kernels
// (linearization_lanes.h, adrc_law_lanes.h, plant_lanes.h), in their order, so every lane has
// the bits of its run alone. Compiled for the instruction set chosen at run time. K = 4 or 8.

#include "src/control/adrc_law.h"
#include "src/control/linearization_point.h"
#include "src/model/instruction_set.h"
#include "src/model/lane_parameters.h"
#include "src/model/simd_lanes.h"
#include "src/sim/plant_step.h"

namespace adrc {

/// The law's side of the period: the nominal models and laws per lane, the measured (q, v)
/// and the reference; `active` are the lanes whose law steps (the others keep their state).
template <int K>
struct LawLanesInput {
  const LaneModel<K>* nominal = nullptr;
  const AdrcLawOf<Lanes<K>>* law = nullptr;
  const Vec5<Lanes<K>>* q = nullptr;
  const Vec4<Lanes<K>>* v = nullptr;
  const Vec4<Lanes<K>>* position = nullptr;
  const Vec4<Lanes<K>>* velocity = nullptr;
  const Vec4<Lanes<K>>* acceleration = nullptr;
  Mask<K> active{};
};

/// The plant's side: the plants per lane, the step h [s], τ_a [N·m] and F [N] held over it.
template <int K>
struct PlantLanesInput {
  const LaneModel<K>* plant = nullptr;
  double h = 0.0;
  const Vec4<Lanes<K>>* torque = nullptr;
  const Vec2<Lanes<K>>* force = nullptr;
};

/// point, law state and output ← the law at t_k; x ← x(t_k+1).
template <int K>
void StepLawAndPlantLanes(InstructionSet isa, const LawLanesInput<K>& law,
                          const PlantLanesInput<K>& plant, LinearizationPointOf<Lanes<K>>* point,
                          AdrcLawStateOf<Lanes<K>>* state, AdrcLawOutputOf<Lanes<K>>* out,
                          PlantStateOf<Lanes<K>>* x);

#define ADRC_DECLARE_LAW_AND_PLANT_LANES(K)                                                   \
  extern template void StepLawAndPlantLanes<K>(                                               \
      InstructionSet, const LawLanesInput<K>&, const PlantLanesInput<K>&,                     \
      LinearizationPointOf<Lanes<K>>*, AdrcLawStateOf<Lanes<K>>*, AdrcLawOutputOf<Lanes<K>>*, \
      PlantStateOf<Lanes<K>>*);
ADRC_DECLARE_LAW_AND_PLANT_LANES(4)
ADRC_DECLARE_LAW_AND_PLANT_LANES(8)
#undef ADRC_DECLARE_LAW_AND_PLANT_LANES

}  // namespace adrc
