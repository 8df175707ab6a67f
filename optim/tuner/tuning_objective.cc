#include "optim/tuner/tuning_objective.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "src/common/number_format.h"

namespace adrc {

std::string ParseObjectiveKind(const std::string& spec, ObjectiveOptions* out) {
  auto number_after = [&](const std::string& prefix, double* value) -> bool {
    if (spec.rfind(prefix, 0) != 0) return false;
    const std::string rest = spec.substr(prefix.size());
    char* end = nullptr;
    *value = std::strtod(rest.c_str(), &end);
    return !rest.empty() && end != nullptr && *end == '\0';
  };
  double v = 0.0;
  if (spec == "mean") {
    out->kind = ObjectiveKind::kMean;
  } else if (spec == "worst") {
    out->kind = ObjectiveKind::kWorst;
  } else if (number_after("mean_std:", &v)) {
    out->kind = ObjectiveKind::kMeanStd;
    out->k = v;
  } else if (number_after("cvar:", &v)) {
    out->kind = ObjectiveKind::kCvar;
    out->alpha = v;
  } else {
    return "--objective = \"" + spec +
           "\": unknown objective; allowed: mean, mean_std:K (mean + K·std), cvar:ALPHA "
           "(0 < ALPHA < 1), worst";
  }
  return ValidateObjectiveOptions(*out);
}

std::string ObjectiveKindString(const ObjectiveOptions& o) {
  std::ostringstream os;
  switch (o.kind) {
    case ObjectiveKind::kMean:
      return "mean";
    case ObjectiveKind::kWorst:
      return "worst";
    case ObjectiveKind::kMeanStd:
      os << "mean_std:" << FormatNumber(o.k);
      return os.str();
    case ObjectiveKind::kCvar:
      os << "cvar:" << FormatNumber(o.alpha);
      return os.str();
  }
  return "mean";
}

std::string ValidateObjectiveOptions(const ObjectiveOptions& o) {
  std::ostringstream os;
  if (o.kind == ObjectiveKind::kMeanStd && !(std::isfinite(o.k) && o.k >= 0)) {
    os << "objective mean_std:K with K = " << FormatNumber(o.k) << ": K must be >= 0";
  } else if (o.kind == ObjectiveKind::kCvar && !(o.alpha > 0 && o.alpha < 1)) {
    os << "objective cvar:ALPHA with ALPHA = " << FormatNumber(o.alpha) << ": must be in (0, 1)";
  } else if (!(o.weight_end_effector >= 0 && o.weight_platform >= 0 &&
               std::isfinite(o.weight_end_effector) && std::isfinite(o.weight_platform)) ||
             o.weight_end_effector + o.weight_platform <= 0) {
    os << "weights = " << FormatNumber(o.weight_end_effector) << ","
       << FormatNumber(o.weight_platform) << ": both must be >= 0 and not both 0";
  } else if (!(o.diverged_penalty > 0 && std::isfinite(o.diverged_penalty))) {
    os << "diverged penalty = " << FormatNumber(o.diverged_penalty) << ": must be > 0";
  } else if (!(o.peak_torque_limit > 0)) {
    os << "peak torque limit = " << FormatNumber(o.peak_torque_limit) << ": must be > 0";
  } else if (!(o.effort_limit > 0)) {
    os << "effort limit = " << FormatNumber(o.effort_limit) << ": must be > 0";
  } else if (!(o.constraint_penalty >= 0 && std::isfinite(o.constraint_penalty))) {
    os << "constraint penalty = " << FormatNumber(o.constraint_penalty) << ": must be >= 0";
  }
  for (const DeploymentConstraint& c : o.constraints) {
    if (!os.str().empty()) break;
    if (const std::string e = ValidateDeploymentConstraint(c); !e.empty())
      os << "--constraint " << DeploymentConstraintString(c) << ": " << e;
  }
  return os.str();
}

double RunCost(const RunResult& run, double duration, const ObjectiveOptions& o) {
  const RunMetrics& m = run.metrics;
  if (run.status != RunStatus::kCompleted) {
    const double frac = duration > 0 ? std::clamp(m.duration / duration, 0.0, 1.0) : 0.0;
    return o.diverged_penalty * (2.0 - frac);
  }
  double j = o.weight_end_effector * (m.channel[0].itae + m.channel[1].itae) +
             o.weight_platform * (m.channel[2].itae + m.channel[3].itae);
  if (std::isfinite(o.peak_torque_limit)) {
    j += o.constraint_penalty * std::max(0.0, m.peak_torque / o.peak_torque_limit - 1.0);
  }
  if (std::isfinite(o.effort_limit)) {
    j += o.constraint_penalty * std::max(0.0, m.control_effort / o.effort_limit - 1.0);
  }
  return std::isfinite(j) ? j : 2.0 * o.diverged_penalty;
}

double AggregateCosts(std::vector<double> c, const ObjectiveOptions& o) {
  if (c.empty()) return 0.0;
  const double n = static_cast<double>(c.size());
  double mean = 0.0;
  for (double v : c) mean += v;
  mean /= n;
  switch (o.kind) {
    case ObjectiveKind::kMean:
      return mean;
    case ObjectiveKind::kWorst:
      return *std::max_element(c.begin(), c.end());
    case ObjectiveKind::kMeanStd: {
      double ss = 0.0;
      for (double v : c) ss += (v - mean) * (v - mean);
      return mean + o.k * (c.size() > 1 ? std::sqrt(ss / (n - 1.0)) : 0.0);
    }
    case ObjectiveKind::kCvar: {
      const auto tail = static_cast<std::size_t>(std::ceil((1.0 - o.alpha) * n - 1e-9));
      const std::size_t k = std::max<std::size_t>(1, tail);
      std::sort(c.begin(), c.end(), std::greater<double>());
      double s = 0.0;
      for (std::size_t i = 0; i < k; ++i) s += c[i];
      return s / static_cast<double>(k);
    }
  }
  return mean;
}

TuningObjective::Evaluation TuningObjective::Evaluate(const std::vector<double>& x,
                                                      const volatile bool* stop) const {
  return EvaluateConfig(space_.Apply(base_.controller, x), stop);
}

TuningObjective::Evaluation TuningObjective::EvaluateConfig(const ControllerConfig& config,
                                                            const volatile bool* stop) const {
  Evaluation e;
  if (!ValidateControllerConfig(config).empty()) {
    e.rejected = true;
    e.diverged = runs();
    e.objective = 2.0 * options_.diverged_penalty;
    e.itae = e.objective;
    for (const DeploymentConstraint& c : options_.constraints)
      e.constraint_values.push_back(std::isfinite(c.limit) ? 2.0 * c.limit : 0.0);
    return e;
  }
  BatchOptions bo;
  bo.stop = stop;
  bo.threads = threads_;
  const std::vector<RunResult> results = runner_.Run(base_, config, runs_, bo);
  ObjectiveOptions unconstrained = options_;
  unconstrained.peak_torque_limit = std::numeric_limits<double>::infinity();
  unconstrained.effort_limit = std::numeric_limits<double>::infinity();
  std::vector<double> costs, itae;
  costs.reserve(results.size());
  itae.reserve(results.size());
  for (const RunResult& r : results) {
    if (r.status == RunStatus::kInterrupted) e.interrupted = true;
    if (r.status == RunStatus::kDiverged) ++e.diverged;
    if (r.status == RunStatus::kFailed) ++e.failed;
    costs.push_back(RunCost(r, base_.simulation.duration, options_));
    itae.push_back(RunCost(r, base_.simulation.duration, unconstrained));
    e.peak_torque = std::max(e.peak_torque, r.metrics.peak_torque);
  }
  e.worst_deployment = SummarizeDeployment(results).worst;
  for (const DeploymentConstraint& c : options_.constraints)
    e.constraint_values.push_back(ConstraintStatistic(results, c));
  e.objective = AggregateCosts(std::move(costs), options_);
  e.itae = AggregateCosts(std::move(itae), unconstrained);
  return e;
}

}  // namespace adrc
