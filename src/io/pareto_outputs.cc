#include "src/io/pareto_outputs.h"

#include <cmath>
#include <sstream>

#include "src/common/atomic_file.h"
#include "src/common/input_error.h"
#include "src/common/number_format.h"
#include "src/io/json_reader.h"
#include "src/io/run_result_json.h"

namespace adrc {

namespace {

nlohmann::json Epsilon(double e) {
  return std::isfinite(e) ? nlohmann::json(e) : nlohmann::json(nullptr);
}

nlohmann::json PointToJson(const ParetoPoint& p) {
  nlohmann::json archive = nlohmann::json::array();
  for (const FrontCandidate& c : p.archive)
    archive.push_back({{"x", c.x}, {"objective", c.objective}, {"metric", c.metric}});
  return {{"index", p.index},
          {"epsilon", Epsilon(p.epsilon)},
          {"best_x", p.best_x},
          {"training", {{"objective", p.objective}, {"metric", p.metric}}},
          {"validation", {{"objective", p.validation_objective}, {"metric", p.validation_metric}}},
          {"feasible", p.feasible},
          {"evaluations", p.evaluations},
          {"lowest_metric", p.lowest_metric},
          {"archive", archive},
          {"dominated", p.dominated},
          {"knee", p.knee}};
}

ParetoPoint PointFromJson(const nlohmann::json& j) {
  ParetoPoint p;
  p.index = j.at("index");
  if (!j.at("epsilon").is_null()) p.epsilon = j.at("epsilon");
  p.best_x = j.at("best_x").get<std::vector<double>>();
  p.objective = j.at("training").at("objective");
  p.metric = j.at("training").at("metric");
  p.validation_objective = j.at("validation").at("objective");
  p.validation_metric = j.at("validation").at("metric");
  p.feasible = j.at("feasible");
  p.evaluations = j.at("evaluations");
  p.lowest_metric = j.at("lowest_metric");
  for (const auto& c : j.at("archive"))
    p.archive.push_back({c.at("x").get<std::vector<double>>(), c.at("objective"), c.at("metric")});
  return p;
}

}  // namespace

nlohmann::json ParetoOptionsToJson(const ParetoOptions& o) {
  return {{"metric", ConstraintMetricName(o.metric)}, {"points", o.points}};
}

ParetoOptions ParetoOptionsFromJson(const nlohmann::json& j, const std::string& source) {
  ParetoOptions o;
  try {
    if (std::string e = ParseParetoMetric(j.at("metric"), &o.metric); !e.empty())
      throw InputError(source + ": $.pareto.metric: " + e);
    o.points = j.at("points");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source + ": $.pareto: " + e.what());
  }
  return o;
}

nlohmann::json ParetoCheckpointToJson(const nlohmann::json& job_json,
                                      const std::vector<ParetoPoint>& finished) {
  nlohmann::json points = nlohmann::json::array();
  for (const ParetoPoint& p : finished) points.push_back(PointToJson(p));
  return {{"schema", kParetoCheckpointSchema}, {"job", job_json}, {"finished", points}};
}

std::vector<ParetoPoint> LoadParetoCheckpointFile(const std::string& path,
                                                  const nlohmann::json& job_json) {
  const nlohmann::json ck = ParseJsonStrict(ReadTextFile(path, "Pareto checkpoint"), path);
  if (ck.value("job", nlohmann::json()) != job_json)
    throw InputError(path + ": the checkpoint belongs to another job");
  std::vector<ParetoPoint> points;
  try {
    for (const auto& p : ck.at("finished")) points.push_back(PointFromJson(p));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not a valid Pareto checkpoint (" + e.what() + ")");
  }
  return points;
}

std::string ParetoPointDir(int k) { return "points/" + std::to_string(k); }

std::string ParetoCsv(const std::vector<ParetoPoint>& points) {
  std::ostringstream csv;
  csv << "point,epsilon,feasible,dominated,knee,objective,metric,validation_objective,"
         "validation_metric,evaluations,gains_file\n";
  for (const ParetoPoint& p : points) {
    csv << p.index << ",";
    if (std::isfinite(p.epsilon)) csv << FormatNumber(p.epsilon);
    csv << "," << p.feasible << "," << p.dominated << "," << p.knee << ","
        << FormatNumber(p.objective) << "," << FormatNumber(p.metric) << ","
        << FormatNumber(p.validation_objective) << "," << FormatNumber(p.validation_metric) << ","
        << p.evaluations << "," << ParetoPointDir(p.index) << "/gains.json\n";
  }
  return csv.str();
}

nlohmann::json ParetoJson(const std::filesystem::path& dir, const ParetoOptions& options,
                          const TuneJob& job, const ParetoResult& result) {
  nlohmann::json points = nlohmann::json::array();
  for (const ParetoPoint& p : result.points) {
    nlohmann::json j = PointToJson(p);
    const std::string gains = ParetoPointDir(p.index) + "/gains.json";
    j["gains_file"] = gains;
    j["gains"] = ParseJsonStrict(ReadTextFile((dir / gains).string(), "gain set"), gains);
    points.push_back(j);
  }
  return {{"schema", kParetoSchema},
          {"metric", ConstraintMetricName(options.metric)},
          {"unit", ConstraintMetricUnit(options.metric)},
          {"statistic", "max over the training runs"},
          {"objective", ObjectiveKindString(job.objective)},
          {"points", points},
          {"knee", result.knee ? nlohmann::json(*result.knee) : nlohmann::json(nullptr)}};
}

void WriteParetoOutputs(const std::filesystem::path& dir, const ParetoOptions& options,
                        const TuneJob& job, const ParetoResult& result) {
  WriteFileAtomically(dir / "pareto.csv", ParetoCsv(result.points));
  WriteFileAtomically(dir / "pareto.json", DumpJson(ParetoJson(dir, options, job, result)));
}

}  // namespace adrc
