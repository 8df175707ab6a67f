#pragma once
// Many closed-loop runs on one thread, K in lockstep ("lanes"): every plant substep advances
// the K runs' plants in one RK4 step on Lanes<K> (plant_lanes.h), and every control step
// evaluates their controllers' nominal points in one PrepareLinearizationPoint on Lanes<K>
// (src/control/linearization_lanes.h); the rest of a run (sensors, drives, the control law,
// metrics) runs per lane through the same ClosedLoopRun as RunClosedLoop. A run that ends
// (completed, diverged, failed, interrupted) frees its lane, which takes the next run at once,
// so lanes stand at different steps. Lane i computes exactly what RunClosedLoop computes for
// its run: the result is the same, bit for bit, whatever the lane, K or instruction set.
//
// Runs whose plant step differs from that of the runs in the lanes are run alone
// (RunClosedLoop) as they come.

#include <cstddef>
#include <cstdint>
#include <string>

#include "src/control/controller.h"
#include "src/model/instruction_set.h"
#include "src/sim/closed_loop_simulator.h"
#include "src/sim/scenario.h"

namespace adrc {

/// One run for the lanes.
struct LaneJob {
  const Scenario* scenario = nullptr;  ///< must live until the run is finished
  Controller* controller = nullptr;    ///< used by this run alone until it is finished
  std::uint64_t seed = 0;
  std::size_t id = 0;  ///< the caller's, handed back with the result
  /// The run's reference, equal to scenario->trajectory (null: that one). Runs given the same
  /// object share its samples: lanes at the same time evaluate X_d(t) once.
  const TaskTrajectory* trajectory = nullptr;
};

/// Where the runs come from and where their results go.
class LaneJobSource {
 public:
  virtual ~LaneJobSource() = default;
  /// The next run for lane `lane` (0 ≤ lane < K: scenario and controller storage may be kept
  /// per lane, as a lane runs one run at a time), or false when there is none left.
  virtual bool Next(int lane, LaneJob* job) = 0;
  /// The run has ended; called once per run, in the order the runs end.
  virtual void Finish(const LaneJob& job, RunResult&& result) = 0;
};

struct LaneOptions {
  /// Runs in lockstep: 1 (each run alone, RunClosedLoop), 2, 4 or 8; 0 = NaturalLanes(isa).
  int lanes = 0;
  /// The instruction set of the lane kernels; the CPU must support it.
  InstructionSet isa = InstructionSet::kBaseline;

  /// The best for this CPU: its instruction set and its natural number of lanes.
  static LaneOptions ForThisCpu();
  /// Empty when valid, else the field, its value and what is allowed.
  std::string Validate() const;
};

/// Runs every job of `source` (options must be valid). `stop` as in RunClosedLoop: polled once
/// per control step of every run.
void RunClosedLoopsInLanes(LaneJobSource& source, const LaneOptions& options,
                           const volatile bool* stop = nullptr);

}  // namespace adrc
