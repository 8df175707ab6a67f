#include "src/io/reports/robustness_report_json.h"

#include <filesystem>
#include <string>
#include <system_error>

#include "src/common/atomic_file.h"
#include "src/io/inputs/identified_distribution_json.h"
#include "src/io/inputs/perturbation_json.h"
#include "src/io/inputs/scenario_json.h"
#include "src/io/reports/robustness_runs_json.h"
#include "src/io/reports/robustness_traces_json.h"
#include "src/io/reports/run_result_json.h"

namespace adrc {

namespace {

using ojson = nlohmann::ordered_json;  // report.json keeps a readable key order

ojson StatsJson(const SummaryStatistics& s) {
  return {{"n", s.n},     {"mean", s.mean}, {"std", s.std}, {"min", s.min}, {"p5", s.p5},
          {"p50", s.p50}, {"p95", s.p95},   {"p99", s.p99}, {"max", s.max}, {"cvar95", s.cvar95}};
}

ojson SampleJson(const RobustnessStudy& b, const PerturbationSample& s) {
  ojson rel = ojson::object();
  const std::vector<std::string> names = PerturbedParameterNames(b.spec);
  for (std::size_t k = 0; k < names.size(); ++k) rel[names[k]] = s.relative[k];
  for (std::size_t k = 0; k < b.spec.hardware.scaled.size(); ++k) {
    rel[b.spec.hardware.scaled[k].name] = s.hardware_relative[k];
  }
  ojson j = {{"relative", rel}};
  if (s.disturbance_amplitude) j["disturbance_amplitude"] = (*s.disturbance_amplitude)[0];
  if (s.hold_interval) j["hold_interval"] = *s.hold_interval;
  if (s.latency) j["latency"] = *s.latency;
  return j;
}

// The settings part of report.json: everything before "controllers".
ojson ReportSettingsJson(const RobustnessStudy& b) {
  ojson j = RobustnessFileHeadJson(kRobustnessReportSchema, b);
  j["scenario_name"] = b.scenario.name;
  j["scenario_hash"] = ScenarioHash(b.scenario);
  j["runs_requested"] = b.samples.size();
  j["base_seed"] = b.base_seed;
  j["sampling"] = SamplingMethodName(b.sampling);
  j["perturbation"] = PerturbationSpecToJson(b.spec);
  j["perturbation_text"] = PerturbationSpecToText(b.spec);
  if (b.spec.identified) {  // (absent otherwise: older reports keep their form)
    j["plants_from"] = "the identification " + IdentifiedDistributionText(*b.spec.identified);
  }
  j["reference"] = b.controllers.empty() ? ojson(nullptr) : ojson(b.controllers[b.reference].name);
  j["statistics"] = {
      {"percentiles", "linear interpolation between order statistics (Hyndman-Fan type 7)"},
      {"std", "sample standard deviation (n - 1)"},
      {"cvar95", "mean of the largest 5 % of the sample (fractional boundary weight)"},
      {"over", "completed runs; diverged runs are counted in 'diverged'"},
      {"failed",
       "runs stopped by a failure criterion (simulation.failure) are counted in 'failed' and, "
       "like diverged runs, lose the paired comparison against a completed run"},
      {"bootstrap",
       {{"method", "percentile bootstrap of the mean paired difference"},
        {"resamples", b.bootstrap_resamples},
        {"level", 0.95}}},
      {"sensitivity", "Spearman rank correlation of each sampled dimension with the ITAE sum"}};
  return j;
}

// {"actuators": {"tau_l": {"peak_applied_after_start": stats, …}, …}, "heading_excursion"}.
ojson DeploymentJson(const DeploymentRobustness& d) {
  ojson actuators = ojson::object();
  for (std::size_t i = 0; i < 4; ++i) {
    ojson per = ojson::object();
    for (std::size_t f = 0; f < d.actuator.size(); ++f) {
      per[std::string(kRecordedActuatorFieldNames[f])] = StatsJson(d.actuator[f][i]);
    }
    actuators[kActuatorNames[i]] = per;
  }
  return {{"actuators", actuators}, {"heading_excursion", StatsJson(d.heading_excursion)}};
}

// {"metrics": per metric and channel, "control_effort", "peak_torque", "deployment"} of one
// controller.
void AddMetricsJson(const ControllerRobustness& a, ojson* jc) {
  ojson metrics = ojson::object();
  for (int m = 0; m < 4; ++m) {
    ojson per = ojson::object();
    for (int ch = 0; ch < kReportChannels; ++ch) {
      per[std::string(ReportChannelName(ch))] =
          StatsJson(a.metrics[static_cast<std::size_t>(ch)][static_cast<std::size_t>(m)]);
    }
    metrics[std::string(kTrackingMetricNames[static_cast<std::size_t>(m)])] = per;
  }
  (*jc)["metrics"] = metrics;
  (*jc)["control_effort"] = StatsJson(a.control_effort);
  (*jc)["peak_torque"] = StatsJson(a.peak_torque);
  (*jc)["deployment"] = DeploymentJson(a.deployment);
}

ojson PairedJson(const PairedComparison& p) {
  return {{"n_pairs", p.n_pairs},
          {"mean_difference", p.mean_difference},
          {"ci95", {p.ci.low, p.ci.high}},
          {"relative_difference", p.relative_difference},
          {"n_decided", p.n_decided},
          {"wins", p.wins},
          {"losses", p.losses},
          {"ties", p.ties},
          {"win_fraction", p.win_fraction}};
}

ojson ComparisonJson(const ControllerRobustness& a) {
  ojson cmp = ojson::object();
  for (int ch = 0; ch < kReportChannels; ++ch) {
    cmp[std::string(ReportChannelName(ch))] =
        PairedJson(a.itae_vs_reference[static_cast<std::size_t>(ch)]);
  }
  return cmp;
}

// The deployment scalars (src/batch/paired_deployment.h): statistics and paired comparison.
ojson PairedDeploymentJson(const ControllerRobustness& a) {
  ojson out = ojson::object();
  for (std::size_t m = 0; m < kPairedDeploymentMetrics; ++m) {
    out[std::string(kPairedDeploymentMetricNames[m])] = {
        {"stats", StatsJson(a.deployment_scalars[m])},
        {"vs_reference", PairedJson(a.deployment_vs_reference[m])}};
  }
  return out;
}

ojson WorstRunsJson(const RobustnessStudy& b, std::size_t c) {
  ojson worst = ojson::array();
  for (const WorstRun& w : b.analysis[c].worst) {
    const PerturbationSample& s = b.samples[w.position];
    const RunResult& r = b.results[c][w.position];
    ojson jw = {{"index", s.index},
                {"seed", s.seed},
                {"status", RunStatusName(r.status)},
                {"steps", r.steps},
                {"itae_sum", r.metrics.sum.itae},
                {"max_abs", r.metrics.sum.max_abs},
                {"perturbation", SampleJson(b, s)},
                {"replay", ReplayCommand(b.out_dir, static_cast<std::size_t>(s.index),
                                         b.controllers[c].name)}};
    if (r.status == RunStatus::kDiverged) {
      jw["divergence_reason"] = DivergenceReasonName(r.divergence);
    }
    if (r.status == RunStatus::kFailed) jw["failure_reason"] = FailureReasonName(r.failure);
    worst.push_back(jw);
  }
  return worst;
}

ojson ControllerJson(const RobustnessStudy& b, std::size_t c) {
  const RobustnessController& ctrl = b.controllers[c];
  const ControllerRobustness& a = b.analysis[c];
  ojson jc;
  jc["controller"] = ctrl.name;
  jc["gains_file"] = ctrl.gains_file.empty() ? ojson("scenario") : ojson(ctrl.gains_file);
  jc["runs_finished"] = a.finished;
  jc["completed"] = a.completed;
  jc["diverged"] = a.diverged;
  jc["failed"] = a.failed;
  AddMetricsJson(a, &jc);
  jc["itae_vs_reference"] = ComparisonJson(a);
  jc["deployment_vs_reference"] = PairedDeploymentJson(a);
  jc["worst_runs"] = WorstRunsJson(b, c);
  ojson sens = ojson::array();
  for (const Sensitivity& s : a.sensitivity) {
    sens.push_back({{"dimension", s.dimension}, {"spearman_itae", s.spearman_itae}});
  }
  jc["sensitivity"] = sens;
  if (c < b.envelopes.size()) jc["envelope_traces"] = b.envelopes[c].traces;
  return jc;
}

}  // namespace

ojson RobustnessReportJson(const RobustnessStudy& b) {
  ojson j = ReportSettingsJson(b);
  ojson controllers = ojson::array();
  for (std::size_t c = 0; c < b.controllers.size(); ++c)
    controllers.push_back(ControllerJson(b, c));
  j["controllers"] = controllers;
  j["files"] = {
      {"runs", "runs.json"},
      {"markdown", "report.md"},
      {"figures",
       {"figures/itae-distribution.png", "figures/itae-distribution.svg",
        "figures/itae-histogram.png", "figures/itae-histogram.svg", "figures/error-envelope.png",
        "figures/error-envelope.svg", "figures/worst-runs.png", "figures/worst-runs.svg"}}};
  return j;
}

namespace {

void WriteRobustnessTracesFile(const RobustnessStudy& b) {
  AtomicFileWriter traces(std::filesystem::path(b.out_dir) / kRobustnessTracesFile);
  WriteRobustnessTracesJson(traces.stream(), b);
  traces.Commit();
}

}  // namespace

void WriteRobustnessResumeFiles(const RobustnessStudy& b) {
  WriteRobustnessTracesFile(b);
  WriteRobustnessRunsFile(b);
}

void WriteRobustnessRunsFile(const RobustnessStudy& b) {
  AtomicFileWriter runs(std::filesystem::path(b.out_dir) / "runs.json");
  WriteRobustnessRunsJson(runs.stream(), b);
  runs.Commit();
}

void WriteRobustnessJsonFiles(const RobustnessStudy& b, bool runs_saved) {
  const std::filesystem::path dir(b.out_dir);
  const std::filesystem::path traces = dir / kRobustnessTracesFile;
  // for --resume (first: a kill between leaves older traces, of the same job)
  if (b.partial) WriteRobustnessTracesFile(b);
  if (!runs_saved) WriteRobustnessRunsFile(b);
  WriteFileAtomically(dir / "report.json", RobustnessReportJson(b).dump(2) + "\n");
  if (!b.partial) {
    std::error_code ec;
    std::filesystem::remove(traces, ec);  // complete: nothing left to resume
  }
}

}  // namespace adrc
