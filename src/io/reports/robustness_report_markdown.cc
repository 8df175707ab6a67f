#include "src/io/reports/robustness_report_markdown.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "src/common/atomic_file.h"
#include "src/common/text_width.h"
#include "src/io/inputs/identified_distribution_json.h"
#include "src/io/inputs/perturbation_json.h"
#include "src/io/inputs/scenario_json.h"
#include "src/io/reports/robustness_runs_json.h"
#include "src/io/reports/run_result_json.h"

namespace adrc {

namespace {

constexpr const char* kMetricTitles[4] = {"ITAE [m·s²]", "IAE [m·s]", "RMS error [m]",
                                          "max |e| [m]"};

std::string Fmt(double x, const char* format = "%.4g") {
  if (std::isnan(x)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

std::string Percent(double fraction) {
  return std::isnan(fraction) ? "–" : Fmt(100.0 * fraction, "%.1f") + " %";
}

std::string SignedPercent(double fraction) {
  return std::isnan(fraction) ? "–" : Fmt(100.0 * fraction, "%+.1f") + " %";
}

// "m0 +12.3 %, J0 −4.1 %, amplitude 6.2 N, torque_limit −8.0 %, latency 2 ms".
std::string PerturbationText(const RobustnessStudy& b, const PerturbationSample& s) {
  std::string out;
  const std::vector<std::string> names = PerturbedParameterNames(b.spec);
  for (std::size_t k = 0; k < names.size(); ++k) {
    out += (out.empty() ? "" : ", ") + names[k] + " " + SignedPercent(s.relative[k]);
  }
  if (s.disturbance_amplitude) {
    out += (out.empty() ? "" : ", ") + std::string("F ") +
           Fmt((*s.disturbance_amplitude)[0], "%.3g") + " N";
  }
  if (s.hold_interval)
    out += (out.empty() ? "" : ", ") + std::string("hold ") + Fmt(*s.hold_interval, "%.3g") + " s";
  for (std::size_t k = 0; k < b.spec.hardware.scaled.size(); ++k) {
    out += (out.empty() ? "" : ", ") + b.spec.hardware.scaled[k].name + " " +
           SignedPercent(s.hardware_relative[k]);
  }
  if (s.latency)
    out += (out.empty() ? "" : ", ") + ("latency " + Fmt(*s.latency * 1e3, "%.3g")) + " ms";
  return out.empty() ? "nominal" : out;
}

// The title, the partial-report note and the settings table.
void WriteSettings(const RobustnessStudy& b, const std::string& ref, std::ostream& md) {
  md << "# Robustness report: " << b.scenario.name << "\n\n";
  if (b.partial) {
    md << "> **Partial report**: the batch was interrupted; only the runs that finished are "
          "included.\n\n";
  }
  md << "| setting | value |\n|---|---|\n";
  md << "| scenario | `" << b.scenario_file << "` (" << b.scenario.name << ", hash `"
     << ScenarioHash(b.scenario) << "`) |\n";
  md << "| nominal model | "
     << (b.model_file.empty() ? std::string("the scenario's nominal_model")
                              : "`" + b.model_file + "` (--model)")
     << " |\n";
  md << "| runs | " << b.samples.size() << " per controller, " << SamplingMethodName(b.sampling)
     << " sampling, base seed " << b.base_seed << " (run k: disturbance seed " << b.base_seed
     << " + k) |\n";
  md << "| perturbation | `" << PerturbationSummary(b.spec)
     << "` (relative to the nominal plant; the controllers keep the nominal model) |\n";
  if (b.spec.identified) {
    md << "| plants from | the identification " << IdentifiedDistributionText(*b.spec.identified)
       << " (--perturb-from; docs/robustness.md) |\n";
  }
  md << "| simulated time | " << Fmt(b.scenario.simulation.duration) << " s per run |\n";
  md << "| controllers |";
  for (std::size_t c = 0; c < b.controllers.size(); ++c) {
    md << (c ? ", " : " ") << "`" << b.controllers[c].name << "`"
       << (b.controllers[c].gains_file.empty() ? ""
                                               : " (gains `" + b.controllers[c].gains_file + "`)");
  }
  md << " |\n| reference | `" << ref << "` |\n\n";
}

// The engineer's table: per metric (ITAE sum and the deployment scalars of
// src/batch/paired_deployment.h) each controller's mean over its completed runs and its paired
// comparison with the reference. `scale` multiplies the values shown (100: a fraction in %).
struct PairedMetricRow {
  std::string label;
  double scale = 1.0;
};

std::vector<PairedMetricRow> PairedMetricRows(const RobustnessStudy& b) {
  const std::string ts = Fmt(b.scenario.simulation.evaluation_start);
  return {{"ITAE sum [m·s²]", 1.0},
          {"peak torque after " + ts + " s, max drive [N·m]", 1.0},
          {"torque TV, max drive [N·m]", 1.0},
          {"saturation, max drive [%]", 100.0}};
}

// Mean and paired comparison of metric row k (0: ITAE sum, then the deployment scalars).
std::pair<double, const PairedComparison*> PairedMetric(const ControllerRobustness& a, int k) {
  if (k == 0) return {a.metrics[4][0].mean, &a.itae_vs_reference[4]};
  const auto m = static_cast<std::size_t>(k - 1);
  return {a.deployment_scalars[m].mean, &a.deployment_vs_reference[m]};
}

// "+0.0333 [+0.0321, +0.0346]" (scaled).
std::string DifferenceWithInterval(const PairedComparison& p, double scale) {
  return Fmt(scale * p.mean_difference, "%+.4g") + " [" + Fmt(scale * p.ci.low, "%+.4g") + ", " +
         Fmt(scale * p.ci.high, "%+.4g") + "]";
}

// ITAE sums and paired comparison per controller; control effort and peak torque.
void WriteSummary(const RobustnessStudy& b, const std::string& ref, std::ostream& md) {
  md << "## Summary\n\nITAE summed over the four channels [m·s²], over the completed runs; the "
        "comparison is paired (the same runs for every controller): mean difference to `"
     << ref
     << "` with its 95 % bootstrap interval, and the fraction of runs won (lower ITAE; a "
        "diverged or failed run loses).\n\n";
  md << "| controller | completed | diverged | failed | mean | std | p5 | p50 | p95 | p99 | max | "
        "CVaR95 | Δ mean vs "
     << ref << " [95 % CI] | relative | wins vs " << ref << " |\n";
  md << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|\n";
  for (std::size_t c = 0; c < b.controllers.size(); ++c) {
    const ControllerRobustness& a = b.analysis[c];
    const SummaryStatistics& s = a.metrics[4][0];
    const PairedComparison& p = a.itae_vs_reference[4];
    md << "| `" << b.controllers[c].name << "` | " << a.completed << " | " << a.diverged << " | "
       << a.failed << " | " << Fmt(s.mean) << " | " << Fmt(s.std) << " | " << Fmt(s.p5) << " | "
       << Fmt(s.p50) << " | " << Fmt(s.p95) << " | " << Fmt(s.p99) << " | " << Fmt(s.max) << " | "
       << Fmt(s.cvar95) << " | ";
    if (c == b.reference) {
      md << "reference | | |\n";
    } else {
      md << Fmt(p.mean_difference, "%+.4g") << " [" << Fmt(p.ci.low, "%+.4g") << ", "
         << Fmt(p.ci.high, "%+.4g") << "] | " << SignedPercent(p.relative_difference) << " | "
         << Percent(p.win_fraction) << " |\n";
    }
  }
  md << "\nControl effort ∫|τ|² dt [N²·m²·s] and peak torque [N·m]:\n\n"
        "| controller | effort mean | effort p95 | effort max | peak torque p50 | peak torque max "
        "|\n"
        "|---|---:|---:|---:|---:|---:|\n";
  for (std::size_t c = 0; c < b.controllers.size(); ++c) {
    const ControllerRobustness& a = b.analysis[c];
    md << "| `" << b.controllers[c].name << "` | " << Fmt(a.control_effort.mean) << " | "
       << Fmt(a.control_effort.p95) << " | " << Fmt(a.control_effort.max) << " | "
       << Fmt(a.peak_torque.p50) << " | " << Fmt(a.peak_torque.max) << " |\n";
  }
}

// The paired table of what an engineer checks before deploying (PairedMetricRows).
void WritePairedDeployment(const RobustnessStudy& b, const std::string& ref, std::ostream& md) {
  if (b.controllers.size() < 2) return;
  md << "\n## Paired deployment comparison\n\nOn the same runs: each controller's mean over "
        "its completed runs, the paired mean difference to `"
     << ref
     << "` (controller − reference, over the runs both completed) with its 95 % bootstrap "
        "interval, and the fraction of runs won (lower value; a diverged or failed run "
        "loses).\n\n| metric | controller | mean | Δ mean vs "
     << ref << " [95 % CI] | relative | wins vs " << ref << " |\n|---|---|---:|---|---:|---:|\n";
  const std::vector<PairedMetricRow> rows = PairedMetricRows(b);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    for (std::size_t c = 0; c < b.controllers.size(); ++c) {
      const auto [mean, p] = PairedMetric(b.analysis[c], static_cast<int>(k));
      md << "| " << (c == 0 ? rows[k].label : "") << " | `" << b.controllers[c].name << "` | "
         << Fmt(rows[k].scale * mean) << " | ";
      if (c == b.reference) {
        md << "reference | | |\n";
      } else {
        md << DifferenceWithInterval(*p, rows[k].scale) << " | "
           << SignedPercent(p->relative_difference) << " | " << Percent(p->win_fraction) << " |\n";
      }
    }
  }
}

// What the drives had to deliver: the recorded deployment metrics per controller and actuator.
void WriteDeployment(const RobustnessStudy& b, std::ostream& md) {
  md << "\n## Deployment\n\nOver the completed runs, per actuator: the peak torque applied "
        "after the start window (t ≥ "
     << Fmt(b.scenario.simulation.evaluation_start)
     << " s) [N·m], the fraction of control steps with the command at or beyond the torque limit, "
        "and the total variation ∫|τ̇| dt of the applied torque [N·m]; per controller the "
        "heading excursion max |φ − φ(0)| [rad].\n\n"
        "| controller | actuator | peak after start p50 | p95 | max | saturation mean | max | "
        "TV p50 | p95 | max |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (std::size_t c = 0; c < b.controllers.size(); ++c) {
    const DeploymentRobustness& d = b.analysis[c].deployment;
    for (std::size_t i = 0; i < 4; ++i) {
      const SummaryStatistics &peak = d.actuator[0][i], &sat = d.actuator[1][i],
                              &tv = d.actuator[2][i];
      md << "| `" << b.controllers[c].name << "` | " << kActuatorNames[i] << " | " << Fmt(peak.p50)
         << " | " << Fmt(peak.p95) << " | " << Fmt(peak.max) << " | " << Percent(sat.mean) << " | "
         << Percent(sat.max) << " | " << Fmt(tv.p50) << " | " << Fmt(tv.p95) << " | " << Fmt(tv.max)
         << " |\n";
    }
  }
  md << "\n| controller | heading excursion p50 [rad] | p95 | max |\n|---|---:|---:|---:|\n";
  for (std::size_t c = 0; c < b.controllers.size(); ++c) {
    const SummaryStatistics& h = b.analysis[c].deployment.heading_excursion;
    md << "| `" << b.controllers[c].name << "` | " << Fmt(h.p50) << " | " << Fmt(h.p95) << " | "
       << Fmt(h.max) << " |\n";
  }
}

// Spearman correlation of every sampled dimension with the ITAE sum.
void WriteSensitivity(const RobustnessStudy& b, std::ostream& md) {
  md << "## Sensitivity\n\nSpearman rank correlation ρ between each sampled dimension (relative "
        "change of a parameter) and the ITAE sum, over the completed runs: positive means a "
        "larger value gives a larger ITAE; |ρ| ≲ 2/√n is indistinguishable from 0 (n = "
     << b.samples.size() << ").\n\n| dimension |";
  for (const RobustnessController& c : b.controllers) md << " `" << c.name << "` |";
  md << "\n|---|";
  for (std::size_t c = 0; c < b.controllers.size(); ++c) md << "---:|";
  md << "\n";
  const std::vector<std::string> dims = PerturbationDimensions(b.spec);
  for (std::size_t d = 0; d < dims.size(); ++d) {
    md << "| " << dims[d] << " |";
    for (std::size_t c = 0; c < b.controllers.size(); ++c) {
      md << " " << Fmt(b.analysis[c].sensitivity[d].spearman_itae, "%+.3f") << " |";
    }
    md << "\n";
  }
  if (dims.empty()) md << "| (no perturbed dimension) |\n";
}

// Each controller's worst runs with their replay commands.
void WriteWorstRuns(const RobustnessStudy& b, std::ostream& md) {
  md << "\n## Worst runs\n\nEach can be replayed exactly with the command shown (from the "
        "directory the batch was run in).\n\n";
  for (std::size_t c = 0; c < b.controllers.size(); ++c) {
    md << "### `" << b.controllers[c].name
       << "`\n\n| run | seed | status | ITAE sum | max \\|e\\| [m] "
          "| perturbation | replay |\n|---:|---:|---|---:|---:|---|---|\n";
    for (const WorstRun& w : b.analysis[c].worst) {
      const PerturbationSample& s = b.samples[w.position];
      const RunResult& r = b.results[c][w.position];
      std::string status(RunStatusName(r.status));
      if (r.status == RunStatus::kDiverged) {
        status += " (" + std::string(DivergenceReasonName(r.divergence)) +
                  " at t = " + Fmt(r.metrics.duration, "%.3g") + " s)";
      }
      if (r.status == RunStatus::kFailed) {
        status += " (" + std::string(FailureReasonName(r.failure)) +
                  " at t = " + Fmt(r.metrics.duration, "%.3g") + " s)";
      }
      md << "| " << s.index << " | " << s.seed << " | " << status << " | "
         << Fmt(r.metrics.sum.itae) << " | " << Fmt(r.metrics.sum.max_abs) << " | "
         << PerturbationText(b, s) << " | `"
         << ReplayCommand(b.out_dir, static_cast<std::size_t>(s.index), b.controllers[c].name)
         << "` |\n";
    }
    md << "\n";
  }
}

// Statistics of every metric per channel.
void WritePerChannel(const RobustnessStudy& b, std::ostream& md) {
  md << "## Per-channel statistics\n\nOver the completed runs; channels x_a, y_a (end effector), "
        "x_c, y_c (platform), and their sum (max |e|: the largest).\n\n";
  for (int m = 0; m < 4; ++m) {
    md << "### " << kMetricTitles[m]
       << "\n\n| controller | channel | mean | std | p5 | p50 | "
          "p95 | p99 | max | CVaR95 |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (std::size_t c = 0; c < b.controllers.size(); ++c) {
      for (int ch = 0; ch < kReportChannels; ++ch) {
        const SummaryStatistics& s =
            b.analysis[c].metrics[static_cast<std::size_t>(ch)][static_cast<std::size_t>(m)];
        md << "| `" << b.controllers[c].name << "` | " << ReportChannelName(ch) << " | "
           << Fmt(s.mean) << " | " << Fmt(s.std) << " | " << Fmt(s.p5) << " | " << Fmt(s.p50)
           << " | " << Fmt(s.p95) << " | " << Fmt(s.p99) << " | " << Fmt(s.max) << " | "
           << Fmt(s.cvar95) << " |\n";
      }
    }
    md << "\n";
  }
}

// The paired ITAE comparison per channel.
void WritePaired(const RobustnessStudy& b, const std::string& ref, std::ostream& md) {
  md << "## Paired comparison per channel (ITAE)\n\n| controller | channel | pairs | Δ mean vs "
     << ref << " | 95 % CI | relative | wins vs " << ref
     << " |\n|---|---|---:|---:|---|---:|---:|\n";
  for (std::size_t c = 0; c < b.controllers.size(); ++c) {
    if (c == b.reference) continue;
    for (int ch = 0; ch < kReportChannels; ++ch) {
      const PairedComparison& p = b.analysis[c].itae_vs_reference[static_cast<std::size_t>(ch)];
      md << "| `" << b.controllers[c].name << "` | " << ReportChannelName(ch) << " | " << p.n_pairs
         << " | " << Fmt(p.mean_difference, "%+.4g") << " | [" << Fmt(p.ci.low, "%+.4g") << ", "
         << Fmt(p.ci.high, "%+.4g") << "] | " << SignedPercent(p.relative_difference) << " | "
         << Percent(p.win_fraction) << " |\n";
    }
  }
}

// How the numbers are computed.
void WriteDefinitions(const RobustnessStudy& b, std::ostream& md) {
  md << "\n## Definitions\n\n"
        "- Percentiles: linear interpolation between order statistics (Hyndman–Fan type 7, as "
        "R, NumPy and Excel's PERCENTILE.INC). std: sample standard deviation (n − 1).\n"
        "- CVaR95: mean of the worst 5 % of the runs (largest values; the boundary run weighted "
        "fractionally).\n"
        "- 95 % CI: percentile bootstrap of the mean paired difference, "
     << b.bootstrap_resamples
     << " resamples drawn with a counter-based generator (deterministic).\n"
        "- Files: `report.json` (these numbers), `runs.json` (one record per run), `figures/`. "
        "See docs/robustness.md.\n";
}

// The paired table (PairedMetricRows) as text, for the command's output.
std::string PairedDeploymentText(const RobustnessStudy& b, const std::string& ref) {
  std::ostringstream os;
  os << "paired on the same runs (Δ = controller − " << ref
     << ", 95 % bootstrap CI; wins: lower value, a diverged or failed run loses)\n";
  char line[512];
  std::snprintf(line, sizeof line, "%-11s %11s  %s %9s %7s\n", "controller", "mean",
                PadRight("Δ mean [95 % CI]", 30).c_str(), "relative", "wins");
  os << PadRight("metric", 40) << " " << line;
  const std::vector<PairedMetricRow> rows = PairedMetricRows(b);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    for (std::size_t c = 0; c < b.controllers.size(); ++c) {
      const auto [mean, p] = PairedMetric(b.analysis[c], static_cast<int>(k));
      const bool is_ref = c == b.reference;
      std::snprintf(line, sizeof line, "%-11s %11.5g  %-30s %9s %7s\n",
                    b.controllers[c].name.c_str(), rows[k].scale * mean,
                    is_ref ? "ref" : DifferenceWithInterval(*p, rows[k].scale).c_str(),
                    is_ref ? "" : SignedPercent(p->relative_difference).c_str(),
                    is_ref ? "" : Percent(p->win_fraction).c_str());
      os << PadRight(c == 0 ? rows[k].label : "", 40) << " " << line;
    }
  }
  return os.str();
}

}  // namespace

std::string RobustnessSummaryText(const RobustnessStudy& b) {
  std::ostringstream os;
  const std::string ref = b.controllers.empty() ? "" : b.controllers[b.reference].name;
  char line[512];
  std::snprintf(line, sizeof line, "%-11s %5s %5s %5s %11s %11s %11s %11s %11s %9s %7s\n",
                "controller", "done", "div", "fail", "ITAE mean", "std", "p95", "CVaR95", "max",
                ("vs " + ref).c_str(), "wins");
  os << line;
  for (std::size_t c = 0; c < b.controllers.size(); ++c) {
    const ControllerRobustness& a = b.analysis[c];
    const SummaryStatistics& s = a.metrics[4][0];
    const PairedComparison& p = a.itae_vs_reference[4];
    std::snprintf(
        line, sizeof line, "%-11s %5ld %5ld %5ld %11.5g %11.5g %11.5g %11.5g %11.5g %9s %7s\n",
        b.controllers[c].name.c_str(), a.finished, a.diverged, a.failed, s.mean, s.std, s.p95,
        s.cvar95, s.max, c == b.reference ? "ref" : SignedPercent(p.relative_difference).c_str(),
        c == b.reference ? "" : Percent(p.win_fraction).c_str());
    os << line;
  }
  os << "(ITAE: sum over x_a, y_a, x_c, y_c [m·s²], over completed runs)\n";
  if (b.controllers.size() >= 2) os << PairedDeploymentText(b, ref);
  return os.str();
}

std::string RobustnessReportMarkdown(const RobustnessStudy& b, const std::string& figures) {
  std::ostringstream md;
  const std::string ref = b.controllers.empty() ? "" : b.controllers[b.reference].name;
  WriteSettings(b, ref, md);
  WriteSummary(b, ref, md);
  WriteDeployment(b, md);
  WritePairedDeployment(b, ref, md);
  md << "\n" << figures;
  WriteSensitivity(b, md);
  WriteWorstRuns(b, md);
  WritePerChannel(b, md);
  WritePaired(b, ref, md);
  WriteDefinitions(b, md);
  return md.str();
}

void WriteRobustnessMarkdown(const RobustnessStudy& b, const std::string& figures) {
  WriteFileAtomically(std::filesystem::path(b.out_dir) / "report.md",
                      RobustnessReportMarkdown(b, figures));
}

}  // namespace adrc
