#include "src/batch/robustness_analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "src/model/mobile_manipulator.h"
#include "src/sim/counter_random.h"

namespace adrc {

namespace {
constexpr std::uint64_t kBootstrapStream = 0x626f6f7473747270ULL;            // "bootstrp"
constexpr std::uint64_t kDeploymentBootstrapStream = 0x6465706c6f79626fULL;  // "deploybo"
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

std::string_view ReportChannelName(int channel) {
  return channel < 4 ? std::string_view(kChannelNames[channel]) : std::string_view("sum");
}

double MetricValue(const RunMetrics& m, TrackingMetric metric, int channel) {
  const ChannelMetrics& c = channel < 4 ? m.channel[static_cast<std::size_t>(channel)] : m.sum;
  switch (metric) {
    case TrackingMetric::kItae:
      return c.itae;
    case TrackingMetric::kIae:
      return c.iae;
    case TrackingMetric::kRms:
      return c.rms;
    case TrackingMetric::kMaxAbs:
      return c.max_abs;
  }
  return kNaN;
}

std::vector<std::string> PerturbationDimensions(const PerturbationSpec& spec) {
  std::vector<std::string> d = PerturbedParameterNames(spec);
  if (spec.disturbance.amplitude) d.emplace_back("disturbance.amplitude");
  if (!spec.disturbance.hold_intervals.empty()) d.emplace_back("disturbance.hold_interval");
  for (const ParameterPerturbation& p : spec.hardware.scaled) d.push_back(p.name);
  if (!spec.hardware.latencies.empty()) d.emplace_back(kLatencyDimension);
  return d;
}

std::vector<double> DimensionValues(const PerturbationSpec& spec, const PerturbationSample& s) {
  // An identified draw's value (its relative change is NaN where the nominal value is 0; the
  // ranks are the same otherwise).
  const std::size_t adhoc = spec.parameters.size();
  std::vector<double> v(s.relative.begin(),
                        s.relative.begin() + static_cast<std::ptrdiff_t>(adhoc));
  v.insert(v.end(), s.value.begin() + static_cast<std::ptrdiff_t>(adhoc), s.value.end());
  if (spec.disturbance.amplitude) {
    v.push_back(s.disturbance_amplitude ? (*s.disturbance_amplitude)[0] : kNaN);
  }
  if (!spec.disturbance.hold_intervals.empty()) v.push_back(s.hold_interval.value_or(kNaN));
  v.insert(v.end(), s.hardware_relative.begin(), s.hardware_relative.end());
  if (!spec.hardware.latencies.empty()) v.push_back(s.latency.value_or(kNaN));
  return v;
}

namespace {

using PairedItae = std::array<std::vector<double>, kReportChannels>;

// Counts the runs of one controller into r; its ITAE per channel for the paired comparison (+inf
// for a run that diverged or failed, NaN for one that did not finish); the completed runs and
// their positions.
void CountRuns(const std::vector<RunResult>& runs, std::size_t n, ControllerRobustness* r,
               PairedItae* paired, std::vector<const RunResult*>* completed,
               std::vector<std::size_t>* completed_pos) {
  for (int ch = 0; ch < kReportChannels; ++ch) (*paired)[ch].assign(n, kNaN);
  for (std::size_t i = 0; i < n && i < runs.size(); ++i) {
    const RunResult& run = runs[i];
    if (run.status == RunStatus::kInterrupted) continue;
    ++r->finished;
    if (run.status == RunStatus::kDiverged || run.status == RunStatus::kFailed) {
      ++(run.status == RunStatus::kDiverged ? r->diverged : r->failed);
      for (int ch = 0; ch < kReportChannels; ++ch) (*paired)[ch][i] = kInf;
      continue;
    }
    ++r->completed;
    completed->push_back(&run);
    completed_pos->push_back(i);
    for (int ch = 0; ch < kReportChannels; ++ch) {
      (*paired)[ch][i] = MetricValue(run.metrics, TrackingMetric::kItae, ch);
    }
  }
}

// The statistics of every metric over the completed runs.
void SummarizeCompleted(const std::vector<const RunResult*>& completed, ControllerRobustness* r) {
  std::vector<double> x(completed.size());
  const auto summarize = [&](auto value) {
    for (std::size_t k = 0; k < completed.size(); ++k) x[k] = value(completed[k]->metrics);
    return Summarize(x);
  };
  for (int ch = 0; ch < kReportChannels; ++ch) {
    for (int m = 0; m < 4; ++m) {
      r->metrics[static_cast<std::size_t>(ch)][static_cast<std::size_t>(m)] =
          summarize([&](const RunMetrics& rm) {
            return MetricValue(rm, static_cast<TrackingMetric>(m), ch);
          });
    }
  }
  r->control_effort = summarize([](const RunMetrics& m) { return m.control_effort; });
  r->peak_torque = summarize([](const RunMetrics& m) { return m.peak_torque; });
  for (std::size_t f = 0; f < kRecordedActuatorField.size(); ++f) {
    for (std::size_t i = 0; i < 4; ++i) {
      r->deployment.actuator[f][i] = summarize(
          [&](const RunMetrics& m) { return m.deployment.actuator[i].*kRecordedActuatorField[f]; });
    }
  }
  r->deployment.heading_excursion =
      summarize([](const RunMetrics& m) { return m.deployment.heading_excursion; });
}

// Diverged runs first, then failed ones (each the earliest first), then the largest ITAE sum.
int StopRank(RunStatus status) {
  return status == RunStatus::kDiverged ? 0 : status == RunStatus::kFailed ? 1 : 2;
}

std::vector<WorstRun> WorstRuns(const std::vector<RunResult>& runs, std::size_t n, int count) {
  std::vector<WorstRun> all;
  for (std::size_t i = 0; i < n && i < runs.size(); ++i) {
    if (runs[i].status == RunStatus::kInterrupted) continue;
    all.push_back({i, runs[i].status, runs[i].metrics.sum.itae, runs[i].steps});
  }
  std::sort(all.begin(), all.end(), [](const WorstRun& a, const WorstRun& b) {
    const int ra = StopRank(a.status), rb = StopRank(b.status);
    if (ra != rb) return ra < rb;
    if (ra < 2 && a.steps != b.steps) return a.steps < b.steps;
    if (ra == 2 && a.itae_sum != b.itae_sum) return a.itae_sum > b.itae_sum;
    return a.position < b.position;
  });
  all.resize(std::min(all.size(), static_cast<std::size_t>(std::max(0, count))));
  return all;
}

// The ITAE of every channel of every controller against the reference's, paired.
void CompareItaeWithReference(const std::vector<PairedItae>& paired, std::size_t ref,
                              const RobustnessAnalysisOptions& options,
                              std::vector<ControllerRobustness>* out) {
  for (std::size_t c = 0; c < paired.size(); ++c) {
    for (int ch = 0; ch < kReportChannels; ++ch) {
      const std::uint64_t key =
          Mix64(options.bootstrap_seed ^ kBootstrapStream ^
                Mix64(static_cast<std::uint64_t>(c) * 16 + static_cast<std::uint64_t>(ch) + 1));
      (*out)[c].itae_vs_reference[static_cast<std::size_t>(ch)] =
          ComparePaired(paired[c][ch], paired[ref][ch], key, options.bootstrap_resamples);
    }
  }
}

}  // namespace

std::vector<ControllerRobustness> AnalyzeRobustness(
    const std::vector<std::vector<RunResult>>& results, std::span<const PerturbationSample> samples,
    const PerturbationSpec& spec, const RobustnessAnalysisOptions& options) {
  const std::size_t n_ctrl = results.size();
  const std::size_t n = samples.size();
  const std::vector<std::string> dims = PerturbationDimensions(spec);
  std::vector<std::vector<double>> dim_values(n);
  for (std::size_t i = 0; i < n; ++i) dim_values[i] = DimensionValues(spec, samples[i]);

  std::vector<PairedItae> paired(n_ctrl);
  std::vector<ControllerRobustness> out(n_ctrl);
  for (std::size_t c = 0; c < n_ctrl; ++c) {
    ControllerRobustness& r = out[c];
    std::vector<const RunResult*> completed;
    std::vector<std::size_t> completed_pos;
    CountRuns(results[c], n, &r, &paired[c], &completed, &completed_pos);
    SummarizeCompleted(completed, &r);
    r.worst = WorstRuns(results[c], n, options.worst_runs);

    // Sensitivity: Spearman ρ of each dimension with the ITAE sum.
    std::vector<double> itae(completed.size()), dim(completed.size());
    for (std::size_t k = 0; k < completed.size(); ++k) itae[k] = completed[k]->metrics.sum.itae;
    for (std::size_t d = 0; d < dims.size(); ++d) {
      for (std::size_t k = 0; k < completed.size(); ++k) dim[k] = dim_values[completed_pos[k]][d];
      r.sensitivity.push_back({dims[d], SpearmanCorrelation(dim, itae)});
    }
  }

  // Paired comparisons with the reference.
  const std::size_t ref = std::min(options.reference, n_ctrl == 0 ? 0 : n_ctrl - 1);
  CompareItaeWithReference(paired, ref, options, &out);
  const auto deployment = CompareDeploymentPaired(
      results, n, ref, Mix64(options.bootstrap_seed ^ kDeploymentBootstrapStream),
      options.bootstrap_resamples);
  for (std::size_t c = 0; c < n_ctrl; ++c) {
    out[c].deployment_vs_reference = deployment[c];
    out[c].deployment_scalars = SummarizeDeploymentScalars(results[c], n);
  }
  return out;
}

ErrorNormTrace::ErrorNormTrace(int every, std::size_t expected_rows) : every_(std::max(1, every)) {
  time_.reserve(expected_rows);
  ee_.reserve(expected_rows);
  platform_.reserve(expected_rows);
}

ErrorNormTrace::ErrorNormTrace(int every, std::vector<double> time,
                               std::vector<double> end_effector, std::vector<double> platform)
    : every_(std::max(1, every)),
      count_(-1),
      time_(std::move(time)),
      ee_(std::move(end_effector)),
      platform_(std::move(platform)) {}

void ErrorNormTrace::Append(const TraceRow& row) {
  if (count_ < 0) return;  // recorded before
  if (count_++ % every_ != 0) return;
  time_.push_back(row.time);
  ee_.push_back(std::hypot(row.error[0], row.error[1]));
  platform_.push_back(std::hypot(row.error[2], row.error[3]));
}

PercentileEnvelope EndEffectorEnvelope(std::span<const ErrorNormTrace* const> traces) {
  PercentileEnvelope env;
  env.traces = static_cast<long>(traces.size());
  const ErrorNormTrace* longest = nullptr;
  for (const ErrorNormTrace* t : traces) {
    if (longest == nullptr || t->time().size() > longest->time().size()) longest = t;
  }
  if (longest == nullptr) return env;
  const std::size_t m = longest->time().size();
  env.time = longest->time();
  env.p5.resize(m);
  env.p50.resize(m);
  env.p95.resize(m);
  std::vector<double> column;
  column.reserve(traces.size());
  for (std::size_t k = 0; k < m; ++k) {
    column.clear();
    for (const ErrorNormTrace* t : traces) {
      if (k < t->end_effector().size()) column.push_back(t->end_effector()[k]);
    }
    std::sort(column.begin(), column.end());
    env.p5[k] = PercentileOfSorted(column, 5);
    env.p50[k] = PercentileOfSorted(column, 50);
    env.p95[k] = PercentileOfSorted(column, 95);
  }
  return env;
}

}  // namespace adrc
