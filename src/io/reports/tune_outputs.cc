#include "src/io/reports/tune_outputs.h"

#include <limits>
#include <sstream>

#include "optim/tuner/constraint_report.h"
#include "optim/tuner/tune_diagnostics.h"
#include "src/common/atomic_file.h"
#include "src/common/number_format.h"
#include "src/io/inputs/hardware_provenance.h"
#include "src/io/inputs/model_file_json.h"
#include "src/io/inputs/scenario_json.h"
#include "src/io/inputs/tune_job_json.h"
#include "src/io/json/json_writing.h"
#include "src/io/reports/run_result_json.h"

namespace adrc {

namespace {

nlohmann::json ValidationToJson(const TuneJob& job, const TuneValidation& v) {
  return {{"runs", job.validate_seeds},
          {"seeds_from", job.validation_seed()},
          {"initial_objective", v.start.objective},
          {"final_objective", v.best.objective},
          {"initial_diverged", v.start.diverged},
          {"final_diverged", v.best.diverged},
          {"initial_itae", v.start.itae},
          {"final_itae", v.best.itae},
          {"initial_peak_torque", v.start.peak_torque},
          {"final_peak_torque", v.best.peak_torque},
          {"initial_failed", v.start.failed},
          {"final_failed", v.best.failed},
          {"initial_deployment", DeploymentMetricsToJson(v.start.worst_deployment)},
          {"final_deployment", DeploymentMetricsToJson(v.best.worst_deployment)},
          {"improvement", 1.0 - v.best.objective / v.start.objective}};
}

// The dimensions of the best point within 1 % of a bound (tune_diagnostics.h).
nlohmann::json AtBoundsJson(const TuneJob& job, const TuningSummary& s) {
  nlohmann::json out = nlohmann::json::array();
  for (const BoundContact& b : DimensionsAtBounds(job.space, s.best_x)) {
    out.push_back({{"dimension", b.label},
                   {"bound", b.upper ? "upper" : "lower"},
                   {"value", b.value},
                   {"limit", b.bound},
                   {"unit", b.unit}});
  }
  return out;
}

nlohmann::json WarningsJson(const TuneJob& job) {
  nlohmann::json out = nlohmann::json::array();
  if (auto w = IdealHardwareWarning(job.scenario.hardware)) out.push_back(*w);
  return out;
}

nlohmann::json ConstraintsToJson(const std::vector<ConstraintReport>& reports) {
  nlohmann::json a = nlohmann::json::array();
  for (const ConstraintReport& r : reports) {
    nlohmann::json j = {{"constraint", DeploymentConstraintString(r.constraint)},
                        {"metric", ConstraintMetricName(r.constraint.metric)},
                        {"statistic", ConstraintStatisticName(r.constraint)},
                        {"limit", r.constraint.limit},
                        {"training", r.training},
                        {"training_margin", r.training_margin()},
                        {"met_on_training", r.met_on_training()},
                        {"active", r.active()}};
    if (r.validation) {
      j["validation"] = *r.validation;
      j["validation_margin"] = r.constraint.Normalized(*r.validation);
      j["met_on_validation"] = r.met_on_validation();
    }
    a.push_back(j);
  }
  return a;
}

}  // namespace

std::string TuneHistoryCsv(const SearchSpace& space, const std::vector<TuningRecord>& history,
                           const std::vector<DeploymentConstraint>& constraints) {
  std::ostringstream csv;
  csv << "evaluation,stage,objective,best_so_far,diverged_runs,wall_time";
  for (const DeploymentConstraint& c : constraints)
    csv << "," << ConstraintMetricName(c.metric) << "@" << ConstraintStatisticName(c);
  for (const SearchDimension& d : space.dimensions) csv << "," << d.Label();
  csv << "\n";
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < history.size(); ++i) {
    const TuningRecord& r = history[i];
    best = std::min(best, r.objective);
    csv << i << "," << r.stage << "," << FormatNumber(r.objective) << "," << FormatNumber(best)
        << "," << r.diverged << "," << FormatNumber(r.wall_time);
    for (std::size_t k = 0; k < constraints.size(); ++k)
      csv << "," << FormatNumber(k < r.constraints.size() ? r.constraints[k] : 0.0);
    for (int d = 0; d < space.size(); ++d)
      csv << "," << FormatNumber(space.ToValue(d, r.x[static_cast<std::size_t>(d)]));
    csv << "\n";
  }
  return csv.str();
}

nlohmann::json TuneSummaryToJson(const TuneJob& job, const TuneJobResult& result) {
  const TuningSummary& s = result.summary;
  nlohmann::json j = {{"schema", "adrc.tune-summary/1"},
                      {"termination", TuningTerminationName(s.termination)},
                      {"message", s.message},
                      {"evaluations", s.evaluations},
                      {"replayed_evaluations", s.replayed_evaluations},
                      {"wall_time", s.wall_time},
                      {"training",
                       {{"runs", job.train_seeds},
                        {"initial_objective", s.initial_objective},
                        {"final_objective", s.final_objective}}},
                      {"at_bounds", AtBoundsJson(job, s)},
                      {"warnings", WarningsJson(job)},
                      {"program", ProgramInfoJson()}};
  if (result.validation) j["validation"] = ValidationToJson(job, *result.validation);
  if (!job.objective.constraints.empty()) {
    j["training"]["feasible"] = s.feasible;
    j["constraints"] = ConstraintsToJson(ReportConstraints(job, result));
  }
  return j;
}

GainSet TunedGainSet(const TuneJob& job, const TuneJobResult& result,
                     const nlohmann::json& summary_json) {
  GainSet gains;
  gains.controller = result.best_config;
  gains.provenance = {{"tool", "adrc tune"},
                      {"program", ProgramInfoJson()},
                      {"job", TuneJobToJson(job)},
                      {"scenario_hash", ScenarioHash(job.scenario)},
                      {"summary", summary_json}};
  gains.provenance["job"].erase("scenario");  // the hash identifies it; keep the file small
  // The nominal model the gains were tuned with (an adrc.model/1 object): adrc export puts it
  // into the deployment files unless told otherwise.
  gains.provenance["nominal_model"] = {
      {"schema", kModelSchema},
      {"description", "the nominal model " + std::string(ControllerName(job.space.controller)) +
                          " was tuned with: " +
                          (job.model_file.empty() ? "nominal_model of " + job.scenario_file
                                                  : "model file " + job.model_file)},
      {"model", ModelParamsToJson(job.scenario.nominal)}};
  gains.provenance["hardware"] = HardwareProvenanceJson(job.scenario.hardware);  // the plant's
  return gains;
}

void WriteTuneOutputs(const std::filesystem::path& dir, const TuneJob& job,
                      const TuneJobResult& result) {
  WriteFileAtomically(dir / "history.csv",
                      TuneHistoryCsv(job.space, result.history, job.objective.constraints));
  const nlohmann::json summary = TuneSummaryToJson(job, result);
  WriteFileAtomically(dir / "summary.json", DumpJson(summary));
  WriteFileAtomically(dir / "gains.json",
                      DumpJson(GainSetToJson(TunedGainSet(job, result, summary))));
}

std::string TuneConvergenceTitle(const TuneJob& job) {
  return "Convergence: " + std::string(ControllerName(job.space.controller)) + " on " +
         job.scenario.name;
}

std::string TuneObjectiveLabel(const TuneJob& job) {
  return "training objective (" + ObjectiveKindString(job.objective) + ") [m·s²]";
}

}  // namespace adrc
