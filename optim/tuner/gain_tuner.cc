#include "optim/tuner/gain_tuner.h"

#include <nlopt.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlopt.hpp>

#include "src/common/number_format.h"

namespace adrc {

namespace {

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool ParseAlgorithm(const std::string& name, nlopt::algorithm* out) {
  const int a = nlopt_algorithm_from_string(name.c_str());
  if (a < 0) return false;
  *out = static_cast<nlopt::algorithm>(a);
  return true;
}

bool IsGlobal(const std::string& name) { return name.rfind("G", 0) == 0; }
bool NeedsGradient(const std::string& name) {
  return name.size() > 1 && name[1] == 'D';  // GD_*, LD_*
}

bool HasLimit(const DeploymentConstraint& c) { return std::isfinite(c.limit); }

/// Thrown from the objective to unwind NLopt on a stop request.
struct StopRequested {};

}  // namespace

std::string_view TuningTerminationName(TuningTermination t) {
  switch (t) {
    case TuningTermination::kBudgetExhausted:
      return "budget_exhausted";
    case TuningTermination::kConverged:
      return "converged";
    case TuningTermination::kTimeLimit:
      return "time_limit";
    case TuningTermination::kInterrupted:
      return "interrupted";
    case TuningTermination::kFailure:
      return "failure";
  }
  return "failure";
}

std::string ValidateTunerOptions(const TunerOptions& o) {
  const std::string hint =
      " (NLopt names such as GN_CRS2_LM, GN_ISRES, GN_DIRECT_L, GN_ESCH, G_MLSL_LDS, LN_BOBYQA, "
      "LN_SBPLX, LN_NELDERMEAD, LN_COBYLA; or none)";
  nlopt::algorithm a;
  if (o.global_algorithm != "none") {
    if (!ParseAlgorithm(o.global_algorithm, &a))
      return "--algorithm global = \"" + o.global_algorithm + "\": unknown NLopt algorithm" + hint;
    if (!IsGlobal(o.global_algorithm))
      return "--algorithm global = \"" + o.global_algorithm +
             "\": not a global algorithm (global names start with G)";
    if (NeedsGradient(o.global_algorithm))
      return "--algorithm global = \"" + o.global_algorithm +
             "\": needs gradients, which a simulation objective does not have (use GN_*)";
  }
  if (o.local_algorithm != "none") {
    if (!ParseAlgorithm(o.local_algorithm, &a))
      return "--algorithm local = \"" + o.local_algorithm + "\": unknown NLopt algorithm" + hint;
    if (NeedsGradient(o.local_algorithm) || IsGlobal(o.local_algorithm))
      return "--algorithm local = \"" + o.local_algorithm +
             "\": must be a derivative-free local algorithm (LN_*)";
  }
  if (o.global_algorithm == "none" && o.local_algorithm == "none")
    return "--algorithm: both stages are none; give at least one algorithm";
  if (o.budget < 1) return "--budget = " + std::to_string(o.budget) + ": must be >= 1";
  if (!(o.global_fraction >= 0.0 && o.global_fraction <= 1.0))
    return "global fraction = " + FormatNumber(o.global_fraction) + ": must be in [0, 1]";
  if (!(o.time_limit >= 0.0 && std::isfinite(o.time_limit)))
    return "--time-limit = " + FormatNumber(o.time_limit) + ": must be >= 0 (0 = none)";
  return {};
}

bool AcceptsConstraints(const std::string& name) {
  return name == "LN_COBYLA" || name == "GN_ISRES" || name == "GN_ORIG_DIRECT" ||
         name == "GN_ORIG_DIRECT_L";
}

std::string ValidateConstrainedTunerOptions(const TunerOptions& o) {
  if (o.global_algorithm == "none" || AcceptsConstraints(o.global_algorithm)) return {};
  return "--algorithm global = \"" + o.global_algorithm +
         "\": cannot take the --constraint inequality constraints; global algorithms that can: "
         "GN_ISRES, GN_ORIG_DIRECT, GN_ORIG_DIRECT_L, or none (a local algorithm other than "
         "LN_COBYLA runs inside AUGLAG)";
}

double GainTuner::Violation(const TuningRecord& r) const {
  double v = 0.0;
  for (std::size_t i = 0; i < constraints_.size() && i < r.constraints.size(); ++i) {
    if (HasLimit(constraints_[i])) v = std::max(v, constraints_[i].Normalized(r.constraints[i]));
  }
  return v;
}

const TuningRecord& GainTuner::EvaluateShared(const std::vector<double>& x,
                                              const std::string& stage, int callback) {
  const auto k = static_cast<std::size_t>(callback);
  if (!history_.empty() && !served_[k] && history_.back().x == x &&
      history_.back().stage == stage) {
    served_[k] = true;
    return history_.back();
  }
  Evaluate(x, stage);
  served_ = {false, false};
  served_[k] = true;
  return history_.back();
}

double GainTuner::Evaluate(const std::vector<double>& x, const std::string& stage) {
  const std::size_t n = history_.size();
  if (n < replay_.size()) {
    // Replaying a checkpoint: the optimizer must ask for the same point it asked for before.
    const TuningRecord& r = replay_[n];
    bool same = r.x.size() == x.size() && r.stage == stage;
    for (std::size_t i = 0; same && i < x.size(); ++i) same = r.x[i] == x[i];
    if (same) {
      TuningRecord copy = r;
      copy.replayed = true;
      copy.wall_time = 0.0;
      history_.push_back(copy);
      return r.objective;
    }
    replay_.clear();  // diverged from the checkpoint (e.g. another NLopt build): evaluate anew
  }
  if (stop_ != nullptr && *stop_) {
    stop_requested_ = true;
    throw StopRequested{};
  }
  // AUGLAG may ask for one evaluation beyond its maxeval: with constraints the budget is a hard
  // cap (without, NLopt keeps to it and nothing changes).
  if (Constrained() && static_cast<int>(n) >= options_.budget) {
    budget_reached_ = true;
    throw StopRequested{};
  }
  if (options_.time_limit > 0 && Now() - start_time_ > options_.time_limit) {
    time_exceeded_ = true;
    throw StopRequested{};
  }
  const TuningObjective::Evaluation e = objective_(x, stop_);
  if (e.interrupted) {
    stop_requested_ = true;
    throw StopRequested{};
  }
  TuningRecord r;
  r.index = static_cast<int>(n);
  r.stage = stage;
  r.x = x;
  r.objective = e.objective;
  r.diverged = e.diverged;
  r.constraints = e.constraint_values;
  r.wall_time = Now() - start_time_;
  history_.push_back(r);
  if (observer_) observer_(history_.back(), history_);
  return r.objective;
}

namespace {

// The stage's optimizer on the unit cube, NLopt's RNG seeded first; G_MLSL* get the local
// algorithm (default LN_BOBYQA) as their local optimizer; `constrained`: see AUGLAG above.
nlopt::opt MakeStageOptimizer(nlopt::algorithm algorithm, const std::string& stage,
                              const std::string& algorithm_name, int budget, int dimension,
                              const TunerOptions& options, bool constrained) {
  const auto n = static_cast<unsigned>(dimension);
  nlopt::srand(options.seed);
  // A constrained local stage whose algorithm cannot take constraints runs inside AUGLAG.
  const bool wrap = constrained && stage == "local" && !AcceptsConstraints(algorithm_name);
  nlopt::opt opt(wrap ? nlopt::AUGLAG : algorithm, n);
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_maxeval(budget);
  if (stage == "local") {
    opt.set_initial_step(0.1);
    opt.set_xtol_rel(1e-4);
  }
  if (wrap) {
    nlopt::opt sub(algorithm, n);
    sub.set_initial_step(0.1);
    sub.set_xtol_rel(1e-4);
    opt.set_local_optimizer(sub);
  }
  if (algorithm_name.rfind("G_MLSL", 0) == 0) {
    nlopt::algorithm local_algorithm = nlopt::LN_BOBYQA;
    if (options.local_algorithm != "none")
      ParseAlgorithm(options.local_algorithm, &local_algorithm);
    nlopt::opt local(local_algorithm, n);
    local.set_xtol_rel(1e-3);
    local.set_maxeval(std::max(10, budget / 10));
    opt.set_local_optimizer(local);
  }
  return opt;
}

}  // namespace

const TuningRecord& GainTuner::Best() const {
  return *std::min_element(history_.begin(), history_.end(),
                           [this](const TuningRecord& a, const TuningRecord& b) {
                             const double va = Violation(a), vb = Violation(b);
                             return va != vb ? va < vb : a.objective < b.objective;
                           });
}

bool GainTuner::Constrained() const {
  return std::any_of(constraints_.begin(), constraints_.end(), HasLimit);
}

void GainTuner::AddConstraints(nlopt::opt* opt, StageContext* context) {
  if (!Constrained()) return;
  std::vector<double> tolerances;
  for (const DeploymentConstraint& c : constraints_)
    if (HasLimit(c)) tolerances.push_back(0.0);
  opt->add_inequality_mconstraint(
      [](unsigned m, double* result, unsigned dim, const double* x, double* grad, void* data) {
        (void)grad;
        auto* c = static_cast<StageContext*>(data);
        const TuningRecord& r =
            c->self->EvaluateShared(std::vector<double>(x, x + dim), c->stage, 1);
        unsigned k = 0;
        for (std::size_t i = 0; i < c->self->constraints_.size() && k < m; ++i) {
          const DeploymentConstraint& dc = c->self->constraints_[i];
          if (HasLimit(dc)) result[k++] = dc.Normalized(r.constraints.at(i));
        }
      },
      context, tolerances);
}

void GainTuner::RunStage(const std::string& stage, const std::string& algorithm_name, int budget,
                         int dimension, int* last_result, std::string* message) {
  const int used = static_cast<int>(history_.size());
  if (algorithm_name == "none" || budget <= 0) return;
  nlopt::algorithm algorithm = nlopt::LN_BOBYQA;  // validated in ValidateTunerOptions
  if (!ParseAlgorithm(algorithm_name, &algorithm)) return;
  nlopt::opt opt = MakeStageOptimizer(algorithm, stage, algorithm_name, budget, dimension, options_,
                                      Constrained());
  StageContext ctx{this, stage};
  served_ = {true, true};
  opt.set_min_objective(
      [](unsigned dim, const double* x, double* grad, void* data) -> double {
        (void)grad;
        auto* c = static_cast<StageContext*>(data);
        const std::vector<double> point(x, x + dim);
        if (!c->self->Constrained()) return c->self->Evaluate(point, c->stage);
        return c->self->EvaluateShared(point, c->stage, 0).objective;
      },
      &ctx);
  AddConstraints(&opt, &ctx);
  std::vector<double> x = Best().x;
  double f = 0.0;
  nlopt::result result = nlopt::FAILURE;
  bool stopped = false;
  try {
    result = opt.optimize(x, f);
  } catch (const nlopt::forced_stop&) {
    stopped = !budget_reached_;
    result = nlopt::MAXEVAL_REACHED;
  } catch (const nlopt::roundoff_limited&) {
    result = nlopt::ROUNDOFF_LIMITED;
  } catch (const std::exception& e) {
    // NLopt wraps exceptions thrown by the objective; a stop request is one of those.
    stopped = stop_requested_ || time_exceeded_;
    result = budget_reached_ ? nlopt::MAXEVAL_REACHED : nlopt::FAILURE;
    if (!budget_reached_ && !stopped)
      *message += stage + " stage (" + algorithm_name + ") failed: " + e.what() + ". ";
  }
  // Some algorithms end "normally" (e.g. MAXEVAL_REACHED) after a stop request: the stage was
  // stopped all the same, and the summary says so, not NLopt's result code.
  stopped = stopped || stop_requested_ || time_exceeded_;
  *last_result = static_cast<int>(result);
  const bool wrapped = Constrained() && stage == "local" && !AcceptsConstraints(algorithm_name);
  const std::string outcome = !stopped ? nlopt_result_to_string(static_cast<nlopt_result>(result))
                              : time_exceeded_ ? "stopped at the time limit"
                                               : "interrupted by the user";
  *message += stage + " stage (" + algorithm_name + (wrapped ? " in AUGLAG" : "") +
              "): " + outcome + " after " +
              std::to_string(static_cast<int>(history_.size()) - used) + " evaluations. ";
  if (stopped) throw StopRequested{};
}

TuningTermination GainTuner::RunStages(int dimension, std::string* message) {
  const int remaining = options_.budget - 1;
  int global_budget = options_.local_algorithm == "none"
                          ? remaining
                          : static_cast<int>(std::floor(options_.global_fraction * remaining));
  if (options_.global_algorithm == "none") global_budget = 0;
  int last_result = nlopt::MAXEVAL_REACHED;
  RunStage("global", options_.global_algorithm, global_budget, dimension, &last_result, message);
  RunStage("local", options_.local_algorithm, options_.budget - static_cast<int>(history_.size()),
           dimension, &last_result, message);
  const bool budget_used = static_cast<int>(history_.size()) >= options_.budget;
  return last_result == nlopt::FAILURE ? TuningTermination::kFailure
         : budget_used                 ? TuningTermination::kBudgetExhausted
                                       : TuningTermination::kConverged;
}

void GainTuner::Summarize(std::string message, TuningSummary* s) const {
  s->evaluations = static_cast<int>(history_.size());
  for (const TuningRecord& r : history_) s->replayed_evaluations += r.replayed ? 1 : 0;
  if (!history_.empty()) {
    s->initial_objective = history_.front().objective;
    s->final_objective = Best().objective;
    s->best_x = Best().x;
    s->best_constraints = Best().constraints;
    s->feasible = Violation(Best()) == 0.0;
  }
  s->wall_time = Now() - start_time_;
  if (!message.empty() && message.back() == ' ') message.pop_back();
  s->message = std::move(message);
}

TuningSummary GainTuner::Run(const std::vector<double>& x0) {
  TuningSummary s;
  start_time_ = Now();
  history_.clear();
  stop_requested_ = time_exceeded_ = budget_reached_ = false;
  s.initial_x = x0;
  std::string message;
  try {
    Evaluate(x0, "start");
    s.termination = RunStages(static_cast<int>(x0.size()), &message);
  } catch (const StopRequested&) {
    s.termination =
        time_exceeded_ ? TuningTermination::kTimeLimit : TuningTermination::kInterrupted;
    // A stop inside a stage is reported by that stage; this is one at the start point.
    if (message.empty()) {
      message = time_exceeded_ ? "Stopped: the time limit was reached. "
                               : "Stopped: interrupted by the user. ";
    }
  }
  Summarize(std::move(message), &s);
  return s;
}

}  // namespace adrc
