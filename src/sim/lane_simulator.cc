#include "src/sim/lane_simulator.h"

#include <algorithm>
#include <array>
#include <memory>
#include <optional>

#include "src/control/adrc_law_lanes.h"
#include "src/control/linearization_lanes.h"
#include "src/model/lane_parameters.h"
#include "src/sim/closed_loop_run.h"
#include "src/sim/plant_lanes.h"

namespace adrc {

LaneOptions LaneOptions::ForThisCpu() {
  LaneOptions options;
  options.isa = ThisCpuInstructionSet();
  options.lanes = NaturalLanes(options.isa);
  return options;
}

std::string LaneOptions::Validate() const {
  if (lanes != 0 && lanes != 1 && lanes != 2 && lanes != 4 && lanes != 8) {
    return "lanes = " + std::to_string(lanes) +
           ": must be 1, 2, 4 or 8 (0: the instruction set's natural number)";
  }
  if (!Supports(isa)) {
    return "instruction set = " + std::string(InstructionSetName(isa)) +
           ": this CPU does not support it (it supports up to " +
           std::string(InstructionSetName(ThisCpuInstructionSet())) + ")";
  }
  return "";
}

namespace {

// K runs in lockstep (see the header). Lane i's plant state, torque and force live in the
// lane vectors only for the RK4 step; the run's own state (ClosedLoopRun) is the master copy.
template <int K>
class LaneEngine {
 public:
  LaneEngine(LaneJobSource& source, InstructionSet isa, const volatile bool* stop)
      : source_(source),
        isa_(isa),
        stop_(stop),
        law_in_lanes_(K >= 4 && isa != InstructionSet::kBaseline) {}

  void Run() {
    for (int i = 0; i < K; ++i) Fill(i);
    while (active_ > 0) {
      ControlSteps();
      if (active_ > 0) PlantSubstep();
    }
  }

 private:
  struct Lane {
    std::optional<ClosedLoopRun> run;
    LaneJob job;
    bool needs_control = false;  // at the start of a control step
    bool batched_point = false;  // the controller takes a prepared nominal point
    bool batched_law = false;    // and its law runs in the lanes (PreparedPointLaw::adrc_law)
    long substep = 0;
  };

  // Lane i takes the next run (a run with another plant step than the lanes' runs alone);
  // false when none is left.
  bool Fill(int i) {
    Lane& lane = lanes_[static_cast<std::size_t>(i)];
    lane.run.reset();
    LaneJob job;
    while (source_.Next(i, &job)) {
      const double hp = job.scenario->simulation.plant_step;
      if (active_ > 0 && hp != plant_step_) {
        source_.Finish(job,
                       RunClosedLoop(*job.scenario, *job.controller, job.seed, nullptr, stop_));
        continue;
      }
      plant_step_ = hp;
      lane.job = job;
      lane.run.emplace(*job.scenario, *job.controller, job.seed);
      plant_.SetLane(job.scenario->plant, i);
      const PreparedPointLaw* prepared = AsPreparedPointLaw(*job.controller);
      lane.batched_point = prepared != nullptr;
      if (prepared != nullptr) nominal_.SetLane(prepared->linearization_model(), i);
      const AdrcLaw* law = prepared != nullptr ? prepared->adrc_law() : nullptr;
      lane.batched_law = law_in_lanes_ && law != nullptr;
      if (lane.batched_law) SetAdrcLawLane<K>(*law, i, &law_);
      lane.needs_control = true;
      lane.substep = 0;
      ++active_;
      return true;
    }
    return false;
  }

  // The run in lane i has ended: its result goes back and the lane takes the next run.
  void End(int i) {
    Lane& lane = lanes_[static_cast<std::size_t>(i)];
    source_.Finish(lane.job, lane.run->Finish());
    lane.run.reset();
    --active_;
    Fill(i);
  }

  // X_d(t) of lane i's trajectory at its next control step, evaluated once per trajectory
  // object and time in a tick (the same call with the same argument: the same bits).
  const TaskSample& Reference(int i) {
    const Lane& lane = lanes_[static_cast<std::size_t>(i)];
    const TaskTrajectory* trajectory =
        lane.job.trajectory != nullptr ? lane.job.trajectory : &lane.job.scenario->trajectory;
    const double t = lane.run->next_time();
    for (int r = 0; r < references_; ++r) {
      const CachedReference& c = reference_cache_[static_cast<std::size_t>(r)];
      if (c.trajectory == trajectory && c.time == t) return c.sample;
    }
    // A new entry; once all K are taken (refill rounds), the last one is reused.
    CachedReference& c = reference_cache_[static_cast<std::size_t>(std::min(references_, K - 1))];
    references_ = std::min(references_ + 1, K);
    c.trajectory = trajectory;
    c.time = t;
    c.sample = trajectory->Evaluate(t);
    return c.sample;
  }

  // Every lane at the start of a control step takes it, with the nominal points of the lanes
  // evaluated together; lanes refilled meanwhile take theirs in another round.
  void ControlSteps() {
    references_ = 0;
    for (;;) {
      std::array<bool, K> pending{};
      Mask<K> law_lanes{};
      bool any = false, any_batched = false;
      for (int i = 0; i < K; ++i) {
        Lane& lane = lanes_[static_cast<std::size_t>(i)];
        while (lane.run && lane.needs_control &&
               !lane.run->BeginControlStep(stop_, &Reference(i))) {
          End(i);
        }
        if (!lane.run || !lane.needs_control) continue;
        pending[static_cast<std::size_t>(i)] = any = true;
        if (!lane.batched_point) continue;
        any_batched = true;
        const ControllerInput& in = lane.run->input();
        for (int r = 0; r < 5; ++r) q_[r].Set(i, in.q[r]);
        for (int r = 0; r < 4; ++r) v_[r].Set(i, in.v[r]);
        if (!lane.batched_law) continue;
        law_lanes.Set(i, true);
        for (int r = 0; r < 4; ++r) {
          reference_position_[r].Set(i, in.reference.position[r]);
          reference_velocity_[r].Set(i, in.reference.velocity[r]);
          reference_acceleration_[r].Set(i, in.reference.acceleration[r]);
        }
      }
      if (!any) return;
      if (any_batched) PrepareLinearizationLanes<K>(isa_, nominal_, q_, v_, &points_);
      if (law_lanes.Any()) StepLaws(law_lanes);
      for (int i = 0; i < K; ++i) {
        Lane& lane = lanes_[static_cast<std::size_t>(i)];
        if (!pending[static_cast<std::size_t>(i)]) continue;
        lane.needs_control = false;
        bool going = false;
        if (lane.batched_law) {
          WriteLawOutput(i, &lane.run->output());
          going = lane.run->ApplyControl(nullptr);
        } else if (lane.batched_point) {
          ExtractLane(points_, i, &point_);
          going = lane.run->FinishControlStep(&point_, nullptr);
        } else {
          going = lane.run->FinishControlStep(nullptr, nullptr);
        }
        if (going) {
          lane.substep = 0;
        } else {
          End(i);
        }
      }
    }
  }

  // The law of every lane in `lanes` (at the points just prepared); a lane at its run's first
  // step starts its observers there first, as Controller::Reset does.
  void StepLaws(Mask<K> lanes) {
    for (int i = 0; i < K; ++i) {
      if (lanes[i] && lanes_[static_cast<std::size_t>(i)].run->step() == 0) {
        ResetAdrcLawLane(points_, i, &law_state_);
      }
    }
    StepAdrcLawLanes<K>(isa_, law_, points_, reference_position_, reference_velocity_,
                        reference_acceleration_, lanes, &law_state_, &law_out_);
  }

  // What ApplyControl reads of lane i's law output, written into its run's controller output
  // (a traced run, which would read the rest, runs alone: batch_runner.h).
  void WriteLawOutput(int i, ControllerOutput* out) const {
    for (int r = 0; r < 4; ++r) out->torque[r] = law_out_.torque[r][i];
    out->saturated = law_out_.saturated[i];
    out->jacobian_sigma_min = points_.sigma_min[i];
  }

  // One plant substep of every lane with a run; idle lanes integrate a state at rest.
  void PlantSubstep() {
    Eigen::Vector4d torque;
    Eigen::Vector2d force;
    for (int i = 0; i < K; ++i) {
      Lane& lane = lanes_[static_cast<std::size_t>(i)];
      if (lane.run) {
        lane.run->BeginSubstep(lane.substep, &torque, &force);
        const PlantState& x = lane.run->state();
        for (int r = 0; r < 5; ++r) x_.q[r].Set(i, x.q[r]);
        for (int r = 0; r < 4; ++r) x_.v[r].Set(i, x.v[r]);
      } else {
        torque.setZero();
        force.setZero();
        for (int r = 0; r < 5; ++r) x_.q[r].Set(i, 0.0);
        for (int r = 0; r < 4; ++r) x_.v[r].Set(i, 0.0);
      }
      for (int r = 0; r < 4; ++r) torque_[r].Set(i, torque[r]);
      for (int r = 0; r < 2; ++r) force_[r].Set(i, force[r]);
    }
    Rk4StepLanes<K>(isa_, plant_, plant_step_, torque_, force_, &x_);
    for (int i = 0; i < K; ++i) {
      Lane& lane = lanes_[static_cast<std::size_t>(i)];
      if (!lane.run) continue;
      PlantState& x = lane.run->state();
      for (int r = 0; r < 5; ++r) x.q[r] = x_.q[r][i];
      for (int r = 0; r < 4; ++r) x.v[r] = x_.v[r][i];
      lane.run->EndSubstep();
      if (++lane.substep < lane.run->substeps()) continue;
      if (lane.run->NextControlStep()) {
        lane.needs_control = true;
      } else {
        End(i);
      }
    }
  }

  struct CachedReference {
    const TaskTrajectory* trajectory = nullptr;
    double time = 0.0;
    TaskSample sample;
  };

  LaneJobSource& source_;
  InstructionSet isa_;
  const volatile bool* stop_;
  // The fuzzy-adrc / adrc law runs in the lanes from 4 lanes of AVX2 up. With 2 lanes, or on
  // SSE2, the whole loop was slower with it (the lanes' copies and look-ups outweigh the shared
  // arithmetic; docs/speed-log.md § The control law in lanes), and each lane calls its controller
  // instead: the same bits either way.
  const bool law_in_lanes_;
  std::array<Lane, K> lanes_;
  int active_ = 0;
  double plant_step_ = 0.0;
  PlantLaneParameters<K> plant_;
  NominalLaneParameters<K> nominal_;
  PlantStateOf<Lanes<K>> x_;
  Vec4<Lanes<K>> torque_;
  Vec2<Lanes<K>> force_;
  Vec5<Lanes<K>> q_;
  Vec4<Lanes<K>> v_;
  LinearizationPointOf<Lanes<K>> points_;
  LinearizationPoint point_;
  AdrcLawOf<Lanes<K>> law_;
  AdrcLawStateOf<Lanes<K>> law_state_;
  AdrcLawOutputOf<Lanes<K>> law_out_;
  Vec4<Lanes<K>> reference_position_, reference_velocity_, reference_acceleration_;
  std::array<CachedReference, K> reference_cache_;
  int references_ = 0;  // entries of reference_cache_ valid in this tick
};

template <int K>
void RunLanes(LaneJobSource& source, InstructionSet isa, const volatile bool* stop) {
  // On the heap: K runs' state is about 8.4 kB each, too much for a worker thread's stack.
  std::make_unique<LaneEngine<K>>(source, isa, stop)->Run();
}

}  // namespace

void RunClosedLoopsInLanes(LaneJobSource& source, const LaneOptions& options,
                           const volatile bool* stop) {
  const int lanes = options.lanes == 0 ? NaturalLanes(options.isa) : options.lanes;
  switch (lanes) {
    case 2:
      return RunLanes<2>(source, options.isa, stop);
    case 4:
      return RunLanes<4>(source, options.isa, stop);
    case 8:
      return RunLanes<8>(source, options.isa, stop);
    default:
      break;
  }
  LaneJob job;
  while (source.Next(0, &job)) {
    source.Finish(job, RunClosedLoop(*job.scenario, *job.controller, job.seed, nullptr, stop));
  }
}

}  // namespace adrc
