#include "src/sim/law_and_plant_lanes.h"

namespace adrc {

namespace {

// StepAdrcLaw on the active lanes only, as StepAdrcLawLanes does it.
template <int K>
void StepActiveLaws(const LawLanesInput<K>& in, const LinearizationPointOf<Lanes<K>>& point,
                    AdrcLawStateOf<Lanes<K>>* state, AdrcLawOutputOf<Lanes<K>>* out) {
  if (in.active.All()) {
    return StepAdrcLaw(*in.law, point, *in.position, *in.velocity, *in.acceleration, state, out);
  }
  AdrcLawStateOf<Lanes<K>> next = *state;
  StepAdrcLaw(*in.law, point, *in.position, *in.velocity, *in.acceleration, &next, out);
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 3; ++j) state->z[i][j] = Select(in.active, next.z[i][j], state->z[i][j]);
    state->u_applied[i] = Select(in.active, next.u_applied[i], state->u_applied[i]);
  }
}

}  // namespace

template <int K>
void StepLawAndPlantLanes(InstructionSet isa, const LawLanesInput<K>& law,
                          const PlantLanesInput<K>& plant, LinearizationPointOf<Lanes<K>>* point,
                          AdrcLawStateOf<Lanes<K>>* state, AdrcLawOutputOf<Lanes<K>>* out,
                          PlantStateOf<Lanes<K>>* x) {
  RunForInstructionSet(isa, [&] {
    const LaneModel<K>& nominal = *law.nominal;
    Rk4StepOf(plant.plant->model, plant.plant->constants, plant.h, *plant.torque, *plant.force, x,
              [&](int stage) {
                if (stage == 1) {
                  PrepareLinearizationPoint(nominal.model, nominal.constants, *law.q, *law.v,
                                            point);
                } else if (stage == 2) {
                  StepActiveLaws(law, *point, state, out);
                }
              });
  });
}

#define ADRC_DEFINE_LAW_AND_PLANT_LANES(K)                                                    \
  template void StepLawAndPlantLanes<K>(                                                      \
      InstructionSet, const LawLanesInput<K>&, const PlantLanesInput<K>&,                     \
      LinearizationPointOf<Lanes<K>>*, AdrcLawStateOf<Lanes<K>>*, AdrcLawOutputOf<Lanes<K>>*, \
      PlantStateOf<Lanes<K>>*);
ADRC_DEFINE_LAW_AND_PLANT_LANES(4)
ADRC_DEFINE_LAW_AND_PLANT_LANES(8)
#undef ADRC_DEFINE_LAW_AND_PLANT_LANES

}  // namespace adrc
