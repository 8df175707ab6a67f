#pragma once
// How many runs each task of a batch advances in lockstep: the lane count that finishes the
// batch soonest by a model of the time a step of K lanes takes.
//
//   rounds(K) = ⌈jobs / (tasks · K)⌉          lockstep rounds of full-length runs per task
//   time(K)   = rounds(K) · c_isa(K)          c_isa(K): a step of K lanes against a run alone
//   K         = argmin time(K) over K_max, K_max / 2, …, 1   (the smaller K on a tie)
//
// K_max is the requested count (0: the CPU's natural one, NaturalLanes). c_isa is measured
// (RelativeLaneStepCost). A small batch thus still spreads over every thread, and its lanes are
// not simply halved to the task's share: 12 runs on 2 threads of an AVX-512 CPU run in 8 lanes
// (one round at c = 3.2, where 4 lanes take two rounds at c = 2.1 each). Results do not depend
// on K (the lanes give each run the bits of the run alone); only the time does.

#include <cstddef>

#include "src/model/instruction_set.h"

namespace adrc {

/// The time of one control step of `lanes` runs in lockstep on `isa`, relative to one step of a
/// run alone (lanes = 1 gives 1): fuzzy-adrc on the paper scenario with every hardware option on
/// (bench/lane_bench.cc, BM_ClosedLoopLanes: K × time per 16 runs / time per 16 runs alone).
/// lanes ∈ {1, 2, 4, 8}.
double RelativeLaneStepCost(InstructionSet isa, int lanes);

/// The lanes per task for `jobs` runs on `tasks` tasks (both > 0), at most `max_lanes` (1, 2, 4
/// or 8), by the model above. Always one of max_lanes, max_lanes / 2, …, 1.
int LanesPerTask(InstructionSet isa, int max_lanes, std::size_t jobs, int tasks);

}  // namespace adrc
