#include "src/cli/identify_command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <thread>

#include "optim/identification/identifier.h"
#include "src/common/atomic_file.h"
#include "src/common/input_error.h"
#include "src/io/identification_json.h"
#include "src/io/identification_log.h"
#include "src/io/json_reader.h"
#include "src/io/run_result_json.h"
#include "src/io/scenario_json.h"
#include "src/plot/gnuplot_figures.h"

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

void CheckPositive(const char* flag, double value) {
  if (!std::isfinite(value) || !(value > 0.0)) {
    throw InputError(std::string(flag) + " = " + FormatNumber(value) + ": must be a number > 0");
  }
}

std::string Sci(double x, int digits = 4) {
  if (!std::isfinite(x)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*g", digits, x);
  return buf;
}

}  // namespace

int RunIdentify(const IdentifyOptions& o) {
  // Everything is checked before any work.
  IdentificationOptions opt;
  opt.parameters = ParseIdentificationParameterList(o.params);
  opt.method = ParseIdentificationMethod(o.method);
  opt.loss = ParseLossSpec(o.loss);
  CheckPositive("--window", o.window);
  CheckPositive("--max-gap", o.max_gap);
  CheckPositive("--max-relative-std", o.max_relative_std);
  CheckPositive("--segment", o.segment);
  CheckPositive("--coulomb-velocity", o.coulomb_velocity);
  if (o.order < 1 || o.order > 4)
    throw InputError("--order = " + std::to_string(o.order) + ": must be in 1 … 4");
  if (o.stride < 0) throw InputError("--stride = " + std::to_string(o.stride) + ": must be >= 0");
  if (o.threads < 0) throw InputError("--threads must be >= 0");
  if (o.input_hold == "zoh") {
    opt.differentiator.hold = InputHold::kZeroOrderHold;
  } else if (o.input_hold == "linear") {
    opt.differentiator.hold = InputHold::kLinear;
  } else {
    throw InputError("--input-hold = \"" + o.input_hold + "\": allowed: zoh, linear");
  }
  opt.differentiator.window = o.window;
  opt.differentiator.order = o.order;
  opt.differentiator.stride = o.stride;
  opt.identifiability.max_scaled_std = o.max_relative_std;
  opt.segment_duration = o.segment;
  opt.coulomb_velocity = o.coulomb_velocity;
  opt.strict = o.strict;
  opt.threads = o.threads > 0 ? o.threads
                              : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

  IdentifiedParameters<double> prior;
  std::string prior_source;
  if (o.scenario) {
    const Scenario scenario = LoadScenarioFile(*o.scenario);
    prior.model = scenario.nominal;
    prior_source = *o.scenario + " (nominal_model)";
  }
  LogReadOptions lo;
  lo.skip_bad_rows = o.skip_bad_rows;
  lo.max_gap_factor = o.max_gap;
  const IdentificationLog log = LoadIdentificationLog(o.log, lo);

  const IdentificationResult r = Identify(log, prior, opt);

  // Outputs.
  const std::filesystem::path out(o.out);
  std::string figure;
  if (!o.no_figures) {
    const std::filesystem::path fig = out / "figures";
    std::filesystem::create_directories(fig);
    std::ostringstream csv;
    csv << "t,tau_l,tau_r,tau_1,tau_2,model_tau_l,model_tau_r,model_tau_1,model_tau_2\n";
    const auto& eq = r.equations.data.equations;
    csv.precision(10);
    for (std::size_t k = 0; k < eq.size(); ++k) {
      csv << eq[k].t;
      for (int i = 0; i < 4; ++i) csv << ',' << eq[k].tau[i];
      for (int i = 0; i < 4; ++i) csv << ',' << r.predicted_torque[k][i];
      csv << '\n';
    }
    const std::string data = (fig / "torques.csv").string();
    WriteFileAtomically(data, csv.str());
    const char* names[4] = {"tau_l", "tau_r", "tau_1", "tau_2"};
    std::vector<LineSpec> lines;
    // The pitch torque (gravity-loaded, several N m) on the right axis.
    for (int i = 0; i < 4; ++i) {
      const std::string axes = i == 3 ? " axes x1y2" : "";
      const std::string label = std::string(names[i]) + (i == 3 ? " (right axis)" : "");
      lines.push_back({label + " measured", data, "t", names[i], 1.0, 1.0,
                       "lines lt " + std::to_string(i + 1) + " lw 1.5" + axes});
      lines.push_back({label + " model", data, "t", std::string("model_") + names[i], 1.0, 1.0,
                       "lines lt " + std::to_string(i + 1) + " dt 2 lw 1.5" + axes});
    }
    FigureOptions fo;
    fo.title = "Measured vs model-predicted torques (" +
               std::string(IdentificationMethodName(r.method)) +
               ", filtered with the differentiator kernel)";
    fo.x_label = "t [s]";
    fo.y_label = "wheel and turret torque [N m]";
    fo.extra_settings = "set ytics nomirror\nset y2tics\nset y2label 'pitch torque tau_2 [N m]'";
    try {
      figure = PlotLines(lines, fo, (fig / "torques").string()).png;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "warning: torque figure not drawn: %s\n", e.what());
    }
  }
  IdentificationReportInput in;
  in.log_file = o.log;
  in.log = &log;
  in.prior_source = prior_source;
  in.options = &opt;
  in.figure = figure;
  WriteFileAtomically(out / "identified.json", DumpJson(IdentificationResultToJson(r, in)));
  // The model alone (adrc.model/1, LoadModelFile reads it too), the object on one line so that
  // shell scripts can splice it into a scenario's "nominal_model".
  WriteFileAtomically(
      out / "model.json",
      std::string("{\n  \"schema\": \"") + kModelSchema + "\",\n  \"description\": " +
          nlohmann::json("identified by adrc identify (" +
                         std::string(IdentificationMethodName(r.method)) + ") from " + o.log)
              .dump() +
          ",\n  \"model\": " + ModelParamsToJson(r.estimate.model).dump() + "\n}\n");

  // Summary.
  std::printf(
      "%s identification from %s: %zu samples, %zu equations (window %d samples = %.3g s, "
      "stride %d), %.3f s\n",
      IdentificationMethodName(r.method), o.log.c_str(), log.size(), r.num_equations,
      2 * r.equations.half_width + 1, r.equations.window_seconds, r.equations.stride, r.seconds);
  // std/scale is what the identifiability rule compares with --max-relative-std (the scale s_j
  // is the prior's magnitude): unlike std/|estimate| it stays meaningful for estimates near 0.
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
  for (const std::string& w : r.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  std::printf("wrote %s and %s\n", (out / "identified.json").c_str(), (out / "model.json").c_str());
  if (!figure.empty()) std::printf("figure: %s (and .svg)\n", figure.c_str());
  return 0;
}

}  // namespace adrc::cli
