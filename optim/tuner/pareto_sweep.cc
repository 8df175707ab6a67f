#include "optim/tuner/pareto_sweep.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "src/batch/batch_runner.h"
#include "src/batch/gathering_evaluator.h"

namespace adrc {

std::string ParseParetoMetric(const std::string& name, ConstraintMetric* out) {
  const std::string allowed = "allowed: total_variation, rms_torque, peak_after_start";
  ConstraintMetric m;
  if (!ParseConstraintMetric(name, "--pareto", &m).empty() || m == ConstraintMetric::kSaturation)
    return "--pareto = \"" + name + "\": not a metric of a front; " + allowed;
  *out = m;
  return {};
}

std::string ValidateParetoOptions(const ParetoOptions& o, int budget) {
  if (o.metric == ConstraintMetric::kSaturation)
    return "--pareto = saturation: not a metric of a front; allowed: total_variation, "
           "rms_torque, peak_after_start";
  if (o.points < 2 || o.points > kMaxParetoPoints)
    return "--points = " + std::to_string(o.points) + ": must be in [2, " +
           std::to_string(kMaxParetoPoints) + "]";
  if (2 * o.points > budget)
    return "--points = " + std::to_string(o.points) +
           ": at most --budget / 2 = " + std::to_string(budget / 2) +
           " (each point needs evaluations of its own)";
  return {};
}

TuneJob ParetoPointJob(const TuneJob& job, const ParetoOptions& options, int k, double epsilon,
                       const ControllerConfig& start) {
  TuneJob p = job;
  DeploymentConstraint bound;
  bound.metric = options.metric;
  bound.limit = epsilon;
  p.objective.constraints.push_back(bound);
  const int share = job.tuner.budget / options.points;
  p.tuner.budget = k == 0 ? job.tuner.budget - (options.points - 1) * share : share;
  if (k > 0) {
    p.scenario.controller = start;
    for (SearchDimension& d : p.space.dimensions) d.start.reset();
    p.tuner.global_algorithm = "none";
    if (p.tuner.local_algorithm == "none") p.tuner.local_algorithm = "LN_COBYLA";
  }
  return p;
}

std::string ParseParetoStart(const std::string& name, ParetoStart* out) {
  if (name == "chain") {
    *out = ParetoStart::kChain;
  } else if (name == "first") {
    *out = ParetoStart::kFirstPoint;
  } else {
    return "--pareto-start = \"" + name + "\": allowed: chain, first";
  }
  return {};
}

std::string_view ParetoStartName(ParetoStart start) {
  return start == ParetoStart::kChain ? "chain" : "first";
}

TuneJob ParetoPointJobAt(const TuneJob& job, const ParetoOptions& options,
                         const std::vector<ParetoPoint>& finished, int k, double* epsilon) {
  const bool chain = options.start == ParetoStart::kChain;
  if (k < 0 || k >= options.points ||
      (chain ? static_cast<int>(finished.size()) != k
             : k > 0 && (finished.empty() || finished.front().index != 0))) {
    throw std::invalid_argument("ParetoPointJobAt: point " + std::to_string(k) +
                                " cannot start from the finished points given");
  }
  if (k == 0) {
    *epsilon = std::numeric_limits<double>::infinity();
    return ParetoPointJob(job, options, k, *epsilon, job.scenario.controller);
  }
  const ParetoPoint& first = finished.front();
  *epsilon = SweepEpsilon(first.metric, first.lowest_metric, k, options.points);
  const std::vector<double>* x = chain ? &finished.back().best_x : &first.best_x;
  double best = std::numeric_limits<double>::infinity();
  for (const ParetoPoint& p : finished) {
    if (!chain && p.index != 0) continue;
    for (const FrontCandidate& c : p.archive) {
      if (c.metric <= *epsilon && c.objective < best) {
        best = c.objective;
        x = &c.x;
      }
    }
  }
  return ParetoPointJob(job, options, k, *epsilon, job.space.Apply(job.scenario.controller, *x));
}

std::vector<int> PointsUnderWay(const ParetoOptions& options,
                                const std::vector<ParetoPoint>& finished) {
  const int n = static_cast<int>(finished.size());
  if (options.start == ParetoStart::kChain || n == 0 || finished.front().index != 0) {
    if (n < options.points) return {options.start == ParetoStart::kChain ? n : 0};
    return {};
  }
  std::vector<int> out;
  for (int k = 1; k < options.points; ++k) {
    if (std::none_of(finished.begin(), finished.end(),
                     [k](const ParetoPoint& p) { return p.index == k; }))
      out.push_back(k);
  }
  return out;
}

TuneJob NextParetoPointJob(const TuneJob& job, const ParetoOptions& options,
                           const std::vector<ParetoPoint>& finished, double* epsilon) {
  return ParetoPointJobAt(job, options, finished, static_cast<int>(finished.size()), epsilon);
}

namespace {

// The point's figures from its job's result; the front's metric is its last constraint.
ParetoPoint PointOf(int k, double epsilon, const TuneJobResult& r) {
  ParetoPoint p;
  p.index = k;
  p.epsilon = epsilon;
  p.best_x = r.summary.best_x;
  p.objective = r.summary.final_objective;
  p.metric = r.summary.best_constraints.back();
  p.feasible = r.summary.feasible;
  p.evaluations = r.summary.evaluations;
  if (r.validation) {
    p.validation_objective = r.validation->best.objective;
    p.validation_metric = r.validation->best.constraint_values.back();
  }
  p.lowest_metric = p.metric;
  std::vector<const TuningRecord*> completed;
  std::vector<FrontPoint> figures;
  for (const TuningRecord& h : r.history) {
    if (h.diverged != 0) continue;
    p.lowest_metric = std::min(p.lowest_metric, h.constraints.back());
    completed.push_back(&h);
    figures.push_back({h.objective, h.constraints.back()});
  }
  MarkFront(&figures);
  for (std::size_t i = 0; i < figures.size(); ++i) {
    if (!figures[i].dominated)
      p.archive.push_back({completed[i]->x, figures[i].objective, figures[i].metric});
  }
  return p;
}

void Mark(ParetoResult* result) {
  std::vector<FrontPoint> front;
  for (const ParetoPoint& p : result->points) front.push_back({p.objective, p.metric});
  result->knee = MarkFront(&front);
  for (std::size_t i = 0; i < front.size(); ++i) {
    result->points[i].dominated = front[i].dominated;
    result->points[i].knee = front[i].knee;
  }
}

// A lock on `m` if there is one (the points' callbacks when they run at once), else none.
std::unique_lock<std::mutex> LockIfShared(std::mutex* m) {
  return m != nullptr ? std::unique_lock<std::mutex>(*m) : std::unique_lock<std::mutex>();
}

// The tune options of point k (callbacks forwarded with its index, replay if any).
TuneRunOptions PointRunOptions(const ParetoRunOptions& run, const TuneJob& point_job, int k,
                               const RunEvaluator* evaluator, std::mutex* callbacks) {
  TuneRunOptions o;
  o.threads = run.threads;
  o.checkpoint_every = run.checkpoint_every;
  o.stop = run.stop;
  o.evaluator = evaluator;
  if (auto it = run.replay.find(k); it != run.replay.end()) o.replay = it->second;
  o.checkpoint = [&run, &point_job, k, callbacks](const std::vector<TuningRecord>& h) {
    if (!run.checkpoint) return;
    const std::unique_lock<std::mutex> lock = LockIfShared(callbacks);
    run.checkpoint(point_job, k, h);
  };
  o.progress = [&run, k, callbacks](const TuningRecord&, const std::vector<TuningRecord>& h) {
    if (!run.progress) return;
    const std::unique_lock<std::mutex> lock = LockIfShared(callbacks);
    run.progress(k, h);
  };
  return o;
}

// Point after point up to `end` (exclusive), each from the ones before (kChain; point 0).
void RunChain(const TuneJob& job, const ParetoOptions& options, const ParetoRunOptions& run,
              int end, ParetoResult* result) {
  for (int k = static_cast<int>(result->points.size()); k < end; ++k) {
    double epsilon = 0.0;
    const TuneJob point_job = NextParetoPointJob(job, options, result->points, &epsilon);
    const TuneJobResult r =
        RunTuneJob(point_job, PointRunOptions(run, point_job, k, run.evaluator, nullptr));
    if (r.interrupted()) {
      result->interrupted = true;
      return;
    }
    result->points.push_back(PointOf(k, epsilon, r));
    if (run.point_done) run.point_done(result->points.back(), point_job, r);
  }
}

// A point of a kFirstPoint sweep still to run: its index, bound and tune job.
struct PendingPoint {
  int k;
  double epsilon;
  TuneJob job;
};

std::vector<PendingPoint> PendingPoints(const TuneJob& job, const ParetoOptions& options,
                                        const std::vector<ParetoPoint>& finished) {
  std::vector<PendingPoint> pending;
  for (const int k : PointsUnderWay(options, finished)) {
    PendingPoint p{k, 0.0, {}};
    p.job = ParetoPointJobAt(job, options, finished, k, &p.epsilon);
    pending.push_back(std::move(p));
  }
  return pending;
}

// kFirstPoint after point 0: the unfinished points at once, one thread each, their
// evaluations gathered into shared batches by this thread (the one that may call MPI).
void RunAtOnce(const TuneJob& job, const ParetoOptions& options, const ParetoRunOptions& run,
               ParetoResult* result) {
  const std::vector<PendingPoint> pending = PendingPoints(job, options, result->points);
  std::optional<BatchRunner> local;
  if (run.evaluator == nullptr) local.emplace(run.threads);
  GatheringEvaluator gather(run.evaluator ? *run.evaluator : *local,
                            static_cast<int>(pending.size()));
  std::mutex callbacks;
  std::vector<ParetoPoint> fresh;
  std::exception_ptr error;
  std::vector<std::thread> threads;
  auto point = [&](std::size_t i) {
    const PendingPoint& p = pending[i];
    try {
      std::optional<TuneJobResult> r;
      {
        GatheringEvaluator::Membership member(gather, static_cast<int>(i));
        r = RunTuneJob(p.job, PointRunOptions(run, p.job, p.k, &gather.Client(static_cast<int>(i)),
                                              &callbacks));
      }  // left: the other points' batches need not wait for this one's files
      std::lock_guard<std::mutex> lock(callbacks);
      if (r->interrupted()) {
        result->interrupted = true;
        return;
      }
      fresh.push_back(PointOf(p.k, p.epsilon, *r));
      if (run.point_done) run.point_done(fresh.back(), p.job, *r);
    } catch (...) {
      std::lock_guard<std::mutex> lock(callbacks);
      if (!error) error = std::current_exception();
    }
  };
  for (std::size_t i = 0; i < pending.size(); ++i) {
    try {
      threads.emplace_back(point, i);
    } catch (...) {  // no thread for points i on: they leave, the others still finish
      std::lock_guard<std::mutex> lock(callbacks);
      if (!error) error = std::current_exception();
      for (std::size_t j = i; j < pending.size(); ++j) gather.Leave(static_cast<int>(j));
      break;
    }
  }
  gather.Serve();
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  result->points.insert(result->points.end(), fresh.begin(), fresh.end());
  std::sort(result->points.begin(), result->points.end(),
            [](const ParetoPoint& a, const ParetoPoint& b) { return a.index < b.index; });
}

}  // namespace

ParetoResult RunParetoSweep(const TuneJob& job, const ParetoOptions& options,
                            const ParetoRunOptions& run) {
  if (std::string e = ValidateParetoOptions(options, job.tuner.budget); !e.empty())
    throw std::invalid_argument("RunParetoSweep: " + e);
  ParetoResult result;
  result.points = run.finished;
  if (options.start == ParetoStart::kChain) {
    RunChain(job, options, run, options.points, &result);
  } else {
    if (result.points.empty()) RunChain(job, options, run, 1, &result);
    if (!result.interrupted) RunAtOnce(job, options, run, &result);
  }
  Mark(&result);
  return result;
}

}  // namespace adrc
