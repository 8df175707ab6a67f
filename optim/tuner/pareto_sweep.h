#pragma once
// The Pareto front of a tune job (`adrc tune --pareto METRIC --points N`, docs/tuning.md): the
// training objective J against a deployment metric m by an ε-constraint sweep.
//
//   point 0       the job itself, m only monitored: the unconstrained optimum (J_0, m_0)
//   point k ≥ 1   minimize J subject to m ≤ ε_k (a deployment constraint on the max over the
//                 training runs, beside the job's own constraints), ε_k from m_0 down to the
//                 least m point 0 saw (pareto_front.h, SweepEpsilon); warm-started: the local
//                 stage alone (the job's local algorithm, default LN_COBYLA) from the best
//                 evaluation of the points before that meets m ≤ ε_k (each point keeps the
//                 non-dominated evaluations of its history, its archive), or, if none does,
//                 from point k − 1's best gains
//   --pareto-start first (ParetoStart::kFirstPoint): point k ≥ 1 is warm-started from point
//                 0's archive alone (its best evaluation meeting m ≤ ε_k, else point 0's best),
//                 so points 1 … N − 1 are independent and run at once, their evaluations
//                 side by side in shared batches (gathering_evaluator.h: on one machine the
//                 lanes and threads stay full, under MPI every rank works on all points). The
//                 price: a point no longer starts from a neighbour's better-placed solution,
//                 so its local search may need more of its share to reach the same front.
//   budget        B split evenly, ⌊B/N⌋ per point, the remainder to point 0 (its global stage)
// Every point is a tune job of its own (tune_job.h) on the same training and validation runs:
// its best is the best feasible evaluation, validated on the held-out runs. Then MarkFront
// marks the dominated points and the knee.
//
// Resume: the finished points are taken as they are (not recomputed), the points under way
// replay their histories (like a tune), so the front equals that of an uninterrupted sweep.
// Either way a point's result is that of its tune job run alone: the same for any number of
// threads or ranks.

#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "optim/tuner/pareto_front.h"
#include "optim/tuner/tune_job.h"

namespace adrc {

/// Where the points after the first start (header comment).
enum class ParetoStart {
  kChain,       ///< from the best of the points before (sequential)
  kFirstPoint,  ///< from point 0's archive (points 1 … N − 1 at once)
};

struct ParetoOptions {
  ConstraintMetric metric = ConstraintMetric::kTotalVariation;
  int points = 5;  ///< in [2, kMaxParetoPoints], at most budget / 2
  ParetoStart start = ParetoStart::kChain;
};

inline constexpr int kMaxParetoPoints = 50;

/// Empty when valid, else a message naming --pareto or --points with what is allowed.
std::string ValidateParetoOptions(const ParetoOptions& options, int budget);
/// Parses the --pareto metric (total_variation, rms_torque, peak_after_start).
std::string ParseParetoMetric(const std::string& name, ConstraintMetric* out);
/// Parses --pareto-start (chain, first); empty when valid, else a message naming it.
std::string ParseParetoStart(const std::string& name, ParetoStart* out);
std::string_view ParetoStartName(ParetoStart start);

/// An evaluation kept for warm starts: its point and training figures.
struct FrontCandidate {
  std::vector<double> x;
  double objective = 0.0, metric = 0.0;
};

struct ParetoPoint {
  int index = 0;
  double epsilon = std::numeric_limits<double>::infinity();  ///< the bound on m (∞: none)
  std::vector<double> best_x;                                ///< unit cube
  double objective = 0.0, metric = 0.0;                      ///< training J and m
  double validation_objective = 0.0, validation_metric = 0.0;
  bool feasible = true;
  int evaluations = 0;
  /// Point 0 only: the least m of its completed evaluations (the sweep's lower end).
  double lowest_metric = 0.0;
  /// The non-dominated (J, m) evaluations of the point's history that did not diverge.
  std::vector<FrontCandidate> archive;
  bool dominated = false, knee = false;
};

/// The tune job of point k (constraint m ≤ epsilon appended; budget; warm start from
/// `start` for k ≥ 1, local stage only).
TuneJob ParetoPointJob(const TuneJob& job, const ParetoOptions& options, int k, double epsilon,
                       const ControllerConfig& start);
/// The job of point k (its ε from point 0, its warm start as above) from the finished points
/// (in index order): with kChain they must be points 0 … k − 1, with kFirstPoint they must
/// include point 0 for k ≥ 1. Throws std::invalid_argument otherwise.
TuneJob ParetoPointJobAt(const TuneJob& job, const ParetoOptions& options,
                         const std::vector<ParetoPoint>& finished, int k, double* epsilon);
/// The points that run next after `finished` (in index order), the ones an interrupted sweep
/// may have had under way: with kChain the one after them, with kFirstPoint point 0 if it is
/// not finished, else every unfinished point.
std::vector<int> PointsUnderWay(const ParetoOptions& options,
                                const std::vector<ParetoPoint>& finished);
/// ParetoPointJobAt of the point after the finished ones (k = finished.size()).
TuneJob NextParetoPointJob(const TuneJob& job, const ParetoOptions& options,
                           const std::vector<ParetoPoint>& finished, double* epsilon);

struct ParetoRunOptions {
  int threads = 0;
  int checkpoint_every = 10;
  const volatile bool* stop = nullptr;
  const RunEvaluator* evaluator = nullptr;  ///< as TuneRunOptions::evaluator
  std::vector<ParetoPoint> finished;        ///< points of an interrupted sweep, in index order
  /// The histories of points under way when it stopped, by point index.
  std::map<int, std::vector<TuningRecord>> replay;
  /// A point under way (its job, index and history), every checkpoint_every evaluations.
  std::function<void(const TuneJob& point_job, int point, const std::vector<TuningRecord>& history)>
      checkpoint;
  /// After every new evaluation of a point under way (progress lines).
  std::function<void(int point, const std::vector<TuningRecord>& history)> progress;
  /// A point finished: its job and result (to write its tune outputs).
  std::function<void(const ParetoPoint&, const TuneJob&, const TuneJobResult&)> point_done;
  // With kFirstPoint these three are called from the points' threads, one call at a time.
};

struct ParetoResult {
  std::vector<ParetoPoint> points;  ///< finished points in index order, marked at the end
  bool interrupted = false;
  std::optional<std::size_t> knee;
};

/// Runs (or continues) the sweep. Throws std::invalid_argument on a bad job or options.
ParetoResult RunParetoSweep(const TuneJob& job, const ParetoOptions& options,
                            const ParetoRunOptions& run);

}  // namespace adrc
