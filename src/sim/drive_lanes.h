#pragma once
// The drives of K runs in lockstep (actuator_model.h's CommandDrives and StepDrives on
// Lanes<K>): lane i has the bits ActuatorModel gives run i alone. Ideal drives (ActuatorModel's
// shortcut: τ_a = τ_c) go through the general formulas with τ_max = ρ h = +inf and α = 1, which
// give the same τ_a and no saturation for every finite command (a run whose command is not
// finite ends at that step). Compiled for the instruction set chosen at run time
// (src/model/instruction_set.h). K = 2, 4 or 8.

#include <array>

#include "src/model/instruction_set.h"
#include "src/model/simd_lanes.h"
#include "src/sim/actuator_model.h"

namespace adrc {

template <int K>
struct DriveLanes {
  DriveParametersOf<Lanes<K>> parameters;
  DriveStateOf<Lanes<K>> state;

  /// Lane `lane` takes the drives `m` (parameters and state).
  void SetLane(const ActuatorModel& m, int lane) {
    const DriveParametersOf<double>& p = m.parameters();
    const DriveStateOf<double>& s = m.state();
    for (int i = 0; i < 4; ++i) {
      parameters.torque_limit[i].Set(lane, p.torque_limit[i]);
      parameters.alpha[i].Set(lane, p.alpha[i]);
      parameters.max_change[i].Set(lane, p.max_change[i]);
      state.command[i].Set(lane, s.command[i]);
      state.pending[i].Set(lane, s.pending[i]);
      state.applied[i].Set(lane, s.applied[i]);
    }
    parameters.delay.Set(lane, p.delay);
  }
};

/// A control step's command τ_c and the drives' first plant step after it, on the lanes in
/// `active` (the others keep their state): ActuatorModel's Command then Step. `saturated`: the
/// saturation flags (undefined outside `active`); τ_a is in drives->state.applied. (Lane
/// vectors go in and out through pointers: GCC 12 left a returned std::array<Mask<8>, 4>
/// without its 64-byte alignment, and the AVX-512 stores to it faulted.)
template <int K>
void CommandDriveLanes(InstructionSet isa, const Vec4<Lanes<K>>& torque, Mask<K> active,
                       DriveLanes<K>* drives, std::array<Mask<K>, 4>* saturated);

/// One more plant step of the drives on the lanes in `active` (ActuatorModel::Step).
template <int K>
void StepDriveLanes(InstructionSet isa, Mask<K> active, DriveLanes<K>* drives);

#define ADRC_DECLARE_DRIVE_LANES(K)                                                         \
  extern template void CommandDriveLanes<K>(InstructionSet, const Vec4<Lanes<K>>&, Mask<K>, \
                                            DriveLanes<K>*, std::array<Mask<K>, 4>*);       \
  extern template void StepDriveLanes<K>(InstructionSet, Mask<K>, DriveLanes<K>*);
ADRC_DECLARE_DRIVE_LANES(2)
ADRC_DECLARE_DRIVE_LANES(4)
ADRC_DECLARE_DRIVE_LANES(8)
#undef ADRC_DECLARE_DRIVE_LANES

}  // namespace adrc
