#include "optim/tuner/pareto_sweep.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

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

TuneJob NextParetoPointJob(const TuneJob& job, const ParetoOptions& options,
                           const std::vector<ParetoPoint>& finished, double* epsilon) {
  const int k = static_cast<int>(finished.size());
  *epsilon = k == 0 ? std::numeric_limits<double>::infinity()
                    : SweepEpsilon(finished.front().metric, finished.front().lowest_metric, k,
                                   options.points);
  if (k == 0) return ParetoPointJob(job, options, k, *epsilon, job.scenario.controller);
  const std::vector<double>* x = &finished.back().best_x;
  double best = std::numeric_limits<double>::infinity();
  for (const ParetoPoint& p : finished) {
    for (const FrontCandidate& c : p.archive) {
      if (c.metric <= *epsilon && c.objective < best) {
        best = c.objective;
        x = &c.x;
      }
    }
  }
  return ParetoPointJob(job, options, k, *epsilon, job.space.Apply(job.scenario.controller, *x));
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

}  // namespace

ParetoResult RunParetoSweep(const TuneJob& job, const ParetoOptions& options,
                            const ParetoRunOptions& run) {
  if (std::string e = ValidateParetoOptions(options, job.tuner.budget); !e.empty())
    throw std::invalid_argument("RunParetoSweep: " + e);
  ParetoResult result;
  result.points = run.finished;
  for (int k = static_cast<int>(result.points.size()); k < options.points; ++k) {
    double epsilon = 0.0;
    const TuneJob point_job = NextParetoPointJob(job, options, result.points, &epsilon);
    TuneRunOptions o;
    o.threads = run.threads;
    o.checkpoint_every = run.checkpoint_every;
    o.stop = run.stop;
    o.evaluator = run.evaluator;
    if (k == static_cast<int>(run.finished.size())) o.replay = run.replay;
    o.checkpoint = [&](const std::vector<TuningRecord>& h) {
      if (run.checkpoint) run.checkpoint(result.points, k, h);
    };
    o.progress = [&](const TuningRecord&, const std::vector<TuningRecord>& h) {
      if (run.progress) run.progress(k, h);
    };
    const TuneJobResult r = RunTuneJob(point_job, o);
    if (r.interrupted()) {
      result.interrupted = true;
      break;
    }
    result.points.push_back(PointOf(k, epsilon, r));
    if (run.point_done) run.point_done(result.points.back(), point_job, r);
  }
  Mark(&result);
  return result;
}

}  // namespace adrc
