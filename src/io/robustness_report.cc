#include "src/io/robustness_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "src/common/atomic_file.h"
#include "src/io/json_reader.h"
#include "src/io/perturbation_json.h"
#include "src/io/run_result_json.h"
#include "src/io/scenario_json.h"
#include "src/model/mobile_manipulator.h"
#include "src/plot/gnuplot_figures.h"

namespace adrc {

namespace {

using nlohmann::json;
using ojson = nlohmann::ordered_json;  // report.json keeps a readable key order

constexpr const char* kMetricTitles[4] = {"ITAE [m·s²]", "IAE [m·s]", "RMS error [m]",
                                          "max |e| [m]"};

ojson StatsJson(const SummaryStatistics& s) {
  return {{"n", s.n},     {"mean", s.mean}, {"std", s.std}, {"min", s.min}, {"p5", s.p5},
          {"p50", s.p50}, {"p95", s.p95},   {"p99", s.p99}, {"max", s.max}, {"cvar95", s.cvar95}};
}

json Array4(const RunMetrics& m, double ChannelMetrics::*field) {
  json a = json::array();
  for (const ChannelMetrics& c : m.channel) a.push_back(c.*field);
  return a;
}

// "%.4g", or "–" for NaN.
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

std::string ShellQuote(const std::string& s) {
  bool plain = !s.empty();
  for (const char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.' || c == '/' || c == '#' || c == ':' ||
                    c == '=' || c == ',' || c == '+' || c == '@' || c == '%';
    if (!ok) plain = false;
  }
  if (plain) return s;
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string RunsPath(const std::string& out_dir) {
  return (std::filesystem::path(out_dir) / "runs.json").generic_string();
}

// "m0 +12.3 %, J0 −4.1 %, amplitude 6.2 N".
std::string PerturbationText(const RobustnessBatch& b, const PerturbationSample& s) {
  std::string out;
  for (std::size_t k = 0; k < b.spec.parameters.size(); ++k) {
    out += (out.empty() ? "" : ", ") + b.spec.parameters[k].name + " " +
           Fmt(100.0 * s.relative[k], "%+.1f") + " %";
  }
  if (s.disturbance_amplitude) {
    out += (out.empty() ? "" : ", ") + std::string("F ") +
           Fmt((*s.disturbance_amplitude)[0], "%.3g") + " N";
  }
  if (s.hold_interval)
    out += (out.empty() ? "" : ", ") + std::string("hold ") + Fmt(*s.hold_interval, "%.3g") + " s";
  return out.empty() ? "nominal" : out;
}

ojson SampleJson(const RobustnessBatch& b, const PerturbationSample& s) {
  ojson rel = ojson::object();
  for (std::size_t k = 0; k < b.spec.parameters.size(); ++k) {
    rel[b.spec.parameters[k].name] = s.relative[k];
  }
  ojson j = {{"relative", rel}};
  if (s.disturbance_amplitude) j["disturbance_amplitude"] = (*s.disturbance_amplitude)[0];
  if (s.hold_interval) j["hold_interval"] = *s.hold_interval;
  return j;
}

}  // namespace

json RunRecordJson(const RunResult& r) {
  const RunMetrics& m = r.metrics;
  json j = {{"status", RunStatusName(r.status)},
            {"steps", r.steps},
            {"itae", Array4(m, &ChannelMetrics::itae)},
            {"iae", Array4(m, &ChannelMetrics::iae)},
            {"ise", Array4(m, &ChannelMetrics::ise)},
            {"rms", Array4(m, &ChannelMetrics::rms)},
            {"max_abs", Array4(m, &ChannelMetrics::max_abs)},
            {"control_effort", m.control_effort},
            {"peak_torque", m.peak_torque},
            {"jacobian_sigma_min", m.jacobian_sigma_min},
            {"duration", m.duration}};
  if (r.status == RunStatus::kDiverged) j["divergence_reason"] = DivergenceReasonName(r.divergence);
  return j;
}

std::string ReplayCommand(const std::string& out_dir, std::size_t index,
                          const std::string& controller) {
  return "adrc simulate --replay " + ShellQuote(RunsPath(out_dir) + "#" + std::to_string(index)) +
         " --controller " + controller;
}

ojson RobustnessReportJson(const RobustnessBatch& b) {
  ojson j;
  j["schema"] = kRobustnessReportSchema;
  j["program"] = ProgramInfoJson();
  j["partial"] = b.partial;
  j["scenario_file"] = b.scenario_file;
  j["model_file"] = b.model_file.empty() ? ojson(nullptr) : ojson(b.model_file);
  j["scenario_name"] = b.scenario.name;
  j["scenario_hash"] = ScenarioHash(b.scenario);
  j["runs_requested"] = b.samples.size();
  j["base_seed"] = b.base_seed;
  j["sampling"] = SamplingMethodName(b.sampling);
  j["perturbation"] = PerturbationSpecToJson(b.spec);
  j["perturbation_text"] = PerturbationSpecToText(b.spec);
  j["reference"] = b.controllers.empty() ? ojson(nullptr) : ojson(b.controllers[b.reference].name);
  j["statistics"] = {
      {"percentiles", "linear interpolation between order statistics (Hyndman-Fan type 7)"},
      {"std", "sample standard deviation (n - 1)"},
      {"cvar95", "mean of the largest 5 % of the sample (fractional boundary weight)"},
      {"over", "completed runs; diverged runs are counted in 'diverged'"},
      {"bootstrap",
       {{"method", "percentile bootstrap of the mean paired difference"},
        {"resamples", b.bootstrap_resamples},
        {"level", 0.95}}},
      {"sensitivity", "Spearman rank correlation of each sampled dimension with the ITAE sum"}};
  ojson controllers = ojson::array();
  for (std::size_t c = 0; c < b.controllers.size(); ++c) {
    const RobustnessController& ctrl = b.controllers[c];
    const ControllerRobustness& a = b.analysis[c];
    ojson jc;
    jc["controller"] = ctrl.name;
    jc["gains_file"] = ctrl.gains_file.empty() ? ojson("scenario") : ojson(ctrl.gains_file);
    jc["runs_finished"] = a.finished;
    jc["completed"] = a.completed;
    jc["diverged"] = a.diverged;
    ojson metrics = ojson::object();
    for (int m = 0; m < 4; ++m) {
      ojson per = ojson::object();
      for (int ch = 0; ch < kReportChannels; ++ch) {
        per[std::string(ReportChannelName(ch))] =
            StatsJson(a.metrics[static_cast<std::size_t>(ch)][static_cast<std::size_t>(m)]);
      }
      metrics[std::string(kTrackingMetricNames[static_cast<std::size_t>(m)])] = per;
    }
    jc["metrics"] = metrics;
    jc["control_effort"] = StatsJson(a.control_effort);
    jc["peak_torque"] = StatsJson(a.peak_torque);
    ojson cmp = ojson::object();
    for (int ch = 0; ch < kReportChannels; ++ch) {
      const PairedComparison& p = a.itae_vs_reference[static_cast<std::size_t>(ch)];
      cmp[std::string(ReportChannelName(ch))] = {{"n_pairs", p.n_pairs},
                                                 {"mean_difference", p.mean_difference},
                                                 {"ci95", {p.ci.low, p.ci.high}},
                                                 {"relative_difference", p.relative_difference},
                                                 {"n_decided", p.n_decided},
                                                 {"wins", p.wins},
                                                 {"losses", p.losses},
                                                 {"ties", p.ties},
                                                 {"win_fraction", p.win_fraction}};
    }
    jc["itae_vs_reference"] = cmp;
    ojson worst = ojson::array();
    for (const WorstRun& w : a.worst) {
      const PerturbationSample& s = b.samples[w.position];
      const RunResult& r = b.results[c][w.position];
      ojson jw = {
          {"index", s.index},
          {"seed", s.seed},
          {"status", RunStatusName(r.status)},
          {"steps", r.steps},
          {"itae_sum", r.metrics.sum.itae},
          {"max_abs", r.metrics.sum.max_abs},
          {"perturbation", SampleJson(b, s)},
          {"replay", ReplayCommand(b.out_dir, static_cast<std::size_t>(s.index), ctrl.name)}};
      if (r.status == RunStatus::kDiverged)
        jw["divergence_reason"] = DivergenceReasonName(r.divergence);
      worst.push_back(jw);
    }
    jc["worst_runs"] = worst;
    ojson sens = ojson::array();
    for (const Sensitivity& s : a.sensitivity) {
      sens.push_back({{"dimension", s.dimension}, {"spearman_itae", s.spearman_itae}});
    }
    jc["sensitivity"] = sens;
    if (c < b.envelopes.size()) jc["envelope_traces"] = b.envelopes[c].traces;
    controllers.push_back(jc);
  }
  j["controllers"] = controllers;
  j["files"] = {
      {"runs", "runs.ojson"},
      {"markdown", "report.md"},
      {"figures",
       {"figures/itae-distribution.png", "figures/itae-distribution.svg",
        "figures/itae-histogram.png", "figures/itae-histogram.svg", "figures/error-envelope.png",
        "figures/error-envelope.svg", "figures/worst-runs.png", "figures/worst-runs.svg"}}};
  return j;
}

ojson RobustnessRunsHeaderJson(const RobustnessBatch& b) {
  ojson h;
  h["schema"] = kRobustnessRunsSchema;
  h["program"] = ProgramInfoJson();
  h["partial"] = b.partial;
  h["scenario_file"] = b.scenario_file;
  h["model_file"] = b.model_file.empty() ? ojson(nullptr) : ojson(b.model_file);
  h["base_seed"] = b.base_seed;
  h["sampling"] = SamplingMethodName(b.sampling);
  h["runs_requested"] = b.samples.size();
  h["perturbation"] = PerturbationSpecToJson(b.spec);
  ojson names = ojson::array(), nominal = ojson::array();
  for (const ParameterPerturbation& p : b.spec.parameters) {
    names.push_back(p.name);
    ModelParams plant = b.scenario.plant;
    nominal.push_back(ParameterByIndex(plant, ParameterIndex(p.name)));
  }
  h["parameters"] = names;
  h["nominal_values"] = nominal;
  ojson controllers = ojson::array();
  for (const RobustnessController& c : b.controllers) {
    controllers.push_back(
        {{"name", c.name},
         {"gains_file", c.gains_file.empty() ? ojson("scenario") : ojson(c.gains_file)},
         {"config", ControllerToJson(c.config)}});
  }
  h["controllers"] = controllers;
  h["scenario"] = ScenarioToJson(b.scenario);
  h["record_fields"] =
      "per run: index, seed (disturbance), relative (p/p0 - 1 per parameter), value (p per "
      "parameter), disturbance_amplitude [N] and hold_interval [s] if swept, results per "
      "controller: status, steps, itae/iae/ise/rms/max_abs per channel [x_a, y_a, x_c, y_c], "
      "control_effort, peak_torque, jacobian_sigma_min, duration";
  return h;
}

std::string RobustnessRunsJsonText(const RobustnessBatch& b) {
  const ojson h = RobustnessRunsHeaderJson(b);
  std::string text = "{";
  for (const auto& item : h.items()) {
    text += (text.size() > 1 ? ",\n  " : "\n  ") + ojson(item.key()).dump() + ": " +
            item.value().dump();
  }
  text += ",\n  \"runs\": [";
  bool first = true;
  for (std::size_t i = 0; i < b.samples.size(); ++i) {
    const PerturbationSample& s = b.samples[i];
    ojson results = ojson::object();
    for (std::size_t c = 0; c < b.controllers.size(); ++c) {
      const RunResult& r = b.results[c][i];
      if (r.status == RunStatus::kInterrupted) continue;
      results[b.controllers[c].name] = RunRecordJson(r);
    }
    if (results.empty()) continue;  // not run (interrupted batch)
    ojson rec = {
        {"index", s.index}, {"seed", s.seed}, {"relative", s.relative}, {"value", s.value}};
    if (s.disturbance_amplitude) rec["disturbance_amplitude"] = (*s.disturbance_amplitude)[0];
    if (s.hold_interval) rec["hold_interval"] = *s.hold_interval;
    rec["results"] = results;
    text += first ? "\n    " : ",\n    ";
    text += rec.dump();
    first = false;
  }
  text += first ? "]\n}\n" : "\n  ]\n}\n";
  return text;
}

std::string RobustnessSummaryText(const RobustnessBatch& b) {
  std::ostringstream os;
  const std::string ref = b.controllers.empty() ? "" : b.controllers[b.reference].name;
  char line[512];
  std::snprintf(line, sizeof line, "%-11s %5s %5s %11s %11s %11s %11s %11s %9s %7s\n", "controller",
                "done", "div", "ITAE mean", "std", "p95", "CVaR95", "max", ("vs " + ref).c_str(),
                "wins");
  os << line;
  for (std::size_t c = 0; c < b.controllers.size(); ++c) {
    const ControllerRobustness& a = b.analysis[c];
    const SummaryStatistics& s = a.metrics[4][0];
    const PairedComparison& p = a.itae_vs_reference[4];
    std::snprintf(line, sizeof line, "%-11s %5ld %5ld %11.5g %11.5g %11.5g %11.5g %11.5g %9s %7s\n",
                  b.controllers[c].name.c_str(), a.finished, a.diverged, s.mean, s.std, s.p95,
                  s.cvar95, s.max,
                  c == b.reference ? "ref" : SignedPercent(p.relative_difference).c_str(),
                  c == b.reference ? "" : Percent(p.win_fraction).c_str());
    os << line;
  }
  os << "(ITAE: sum over x_a, y_a, x_c, y_c [m·s²], over completed runs)\n";
  return os.str();
}

std::string RobustnessReportMarkdown(const RobustnessBatch& b, const RobustnessFigures& fig) {
  std::ostringstream md;
  const std::string ref = b.controllers.empty() ? "" : b.controllers[b.reference].name;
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
  md << "| perturbation | `" << (b.spec.empty() ? "none" : PerturbationSpecToText(b.spec))
     << "` (relative to the nominal plant; the controllers keep the nominal model) |\n";
  md << "| simulated time | " << Fmt(b.scenario.simulation.duration) << " s per run |\n";
  md << "| controllers |";
  for (std::size_t c = 0; c < b.controllers.size(); ++c) {
    md << (c ? ", " : " ") << "`" << b.controllers[c].name << "`"
       << (b.controllers[c].gains_file.empty() ? ""
                                               : " (gains `" + b.controllers[c].gains_file + "`)");
  }
  md << " |\n| reference | `" << ref << "` |\n\n";

  md << "## Summary\n\nITAE summed over the four channels [m·s²], over the completed runs; the "
        "comparison is paired (the same runs for every controller): mean difference to `"
     << ref
     << "` with its 95 % bootstrap interval, and the fraction of runs won (lower ITAE; a "
        "diverged run loses).\n\n";
  md << "| controller | completed | diverged | mean | std | p5 | p50 | p95 | p99 | max | CVaR95 | "
        "Δ mean vs "
     << ref << " [95 % CI] | relative | wins vs " << ref << " |\n";
  md << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|\n";
  for (std::size_t c = 0; c < b.controllers.size(); ++c) {
    const ControllerRobustness& a = b.analysis[c];
    const SummaryStatistics& s = a.metrics[4][0];
    const PairedComparison& p = a.itae_vs_reference[4];
    md << "| `" << b.controllers[c].name << "` | " << a.completed << " | " << a.diverged << " | "
       << Fmt(s.mean) << " | " << Fmt(s.std) << " | " << Fmt(s.p5) << " | " << Fmt(s.p50) << " | "
       << Fmt(s.p95) << " | " << Fmt(s.p99) << " | " << Fmt(s.max) << " | " << Fmt(s.cvar95)
       << " | ";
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

  md << "\n## Figures\n\n";
  if (!fig.error.empty()) md << "Figures not drawn: " << fig.error << "\n\n";
  if (!fig.itae_png.empty()) {
    md << "ITAE distribution per controller, as empirical CDFs on a log axis (further right = "
          "worse; a steeper curve = less spread) ([SVG]("
       << fig.itae_svg << ")):\n\n![ITAE distribution](" << fig.itae_png << ")\n\n";
  }
  if (!fig.histogram_png.empty()) {
    md << "The same as histograms of log10 ITAE ([SVG](" << fig.histogram_svg
       << ")):\n\n![ITAE histogram](" << fig.histogram_png << ")\n\n";
  }
  if (!fig.envelope_png.empty()) {
    md << "End-effector error ‖e_a‖ = √(e_xa² + e_ya²) over time: median and 5–95 % envelope over "
          "the kept traces ([SVG]("
       << fig.envelope_svg << ")):\n\n![Error envelope](" << fig.envelope_png << ")\n\n";
  }
  if (!fig.worst_png.empty()) {
    md << "End-effector error of each controller's worst run ([SVG](" << fig.worst_svg
       << ")):\n\n![Worst runs](" << fig.worst_png << ")\n\n";
  }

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
      md << "| " << s.index << " | " << s.seed << " | " << status << " | "
         << Fmt(r.metrics.sum.itae) << " | " << Fmt(r.metrics.sum.max_abs) << " | "
         << PerturbationText(b, s) << " | `"
         << ReplayCommand(b.out_dir, static_cast<std::size_t>(s.index), b.controllers[c].name)
         << "` |\n";
    }
    md << "\n";
  }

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
  return md.str();
}

RobustnessFigures WriteRobustnessFigures(const RobustnessBatch& b, const std::string& dir) {
  RobustnessFigures fig;
  if (!GnuplotAvailable()) {
    fig.error = "gnuplot not found (run scripts/setup.sh)";
    return fig;
  }
  const std::filesystem::path fig_dir = std::filesystem::path(dir) / "figures";
  const std::string title_suffix = " (" + b.scenario.name + ", " +
                                   std::to_string(b.samples.size()) + " runs" +
                                   (b.partial ? ", partial" : "") + ")";
  try {
    std::filesystem::create_directories(fig_dir);
    // ITAE distributions: empirical CDFs on a logarithmic axis (controllers often differ by
    // far more than their spread, which overlaid histograms on common bins cannot show), and
    // a histogram of log10 ITAE.
    std::vector<std::pair<std::string, std::vector<double>>> samples;
    std::vector<LineSpec> ecdf;
    for (std::size_t c = 0; c < b.controllers.size(); ++c) {
      std::vector<double> v;
      for (const RunResult& r : b.results[c]) {
        if (r.status == RunStatus::kCompleted && r.metrics.sum.itae > 0) {
          v.push_back(r.metrics.sum.itae);
        }
      }
      std::sort(v.begin(), v.end());
      if (!v.empty()) {
        const std::filesystem::path csv = fig_dir / ("itae-ecdf-" + b.controllers[c].name + ".csv");
        std::string text = "itae,fraction\n";
        char row[64];
        for (std::size_t k = 0; k < v.size(); ++k) {
          std::snprintf(row, sizeof row, "%.9g,%.6g\n", v[k],
                        static_cast<double>(k + 1) / static_cast<double>(v.size()));
          text += row;
        }
        WriteFileAtomically(csv, text);
        ecdf.push_back({b.controllers[c].name + " (n = " + std::to_string(v.size()) + ")",
                        csv.string(), "itae", "fraction", 1.0, 1.0,
                        "steps lt " + std::to_string(c + 1) + " lw 2"});
      }
      std::vector<double> logs(v.size());
      for (std::size_t k = 0; k < v.size(); ++k) logs[k] = std::log10(v[k]);
      samples.emplace_back(b.controllers[c].name, std::move(logs));
    }
    if (!ecdf.empty()) {
      FigureOptions options;
      options.title = "ITAE distribution: empirical CDF" + title_suffix;
      options.x_label = "ITAE sum [m·s²] (log scale)";
      options.y_label = "fraction of completed runs with ITAE ≤ x";
      options.key = "inside bottom right";
      options.extra_settings = "set logscale x\nset yrange [0:1]";
      PlotLines(ecdf, options, (fig_dir / "itae-distribution").string());
      fig.itae_png = "figures/itae-distribution.png";
      fig.itae_svg = "figures/itae-distribution.svg";
      PlotHistogram(samples, "log10(ITAE sum [m·s²])", (fig_dir / "itae-histogram").string(),
                    "ITAE histogram" + title_suffix, 60);
      fig.histogram_png = "figures/itae-histogram.png";
      fig.histogram_svg = "figures/itae-histogram.svg";
    }

    // Envelopes of ‖e_a‖ in mm.
    std::vector<EnvelopeSeries> series;
    std::vector<double> time;
    for (std::size_t c = 0; c < b.envelopes.size() && c < b.controllers.size(); ++c) {
      const PercentileEnvelope& e = b.envelopes[c];
      if (e.time.empty()) continue;
      if (time.empty()) time = e.time;
      if (e.time.size() != time.size()) continue;
      EnvelopeSeries s;
      s.label = b.controllers[c].name + " (" + std::to_string(e.traces) + " runs)";
      for (std::size_t k = 0; k < e.time.size(); ++k) {
        s.p5.push_back(1000.0 * e.p5[k]);
        s.p50.push_back(1000.0 * e.p50[k]);
        s.p95.push_back(1000.0 * e.p95[k]);
      }
      series.push_back(std::move(s));
    }
    // The log axis starts at the decade below the smallest p5 after the start transient (the
    // error is 0 at t = 0 and passes through 0 now and then).
    std::string y_floor;
    {
      double lowest = std::numeric_limits<double>::infinity();
      for (const EnvelopeSeries& s : series) {
        for (std::size_t k = 0; k < time.size(); ++k) {
          if (time[k] >= std::min(1.0, 0.1 * time.back()) && s.p5[k] > 0) {
            lowest = std::min(lowest, s.p5[k]);
          }
        }
      }
      if (std::isfinite(lowest)) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "set yrange [%g:*]",
                      std::pow(10.0, std::floor(std::log10(lowest))));
        y_floor = buf;
      }
    }
    if (!series.empty()) {
      // Log scale: the start transient (mm), computed torque (mm) and the observer-based
      // controllers (tenths of a mm) all stay readable.
      FigureOptions options;
      options.title = "End-effector error, median and 5–95 % envelope" + title_suffix;
      options.x_label = "t [s]";
      options.y_label = "end-effector error ‖e_a‖ [mm] (log scale)";
      options.extra_settings = "set logscale y\nset format y '%g'\n" + y_floor;
      PlotEnvelope(time, series, options, (fig_dir / "error-envelope").string());
      fig.envelope_png = "figures/error-envelope.png";
      fig.envelope_svg = "figures/error-envelope.svg";
    }

    // Worst run of each controller.
    std::vector<LineSpec> lines;
    for (std::size_t c = 0; c < b.worst_traces.size() && c < b.controllers.size(); ++c) {
      const ErrorNormTrace& t = b.worst_traces[c];
      if (t.time().empty() || b.analysis[c].worst.empty()) continue;
      const std::filesystem::path csv = fig_dir / ("worst-" + b.controllers[c].name + ".csv");
      std::string text = "t,e_a_mm,e_c_mm\n";
      char row[96];
      for (std::size_t k = 0; k < t.time().size(); ++k) {
        std::snprintf(row, sizeof row, "%.6g,%.6g,%.6g\n", t.time()[k],
                      1000.0 * t.end_effector()[k], 1000.0 * t.platform()[k]);
        text += row;
      }
      WriteFileAtomically(csv, text);
      const std::size_t pos = b.analysis[c].worst.front().position;
      lines.push_back({b.controllers[c].name + ", run " + std::to_string(b.samples[pos].index),
                       csv.string(), "t", "e_a_mm", 1.0, 1.0, ""});
    }
    if (!lines.empty()) {
      FigureOptions options;
      options.title = "Worst run per controller" + title_suffix;
      options.x_label = "t [s]";
      options.y_label = "end-effector error ‖e_a‖ [mm] (log scale)";
      options.extra_settings = "set logscale y\nset format y '%g'\n" + y_floor;
      PlotLines(lines, options, (fig_dir / "worst-runs").string());
      fig.worst_png = "figures/worst-runs.png";
      fig.worst_svg = "figures/worst-runs.svg";
    }
  } catch (const std::exception& e) {
    fig.error = e.what();
  }
  return fig;
}

RobustnessFigures WriteRobustnessReport(const RobustnessBatch& b, bool figures) {
  const std::filesystem::path dir(b.out_dir);
  WriteFileAtomically(dir / "runs.json", RobustnessRunsJsonText(b));
  WriteFileAtomically(dir / "report.json", RobustnessReportJson(b).dump(2) + "\n");
  RobustnessFigures fig;
  if (figures) {
    fig = WriteRobustnessFigures(b, b.out_dir);
  } else {
    fig.error = "--no-figures";
  }
  WriteFileAtomically(dir / "report.md", RobustnessReportMarkdown(b, fig));
  return fig;
}

namespace {

// A record written with a non-finite number (JSON null: a diverged run's NaN or ±inf) cannot be
// read back exactly; such a run is simulated again.
struct NotExactlyRecorded {};

double Number(const json& v) {
  if (v.is_null()) throw NotExactlyRecorded{};
  return v.get<double>();
}

// One record's results for one controller, back to a RunResult (the fields RunRecordJson writes;
// the channel sums are recomputed as the simulator computes them).
RunResult RunResultFromRecord(const json& r, std::uint64_t seed) {
  RunResult out;
  out.seed = seed;
  const std::string status = r.at("status").get<std::string>();
  if (status == RunStatusName(RunStatus::kCompleted)) {
    out.status = RunStatus::kCompleted;
  } else if (status == RunStatusName(RunStatus::kDiverged)) {
    out.status = RunStatus::kDiverged;
    const std::string reason = r.at("divergence_reason").get<std::string>();
    for (DivergenceReason d : {DivergenceReason::kNonFiniteState, DivergenceReason::kErrorBound}) {
      if (reason == DivergenceReasonName(d)) out.divergence = d;
    }
    if (out.divergence == DivergenceReason::kNone) {
      throw std::invalid_argument("unknown divergence_reason \"" + reason + "\"");
    }
  } else {
    throw std::invalid_argument("status \"" + status + "\" is not a finished run");
  }
  out.steps = r.at("steps").get<long>();
  RunMetrics& m = out.metrics;
  const auto read4 = [&r, &m](const char* key, double ChannelMetrics::*field) {
    const json& a = r.at(key);
    if (!a.is_array() || a.size() != 4)
      throw std::invalid_argument(std::string(key) + ": not 4 numbers");
    for (std::size_t i = 0; i < 4; ++i) m.channel[i].*field = Number(a[i]);
  };
  read4("itae", &ChannelMetrics::itae);
  read4("iae", &ChannelMetrics::iae);
  read4("ise", &ChannelMetrics::ise);
  read4("rms", &ChannelMetrics::rms);
  read4("max_abs", &ChannelMetrics::max_abs);
  m.control_effort = Number(r.at("control_effort"));
  m.peak_torque = Number(r.at("peak_torque"));
  m.jacobian_sigma_min = Number(r.at("jacobian_sigma_min"));
  m.duration = Number(r.at("duration"));
  ComputeChannelSum(&m);
  return out;
}

}  // namespace

std::vector<std::vector<RunResult>> LoadFinishedRuns(const std::string& runs_file,
                                                     const RobustnessBatch& batch) {
  const std::string source = runs_file;
  const json j = ParseJsonStrict(ReadTextFile(runs_file, "runs file"), source);
  if (!j.is_object() || j.value("schema", json()) != kRobustnessRunsSchema) {
    throw InputError(source + ": not a runs file of adrc robustness (expected \"schema\": \"" +
                     std::string(kRobustnessRunsSchema) + "\")");
  }
  // The job must be this one. Paths may differ (the same scenario reached another way); the
  // contents may not.
  const ojson expected = RobustnessRunsHeaderJson(batch);  // in file order: the first difference
  for (const auto& item : expected.items()) {
    const std::string& key = item.key();
    if (key == "program" || key == "partial" || key == "scenario_file" || key == "model_file") {
      continue;
    }
    json want = json::parse(item.value().dump()), have = j.value(key, json());
    if (key == "controllers" && have.is_array()) {  // compare names and configurations only
      for (json* list : {&want, &have}) {
        for (json& c : *list) {
          if (c.is_object()) c.erase("gains_file");
        }
      }
    }
    if (want != have) {
      const std::string shown = have.dump();
      throw InputError("--resume: " + source + " was written by another job: $." + key +
                       (key == "scenario" || key == "controllers"
                            ? " differs"
                            : " = " + shown.substr(0, 200) + ", this job has " + want.dump()) +
                       "; run it with the options of the interrupted batch, or without --resume "
                       "into another --out directory");
    }
  }
  std::vector<std::vector<RunResult>> results(batch.controllers.size(),
                                              std::vector<RunResult>(batch.samples.size()));
  for (auto& per : results) {
    for (RunResult& r : per) r.status = RunStatus::kInterrupted;
  }
  const json& runs = j.value("runs", json::array());
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const std::string where = source + ": $.runs[" + std::to_string(k) + "]";
    try {
      const json& rec = runs[k];
      const long index = rec.at("index").get<long>();
      if (index < 0 || static_cast<std::size_t>(index) >= batch.samples.size()) {
        throw std::invalid_argument("index " + std::to_string(index) + " out of range");
      }
      const PerturbationSample& s = batch.samples[static_cast<std::size_t>(index)];
      if (rec.at("seed").get<std::uint64_t>() != s.seed) {
        throw std::invalid_argument("seed differs from this job's run " + std::to_string(index));
      }
      for (std::size_t c = 0; c < batch.controllers.size(); ++c) {
        const auto it = rec.at("results").find(batch.controllers[c].name);
        if (it == rec.at("results").end()) continue;
        try {
          results[c][static_cast<std::size_t>(index)] = RunResultFromRecord(*it, s.seed);
        } catch (const NotExactlyRecorded&) {
          // left kInterrupted: run again
        }
      }
    } catch (const std::exception& e) {  // nlohmann type/out_of_range errors and ours
      throw InputError(where + ": malformed run record (" + e.what() + ")");
    }
  }
  return results;
}

ReplayRun LoadReplayRun(const std::string& argument, const std::optional<std::string>& controller) {
  ReplayRun run;
  const std::size_t hash = argument.rfind('#');
  if (hash == std::string::npos) {
    throw InputError("--replay \"" + argument + "\": expected DIR/runs.json#K (K: the run index)");
  }
  run.runs_file = argument.substr(0, hash);
  const std::string index_text = argument.substr(hash + 1);
  if (index_text.empty() || index_text.find_first_not_of("0123456789") != std::string::npos ||
      index_text.size() > 9) {
    throw InputError("--replay \"" + argument + "\": the run index \"" + index_text +
                     "\" must be a non-negative integer");
  }
  run.index = static_cast<std::size_t>(std::stoul(index_text));
  const std::string& source = run.runs_file;
  const json j = ParseJsonStrict(ReadTextFile(source, "runs file"), source);
  const JsonNode root(j, "$", source);
  JsonObjectReader obj = root.Object();
  for (const char* key :
       {"program", "partial", "scenario_file", "model_file", "base_seed", "sampling",
        "runs_requested", "perturbation", "nominal_values", "record_fields"}) {
    obj.Allow(key);
  }
  const JsonNode schema = obj.Required("schema");
  if (!schema.value().is_string() || schema.value().get<std::string>() != kRobustnessRunsSchema) {
    schema.Fail(std::string("not a runs file of adrc robustness (expected \"") +
                kRobustnessRunsSchema + "\")");
  }
  const JsonNode controllers = obj.Required("controllers");
  const std::size_t n_ctrl = controllers.ArraySize(1);
  std::vector<std::string> names;
  for (std::size_t c = 0; c < n_ctrl; ++c) {
    names.push_back(controllers.Element(c).Object().Required("name").String());
  }
  std::size_t ci = 0;
  if (controller) {
    const auto it = std::find(names.begin(), names.end(), *controller);
    if (it == names.end()) {
      std::string list;
      for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
      throw InputError("--controller " + *controller + ": not in the batch of " + source +
                       " (controllers: " + list + ")");
    }
    ci = static_cast<std::size_t>(it - names.begin());
  } else if (n_ctrl > 1) {
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    throw InputError("--replay " + argument + ": the batch has several controllers (" + list +
                     "); choose one with --controller");
  }
  run.controller = names[ci];

  // The base scenario with this controller's configuration.
  json scenario = obj.Required("scenario").value();
  scenario["controller"] = controllers.Element(ci).value().at("config");
  run.scenario = ScenarioFromJson(scenario, "", source + " ($.scenario)");

  const JsonNode params = obj.Required("parameters");
  std::vector<int> param_index;
  for (std::size_t k = 0; k < params.ArraySize(); ++k) {
    const JsonNode e = params.Element(k);
    const int idx = ParameterIndex(e.String());
    if (idx < 0) e.Fail("unknown plant parameter");
    param_index.push_back(idx);
  }
  const JsonNode runs = obj.Required("runs");
  const std::size_t n_runs = runs.ArraySize();
  std::optional<JsonNode> record;
  for (std::size_t k = 0; k < n_runs; ++k) {
    const JsonNode r = runs.Element(k);
    if (r.value().is_object() && r.value().contains("index") &&
        r.value().at("index").is_number_unsigned() &&
        r.value().at("index").get<std::uint64_t>() == run.index) {
      record = r;
      break;
    }
  }
  if (!record) {
    throw InputError("--replay " + argument + ": " + source + " has no run with index " +
                     index_text + " (" + std::to_string(n_runs) + " runs recorded)");
  }
  JsonObjectReader rec = record->Object();
  rec.Allow("index");
  rec.Allow("relative");
  run.seed = rec.Required("seed").Uint64();
  const JsonNode values = rec.Required("value");
  values.ArraySize(param_index.size(), param_index.size());
  for (std::size_t k = 0; k < param_index.size(); ++k) {
    ParameterByIndex(run.scenario.plant, param_index[k]) =
        values.Element(k).Number(NumberRange::Positive());
  }
  if (const std::optional<JsonNode> a = rec.Get("disturbance_amplitude")) {
    run.scenario.disturbance.amplitude.fill(a->Number(NumberRange::NonNegative()));
  }
  if (const std::optional<JsonNode> h = rec.Get("hold_interval")) {
    run.scenario.disturbance.hold_interval = h->Number(NumberRange::Positive());
  }
  const JsonNode results = rec.Required("results");
  if (!results.value().is_object() || !results.value().contains(run.controller)) {
    throw InputError("--replay " + argument + ": run " + index_text + " has no result for " +
                     run.controller + " (the batch was interrupted before it)");
  }
  run.record = results.value().at(run.controller);
  rec.Finish();
  obj.Finish();
  if (const std::string err = ValidateModelParameters(run.scenario.plant); !err.empty()) {
    throw InputError(source + ": run " + index_text + ": " + err);
  }
  if (const std::string err = ValidateScenario(run.scenario); !err.empty()) {
    throw InputError(source + ": run " + index_text + ": " + err);
  }
  return run;
}

}  // namespace adrc
