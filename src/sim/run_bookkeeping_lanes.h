#pragma once
// The metrics of K runs in lockstep (run_bookkeeping.h on Lanes<K>): lane i's sums have the
// bits ClosedLoopRun gives run i alone. Compiled for the instruction set chosen at run time
// (src/model/instruction_set.h). K = 2, 4 or 8.

#include <array>

#include "src/model/instruction_set.h"
#include "src/model/simd_lanes.h"
#include "src/sim/plant_step.h"
#include "src/sim/run_bookkeeping.h"

namespace adrc {

/// Every lane's constants and running sums.
template <int K>
struct RunBookkeepingLanes {
  RunConstantsOf<Lanes<K>> constants;
  RunSumsOf<Lanes<K>> sums;

  /// Lane `lane` takes a run's constants and sums.
  void SetLane(const RunConstantsOf<double>& c, const RunSumsOf<double>& s, int lane) {
    const auto set = [lane](Lanes<K>& to, const double& from) { to.Set(lane, from); };
    set(constants.control_period, c.control_period);
    set(constants.plant_step, c.plant_step);
    set(constants.window_start, c.window_start);
    set(constants.divergence_bound, c.divergence_bound);
    set(constants.tracking_error, c.tracking_error);
    set(constants.saturation_time, c.saturation_time);
    set(constants.heading_change, c.heading_change);
    ForEachField(sums, s, set);
  }
  /// Lane `lane`'s sums.
  void ExtractLane(int lane, RunSumsOf<double>* s) const {
    ForEachField(sums, *s, [lane](const Lanes<K>& from, double& to) { to = from[lane]; });
  }
};

/// The inputs of one control step of every lane: t_k [s], the true state, X_d, τ_c, σ_min and
/// the saturation flags of the command reaching the drives.
template <int K>
struct ControlStepLanes {
  const Lanes<K>* time = nullptr;
  const PlantStateOf<Lanes<K>>* state = nullptr;
  const Vec4<Lanes<K>>* reference = nullptr;
  const Vec4<Lanes<K>>* torque = nullptr;
  const Lanes<K>* sigma_min = nullptr;
  const std::array<Mask<K>, 4>* saturated = nullptr;
};

/// The stop code of a lane whose state or torque is not finite: it ends as diverged before
/// the step is added (ClosedLoopRun::EndNonFinite).
inline constexpr double kNonFiniteStopCode = 5.0;

/// Adds control step `in` to the sums of the lanes in `active` whose state and torque are
/// finite (the others keep theirs); `stop_code`: every lane's stop code (run_bookkeeping.h, or
/// kNonFiniteStopCode; undefined outside `active`). `plant`: the plants' parameters (X(q) and
/// the heading rate). (Lane vectors in and out through pointers, as in drive_lanes.h.)
template <int K>
void AddControlStepLanes(InstructionSet isa, const ModelParameters<Lanes<K>>& plant,
                         const ControlStepLanes<K>& in, Mask<K> active, RunBookkeepingLanes<K>* b,
                         Lanes<K>* stop_code);

/// Adds one plant step with the applied torque to the sums of the lanes in `active`.
template <int K>
void AddAppliedTorqueLanes(InstructionSet isa, const Vec4<Lanes<K>>& applied, Mask<K> active,
                           RunBookkeepingLanes<K>* b);

#define ADRC_DECLARE_RUN_BOOKKEEPING_LANES(K)                                                   \
  extern template void AddControlStepLanes<K>(InstructionSet, const ModelParameters<Lanes<K>>&, \
                                              const ControlStepLanes<K>&, Mask<K>,              \
                                              RunBookkeepingLanes<K>*, Lanes<K>*);              \
  extern template void AddAppliedTorqueLanes<K>(InstructionSet, const Vec4<Lanes<K>>&, Mask<K>, \
                                                RunBookkeepingLanes<K>*);
ADRC_DECLARE_RUN_BOOKKEEPING_LANES(2)
ADRC_DECLARE_RUN_BOOKKEEPING_LANES(4)
ADRC_DECLARE_RUN_BOOKKEEPING_LANES(8)
#undef ADRC_DECLARE_RUN_BOOKKEEPING_LANES

}  // namespace adrc
