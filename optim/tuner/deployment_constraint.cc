#include "optim/tuner/deployment_constraint.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "src/common/number_format.h"

namespace adrc {

namespace {

struct MetricEntry {
  ConstraintMetric metric;
  std::string_view name, unit;
  double ActuatorMetrics::*field;
};

constexpr std::array<MetricEntry, 4> kMetrics = {{
    {ConstraintMetric::kPeakAfterStart, "peak_after_start", "N·m",
     &ActuatorMetrics::peak_applied_after_start},
    {ConstraintMetric::kSaturation, "saturation", "-", &ActuatorMetrics::saturation_fraction},
    {ConstraintMetric::kTotalVariation, "total_variation", "N·m",
     &ActuatorMetrics::total_variation},
    {ConstraintMetric::kRmsTorque, "rms_torque", "N·m", &ActuatorMetrics::rms_applied},
}};

const MetricEntry& Entry(ConstraintMetric m) {
  for (const MetricEntry& e : kMetrics)
    if (e.metric == m) return e;
  return kMetrics[0];
}

std::string AllowedMetrics() {
  std::string s;
  for (const MetricEntry& e : kMetrics) s += (s.empty() ? "" : ", ") + std::string(e.name);
  return s;
}

bool ParseNumber(const std::string& text, double* value) {
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return !text.empty() && end != nullptr && *end == '\0';
}

}  // namespace

std::string_view ConstraintMetricName(ConstraintMetric m) { return Entry(m).name; }
std::string_view ConstraintMetricUnit(ConstraintMetric m) { return Entry(m).unit; }

std::string ParseConstraintMetric(const std::string& name, const std::string& option,
                                  ConstraintMetric* out) {
  for (const MetricEntry& e : kMetrics) {
    if (e.name == name) {
      *out = e.metric;
      return {};
    }
  }
  return option + ": unknown metric \"" + name + "\"; allowed: " + AllowedMetrics();
}

std::string ParseDeploymentConstraint(const std::string& text, DeploymentConstraint* out) {
  const std::string option = "--constraint = \"" + text + "\"";
  const std::string syntax =
      " (syntax METRIC<=LIMIT[@STAT], STAT max (default) or qQ with 0 < Q < 1, e.g. "
      "peak_after_start<=8 or total_variation<=40@q0.9)";
  const auto le = text.find("<=");
  if (le == std::string::npos) return option + ": no \"<=\"" + syntax;
  DeploymentConstraint c;
  if (std::string e = ParseConstraintMetric(text.substr(0, le), option, &c.metric); !e.empty())
    return e;
  const std::string rest = text.substr(le + 2);
  const auto at = rest.find('@');
  if (!ParseNumber(rest.substr(0, at), &c.limit))
    return option + ": the limit \"" + rest.substr(0, at) + "\" is not a number" + syntax;
  if (at != std::string::npos) {
    const std::string stat = rest.substr(at + 1);
    if (stat == "max") {
      c.quantile = 1.0;
    } else if (stat.size() < 2 || stat[0] != 'q' || !ParseNumber(stat.substr(1), &c.quantile)) {
      return option + ": unknown statistic \"" + stat +
             "\"; allowed: max, or qQ with 0 < Q < 1 "
             "(a quantile over the training runs, e.g. q0.9)";
    } else if (!(c.quantile > 0.0 && c.quantile < 1.0)) {
      return option + ": the quantile " + FormatNumber(c.quantile) +
             " must be in (0, 1) (use max "
             "for the largest run)";
    }
  }
  if (!std::isfinite(c.limit)) return option + ": the limit must be finite";
  if (std::string e = ValidateDeploymentConstraint(c); !e.empty()) return option + ": " + e;
  *out = c;
  return {};
}

std::string ConstraintStatisticName(const DeploymentConstraint& c) {
  return c.quantile >= 1.0 ? "max" : "q" + FormatNumber(c.quantile);
}

std::string DeploymentConstraintString(const DeploymentConstraint& c) {
  return std::string(ConstraintMetricName(c.metric)) + "<=" + FormatNumber(c.limit) + "@" +
         ConstraintStatisticName(c);
}

std::string ValidateDeploymentConstraint(const DeploymentConstraint& c) {
  if (!(c.limit > 0.0)) return "the limit " + FormatNumber(c.limit) + " must be > 0";
  if (!(c.quantile > 0.0 && c.quantile <= 1.0))
    return "the quantile " + FormatNumber(c.quantile) + " must be in (0, 1)";
  return {};
}

bool MeetsConstraints(std::span<const DeploymentConstraint> constraints,
                      std::span<const double> values) {
  for (std::size_t i = 0; i < constraints.size(); ++i) {
    if (std::isfinite(constraints[i].limit) &&
        !(i < values.size() && constraints[i].Normalized(values[i]) <= 0.0))
      return false;
  }
  return true;
}

double RunConstraintMetric(const RunResult& run, ConstraintMetric metric) {
  const auto field = Entry(metric).field;
  double m = 0.0;
  for (const ActuatorMetrics& a : run.metrics.deployment.actuator) m = std::max(m, a.*field);
  return m;
}

double ConstraintStatistic(std::span<const RunResult> runs, const DeploymentConstraint& c) {
  if (runs.empty()) return 0.0;
  std::vector<double> m;
  m.reserve(runs.size());
  for (const RunResult& r : runs) m.push_back(RunConstraintMetric(r, c.metric));
  std::sort(m.begin(), m.end());
  const double n = static_cast<double>(m.size());
  const auto k = static_cast<std::size_t>(std::ceil(c.quantile * n - 1e-9));
  return m[std::clamp<std::size_t>(k, 1, m.size()) - 1];
}

}  // namespace adrc
