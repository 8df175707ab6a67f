#include "src/cli/identify_command.h"

#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>

#include "optim/identification/identification_job.h"
#include "optim/identification/identifier.h"
#include "src/cli/cli_common.h"
#include "src/common/input_error.h"
#include "src/common/output_marker.h"
#include "src/io/inputs/identification_log.h"
#include "src/io/inputs/scenario_json.h"
#include "src/io/reports/identification_figure.h"
#include "src/io/reports/identification_json.h"
#include "src/plot/identification_figures.h"

namespace adrc::cli {

void AddIdentifyCommand(CLI::App& app, IdentifyOptions* o) {
  CLI::App* cmd = app.add_subcommand(
      "identify",
      "Identify model parameters (masses, inertias, friction, …) from a log with Ceres; writes "
      "DIR/identified.json with estimates, standard deviations, correlations, identifiable "
      "combinations and a \"model\" usable as a nominal model");
  cmd->add_option("--log", o->log,
                  "Log CSV: t, q_xc, q_yc, q_phi, q_theta1, q_theta2, v_wl, v_wr, v_j1, v_j2, "
                  "tau_l, tau_r, tau_1, tau_2 [, F_x, F_y]; other columns ignored (a trace.csv "
                  "of adrc simulate is a log)")
      ->required();
  cmd->add_option("--scenario", o->scenario,
                  "Scenario whose nominal model is the prior (start and fallback); default: the "
                  "paper's values");
  cmd->add_option("--params", o->params,
                  "Parameters to identify: names (m0, J1, viscous_2, coulomb_1, l2, r, …) and "
                  "groups (masses, inertias, viscous, coulomb, geometry, default, all), "
                  "comma-separated")
      ->capture_default_str();
  cmd->add_option("--method", o->method, "equation-error, or output-error (refinement)")
      ->capture_default_str();
  cmd->add_option("--loss", o->loss,
                  "Robust loss on the whitened equations: none, huber:K or cauchy:K (K in "
                  "residual standard deviations, e.g. huber:1.5)")
      ->capture_default_str();
  cmd->add_option("--out", o->out, "Output directory")->capture_default_str();
  cmd->add_option("--window", o->window, "Savitzky-Golay window [s]")->capture_default_str();
  cmd->add_option("--order", o->order, "Savitzky-Golay polynomial degree (1-4)")
      ->capture_default_str();
  cmd->add_option("--stride", o->stride,
                  "Samples between equations (0 = the window length: disjoint windows, "
                  "independent errors)")
      ->capture_default_str();
  cmd->add_option("--input-hold", o->input_hold,
                  "zoh: the logged torque/force is held until the next row; linear: sampled, "
                  "interpolated")
      ->capture_default_str();
  cmd->add_flag("--skip-bad-rows", o->skip_bad_rows,
                "Drop rows with NaN/missing values and split the log at gaps instead of failing");
  cmd->add_option("--max-gap", o->max_gap, "A step above this multiple of the median step is a gap")
      ->capture_default_str();
  cmd->add_option("--max-relative-std", o->max_relative_std,
                  "A parameter whose standard deviation would exceed this fraction of its scale "
                  "is reported as not identifiable and held at the prior")
      ->capture_default_str();
  cmd->add_option("--segment", o->segment, "Output error: segment length [s]")
      ->capture_default_str();
  cmd->add_option("--coulomb-velocity", o->coulomb_velocity,
                  "Coulomb friction: v_eps of tanh(v / v_eps) [rad/s]")
      ->capture_default_str();
  cmd->add_option("--threads", o->threads, "Threads (0 = all cores)")->capture_default_str();
  cmd->add_flag("--strict", o->strict,
                "Fail (exit 2) when a requested parameter is not identifiable from the log");
  cmd->add_flag("--no-figures", o->no_figures, "Do not draw the torque figure");
}

namespace {

std::string Sci(double x, int digits = 4) {
  if (!std::isfinite(x)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*g", digits, x);
  return buf;
}

IdentificationJob JobOf(const IdentifyOptions& o) {
  IdentificationJob job;
  job.params = o.params;
  job.method = o.method;
  job.loss = o.loss;
  job.window = o.window;
  job.order = o.order;
  job.stride = o.stride;
  job.input_hold = o.input_hold;
  job.skip_bad_rows = o.skip_bad_rows;
  job.max_gap = o.max_gap;
  job.max_relative_std = o.max_relative_std;
  job.segment = o.segment;
  job.coulomb_velocity = o.coulomb_velocity;
  job.threads = o.threads;
  job.strict = o.strict;
  return job;
}

// std/scale is what the identifiability rule compares with --max-relative-std (the scale s_j
// is the prior's magnitude): unlike std/|estimate| it stays meaningful for estimates near 0.
void PrintParameterTable(const IdentificationResult& r) {
  std::printf("  %-10s %14s %12s %9s %12s  %s\n", "parameter", "estimate", "std", "std/scale",
              "prior", "status");
  for (const ParameterEstimate& e : r.parameters) {
    const bool ok = e.status == EstimateStatus::kIdentified;
    std::printf("  %-10s %14s %12s %9s %12s  %s\n", e.name.c_str(), Sci(e.estimate, 7).c_str(),
                ok ? Sci(e.std, 3).c_str() : "-",
                ok && e.scale > 0 ? (Sci(100.0 * e.std / e.scale, 2) + "%").c_str() : "-",
                Sci(e.prior, 6).c_str(),
                ok ? (e.at_bound ? "identified (at bound)" : "identified")
                   : "NOT identifiable (held at prior)");
  }
  for (const IdentifiedCombination& c : r.combinations) {
    std::printf("  identifiable combination: %s = %s +- %s\n", c.expression.c_str(),
                Sci(c.value, 7).c_str(), Sci(c.std, 3).c_str());
  }
}

void PrintFitQuality(const IdentificationResult& r) {
  std::printf("  condition number %s (identified parameters), %s (all requested); sigma^2 = %.4g\n",
              Sci(r.identifiability.condition_base).c_str(),
              std::isfinite(r.identifiability.condition_all)
                  ? Sci(r.identifiability.condition_all).c_str()
                  : "inf",
              r.residual_variance_factor);
  for (const CoordinateFit& f : r.fit) {
    std::printf("  fit %-7s RMS %-10s %-5s R^2 %.6f\n", f.name.c_str(), Sci(f.rms, 3).c_str(),
                f.unit.c_str(), f.r2);
  }
  for (const CoordinateFit& f : r.output_fit) {
    std::printf("  output fit %-7s RMS %-10s %-5s R^2 %.6f\n", f.name.c_str(),
                Sci(f.rms, 3).c_str(), f.unit.c_str(), f.r2);
  }
  for (const CeresRunSummary& s : r.ceres) {
    std::printf("  ceres [%s]: %s after %d iterations, cost %.6g -> %.6g\n", s.stage.c_str(),
                s.termination.c_str(), s.iterations, s.initial_cost, s.final_cost);
  }
}

void PrintSummary(const IdentifyOptions& o, const IdentificationLog& log,
                  const IdentificationResult& r, const std::string& figure) {
  std::printf(
      "%s identification from %s: %zu samples, %zu equations (window %d samples = %.3g s, "
      "stride %d), %.3f s\n",
      IdentificationMethodName(r.method), o.log.c_str(), log.size(), r.num_equations,
      2 * r.equations.half_width + 1, r.equations.window_seconds, r.equations.stride, r.seconds);
  PrintParameterTable(r);
  PrintFitQuality(r);
  for (const std::string& w : r.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  const std::filesystem::path out(o.out);
  std::printf("wrote %s and %s\n", (out / "identified.json").c_str(), (out / "model.json").c_str());
  if (!figure.empty()) std::printf("figure: %s (and .svg)\n", figure.c_str());
}

// Writes figures/torques.csv and draws figures/torques.{png,svg}; returns the PNG, or "" with a
// warning on stderr when gnuplot could not draw it (the CSV is written either way).
std::string DrawTorqueFigure(const std::string& dir, const IdentificationResult& r) {
  const std::string data = WriteTorqueComparisonCsv(dir, r);
  const std::string stem = (std::filesystem::path(dir) / "figures" / "torques").string();
  try {
    return PlotTorqueComparison(data, stem, std::string(IdentificationMethodName(r.method))).png;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "warning: torque figure not drawn: %s\n", e.what());
    return "";
  }
}

}  // namespace

int RunIdentify(const IdentifyOptions& o) {
  // Everything is checked before any work.
  RequireNonEmptyPath(o.out, "--out");
  const IdentificationJob job = JobOf(o);
  if (const std::string err = job.Validate(); !err.empty()) throw InputError(err);
  const IdentificationOptions opt = ResolveIdentificationOptions(job);
  IdentifiedParameters<double> prior;
  std::string prior_source;
  if (o.scenario) {
    prior.model = LoadScenarioFile(*o.scenario).nominal;
    prior_source = *o.scenario + " (nominal_model)";
  }
  LogReadOptions lo;
  lo.skip_bad_rows = job.skip_bad_rows;
  lo.max_gap_factor = job.max_gap;
  const IdentificationLog log = LoadIdentificationLog(o.log, lo);
  PrepareOutputDirectory(o.out);
  MarkOutputIncomplete(o.out, "adrc identify");

  const IdentificationResult r = Identify(log, prior, opt);

  const std::string figure = o.no_figures ? std::string() : DrawTorqueFigure(o.out, r);
  IdentificationReportInput in;
  in.log_file = o.log;
  in.log = &log;
  in.prior_source = prior_source;
  in.options = &opt;
  in.figure = figure;
  WriteIdentificationFiles(o.out, r, in);
  MarkOutputComplete(o.out);
  PrintSummary(o, log, r, figure);
  return 0;
}

}  // namespace adrc::cli
