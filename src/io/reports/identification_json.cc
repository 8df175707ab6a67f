#include "src/io/reports/identification_json.h"

#include <cmath>
#include <filesystem>

#include "src/common/atomic_file.h"
#include "src/io/inputs/model_file_json.h"
#include "src/io/json/json_writing.h"

namespace adrc {

using nlohmann::json;

namespace {

json Finite(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

json CeresJson(const CeresRunSummary& s) {
  return json{{"stage", s.stage},
              {"termination", s.termination},
              {"message", s.message},
              {"usable", s.usable},
              {"iterations", s.iterations},
              {"initial_cost", Finite(s.initial_cost)},
              {"final_cost", Finite(s.final_cost)},
              {"residual_blocks", s.num_residual_blocks},
              {"residuals", s.num_residuals},
              {"parameters", s.num_parameters}};
}

json FitJson(const std::vector<CoordinateFit>& fit) {
  json out = json::object();
  for (const CoordinateFit& f : fit) {
    out[f.name] = {{"unit", f.unit},
                   {"count", f.count},
                   {"rms", Finite(f.rms)},
                   {"r2", Finite(f.r2)},
                   {"mean", Finite(f.mean)},
                   {"max_abs", Finite(f.max_abs)},
                   {"whitening_std", Finite(f.whitening_std)},
                   {"lag1_autocorrelation", Finite(f.lag1_autocorrelation)}};
  }
  return out;
}

const char* DependenceName(DependenceKind k) {
  switch (k) {
    case DependenceKind::kNotExcited:
      return "not_excited";
    case DependenceKind::kLinearlyDependent:
      return "linearly_dependent";
    case DependenceKind::kPoorlyExcited:
      return "poorly_excited";
    case DependenceKind::kNoiseDominated:
      return "noise_dominated";
  }
  return "unknown";
}

// value and delta-method std of a derived quantity f(θ) with gradient entries per index.
json Derived(const IdentificationResult& r, const std::string& expression, double value,
             const std::vector<std::pair<int, double>>& gradient) {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(r.identified.size()));
  bool any = false;
  for (std::size_t b = 0; b < r.identified.size(); ++b) {
    const int index = r.parameters[static_cast<std::size_t>(r.identified[b])].index;
    for (const auto& [i, d] : gradient) {
      if (i == index) {
        g[static_cast<Eigen::Index>(b)] = d;
        any = true;
      }
    }
  }
  const double var = any ? g.dot(r.covariance * g) : std::nan("");
  return json{{"expression", expression},
              {"value", value},
              {"std", any ? Finite(std::sqrt(std::max(0.0, var))) : json(nullptr)}};
}

// The log's statistics (the first 50 skipped rows with their reasons).
json LogJson(const IdentificationReportInput& in) {
  const IdentificationLog& log = *in.log;
  json skipped = json::array();
  for (std::size_t i = 0; i < log.skipped.size() && i < 50; ++i) skipped.push_back(log.skipped[i]);
  return {{"file", in.log_file},
          {"data_rows", log.data_rows},
          {"samples", log.size()},
          {"skipped_rows", log.data_rows - log.size()},
          {"skipped", skipped},
          {"segments", log.segment_starts.size()},
          {"duration", log.samples.back().t - log.samples.front().t},
          {"median_step", log.median_step},
          {"min_step", log.min_step},
          {"max_step", log.max_step},
          {"has_force", log.has_force},
          {"ignored_columns", log.ignored_columns}};
}

// The options the identification ran with.
json SettingsJson(const IdentificationResult& r, const IdentificationOptions& o) {
  json names = json::array();
  for (const ParameterEstimate& e : r.parameters) names.push_back(e.name);
  json settings = {
      {"parameters", names},
      {"loss", o.loss.ToString()},
      {"differentiator",
       {{"type", "savitzky-golay"},
        {"order", o.differentiator.order},
        {"window_samples", 2 * r.equations.half_width + 1},
        {"window_seconds", r.equations.window_seconds},
        {"stride", r.equations.stride},
        {"input_hold", o.differentiator.hold == InputHold::kZeroOrderHold ? "zoh" : "linear"}}},
      {"max_relative_std", o.identifiability.max_scaled_std},
      {"rank_tolerance", o.identifiability.rank_tolerance},
      {"coulomb_velocity", o.coulomb_velocity},
      {"kinematic_residuals", r.kinematics},
      {"jacobian", r.affine_regressor
                       ? "ceres::Jet autodiff; residual affine in the free parameters, so the "
                         "regressor is evaluated once and reused"
                       : "ceres::Jet autodiff at every iteration (nonlinear in the free "
                         "parameters)"}};
  if (r.method == IdentificationMethod::kOutputError) {
    settings["segment_duration"] = o.segment_duration;
  }
  return settings;
}

// One requested parameter: estimate, uncertainty, status (and why it is not identifiable).
json ParameterJson(const IdentificationResult& r, std::size_t k) {
  const ParameterEstimate& e = r.parameters[k];
  const bool ok = e.status == EstimateStatus::kIdentified;
  json p = {{"estimate", e.estimate},
            {"std", ok ? Finite(e.std) : json(nullptr)},
            {"relative_std",
             ok && e.estimate != 0.0 ? Finite(e.std / std::abs(e.estimate)) : json(nullptr)},
            {"scaled_std", ok && e.scale > 0.0 ? Finite(e.std / e.scale) : json(nullptr)},
            {"prior", e.prior},
            {"unit", std::string(kIdentificationParameterUnits[static_cast<std::size_t>(e.index)])},
            {"identifiable", ok},
            {"status", ok ? "identified" : "not_identifiable"},
            {"at_bound", e.at_bound},
            {"noise_fraction", k < r.identifiability.noise_fraction.size()
                                   ? Finite(r.identifiability.noise_fraction[k])
                                   : json(nullptr)}};
  if (!ok) p["reason"] = e.reason;
  for (const IdentifiedCombination& c : r.combinations) {
    if (c.terms.front().index == e.index) p["stands_for"] = c.expression;
  }
  return p;
}

// {"parameters": names of the identified ones, "matrix": rows of `m`}.
json IdentifiedMatrixJson(const IdentificationResult& r, const Eigen::MatrixXd& m) {
  json names = json::array();
  for (int b : r.identified) names.push_back(r.parameters[static_cast<std::size_t>(b)].name);
  json matrix = json::array();
  for (Eigen::Index a = 0; a < m.rows(); ++a) {
    json row = json::array();
    for (Eigen::Index b = 0; b < m.cols(); ++b) row.push_back(Finite(m(a, b)));
    matrix.push_back(row);
  }
  return {{"parameters", names}, {"matrix", matrix}};
}

// One identified combination: the estimate of its first term stands for all of it.
json CombinationJson(const IdentifiedCombination& c) {
  json terms = json::object();
  for (const CombinationTerm& t : c.terms) {
    terms[std::string(kIdentificationParameterNames[static_cast<std::size_t>(t.index)])] =
        t.coefficient;
  }
  const std::string first(
      kIdentificationParameterNames[static_cast<std::size_t>(c.terms.front().index)]);
  return {{"expression", c.expression},
          {"terms", terms},
          {"value", c.value},
          {"std", Finite(c.std)},
          {"note", "the estimate of " + first +
                       " stands for this combination, the others held at their prior values"}};
}

// Rank, conditioning, combinations and the parameters not identifiable, with why.
json IdentifiabilityJson(const IdentificationResult& r) {
  const IdentifiabilityAnalysis& ia = r.identifiability;
  json combos = json::array();
  for (const IdentifiedCombination& c : r.combinations) combos.push_back(CombinationJson(c));
  json unident = json::array();
  for (std::size_t k = 0; k < ia.dependent.size(); ++k) {
    const ParameterEstimate& e = r.parameters[static_cast<std::size_t>(ia.dependent[k])];
    unident.push_back({{"parameter", e.name},
                       {"kind", DependenceName(ia.dependence[k])},
                       {"relative_std_if_identified", Finite(ia.dependent_scaled_std[k])},
                       {"reason", e.reason}});
  }
  return {{"requested", r.parameters.size()},
          {"identified", r.identified.size()},
          {"numerical_rank", ia.numerical_rank},
          {"condition_number", Finite(ia.condition_base)},
          {"condition_number_all_requested", Finite(ia.condition_all)},
          {"singular_values", ia.singular_values},
          {"combinations", combos},
          {"not_identifiable", unident}};
}

// Total mass, K = m2 l2 / 2 and I2 = J2 + m2 l2² / 4, with their standard deviations.
json DerivedJson(const IdentificationResult& r) {
  const ModelParams& m = r.estimate.model;
  return {{"total_mass",
           Derived(r, "m0 + m1 + m2", m.m0 + m.m1 + m.m2, {{0, 1.0}, {1, 1.0}, {2, 1.0}})},
          {"K", Derived(r, "m2 l2 / 2", m.m2 * m.l2 / 2, {{2, m.l2 / 2}, {4, m.m2 / 2}})},
          {"I2", Derived(r, "J2 + m2 l2^2 / 4", m.J2 + m.m2 * m.l2 * m.l2 / 4,
                         {{7, 1.0}, {2, m.l2 * m.l2 / 4}, {4, m.m2 * m.l2 / 2}})}};
}

json ExcitationJson(const IdentificationResult& r) {
  json excitation = json::array();
  for (const MotionExcitation& e : r.excitation) {
    excitation.push_back({{"motion", e.name},
                          {"unit", e.unit},
                          {"rms_velocity", e.rms_velocity},
                          {"rms_acceleration", e.rms_acceleration},
                          {"moving", e.moving}});
  }
  return excitation;
}

// Residual statistics, output-error fit, Ceres summaries and Coulomb friction (if any).
void AddFitSections(const IdentificationResult& r, json* j) {
  (*j)["residuals"] = {{"equations", r.num_equations},
                       {"components_per_equation", r.kinematics ? 7 : 4},
                       {"variance_factor", Finite(r.residual_variance_factor)},
                       {"downweighted_equations", r.num_downweighted},
                       {"coordinates", FitJson(r.fit)}};
  if (r.method == IdentificationMethod::kOutputError) {
    (*j)["output_error"] = {{"segments", r.output_error_segments},
                            {"channels", FitJson(r.output_fit)}};
  }
  json ceres = json::array();
  for (const CeresRunSummary& s : r.ceres) ceres.push_back(CeresJson(s));
  (*j)["ceres"] = ceres;
  if (r.estimate.coulomb[0] != 0.0 || r.estimate.coulomb[1] != 0.0 ||
      r.estimate.coulomb[2] != 0.0 || r.estimate.coulomb[3] != 0.0) {
    (*j)["coulomb_friction"] = {
        {"values", r.estimate.coulomb},
        {"note", "not part of the controller model format: \"model\" leaves Coulomb friction out"}};
  }
}

}  // namespace

json IdentificationResultToJson(const IdentificationResult& r,
                                const IdentificationReportInput& in) {
  json j;
  j["schema"] = kIdentificationSchema;
  j["program"] = ProgramInfoJson();
  j["method"] = IdentificationMethodName(r.method);
  if (in.log != nullptr) j["log"] = LogJson(in);
  j["prior"] = {{"source", in.prior_source.empty() ? json("paper defaults (ModelParameters)")
                                                   : json(in.prior_source)},
                {"model", ModelParamsToJson(r.prior.model)}};
  if (in.options != nullptr) j["settings"] = SettingsJson(r, *in.options);
  json params = json::object();
  for (std::size_t k = 0; k < r.parameters.size(); ++k) {
    params[r.parameters[k].name] = ParameterJson(r, k);
  }
  j["parameters"] = params;
  j["correlation"] = IdentifiedMatrixJson(r, r.correlation);
  j["covariance"] = IdentifiedMatrixJson(r, r.covariance);
  j["identifiability"] = IdentifiabilityJson(r);
  j["derived"] = DerivedJson(r);
  j["excitation"] = ExcitationJson(r);
  AddFitSections(r, &j);
  j["figure"] = in.figure.empty() ? json(nullptr) : json(in.figure);
  j["warnings"] = r.warnings;
  j["model"] = ModelParamsToJson(r.estimate.model);
  return j;
}

void WriteIdentificationFiles(const std::string& dir, const IdentificationResult& result,
                              const IdentificationReportInput& input) {
  const std::filesystem::path out(dir);
  WriteFileAtomically(out / "identified.json", DumpJson(IdentificationResultToJson(result, input)));
  WriteFileAtomically(out / "model.json",
                      ModelFileText(result.estimate.model,
                                    "identified by adrc identify (" +
                                        std::string(IdentificationMethodName(result.method)) +
                                        ") from " + input.log_file));
}

}  // namespace adrc
