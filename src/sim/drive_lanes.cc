#include "src/sim/drive_lanes.h"

namespace adrc {

namespace {

// f(state) on the lanes in `active`, the others' state kept. (Always through the selects: with
// a shortcut for all lanes active here, GCC 12 stops with an internal compiler error.)
template <int K, typename F>
void OnActiveLanes(Mask<K> active, DriveStateOf<Lanes<K>>* state, F f) {
  DriveStateOf<Lanes<K>> next = *state;
  f(&next);
  for (int i = 0; i < 4; ++i) {
    state->command[i] = Select(active, next.command[i], state->command[i]);
    state->pending[i] = Select(active, next.pending[i], state->pending[i]);
    state->applied[i] = Select(active, next.applied[i], state->applied[i]);
  }
}

}  // namespace

template <int K>
void CommandDriveLanes(InstructionSet isa, const Vec4<Lanes<K>>& torque, Mask<K> active,
                       DriveLanes<K>* drives, std::array<Mask<K>, 4>* saturated) {
  RunForInstructionSet(isa, [&] {
    OnActiveLanes(active, &drives->state, [&](DriveStateOf<Lanes<K>>* s) {
      *saturated = CommandDrives(drives->parameters, torque, s);
      StepDrives(drives->parameters, s);
    });
  });
}

template <int K>
void StepDriveLanes(InstructionSet isa, Mask<K> active, DriveLanes<K>* drives) {
  RunForInstructionSet(isa, [&] {
    OnActiveLanes(active, &drives->state,
                  [&](DriveStateOf<Lanes<K>>* s) { StepDrives(drives->parameters, s); });
  });
}

#define ADRC_DEFINE_DRIVE_LANES(K)                                                   \
  template void CommandDriveLanes<K>(InstructionSet, const Vec4<Lanes<K>>&, Mask<K>, \
                                     DriveLanes<K>*, std::array<Mask<K>, 4>*);       \
  template void StepDriveLanes<K>(InstructionSet, Mask<K>, DriveLanes<K>*);
ADRC_DEFINE_DRIVE_LANES(2)
ADRC_DEFINE_DRIVE_LANES(4)
ADRC_DEFINE_DRIVE_LANES(8)
#undef ADRC_DEFINE_DRIVE_LANES

}  // namespace adrc
