#include "src/io/reports/pareto_outputs.h"

#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "src/common/atomic_file.h"
#include "src/common/input_error.h"
#include "src/common/number_format.h"
#include "src/io/inputs/tune_job_json.h"
#include "src/io/json/json_reader.h"
#include "src/io/json/json_writing.h"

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

// The training or validation figures of a point.
void ReadFigures(JsonObjectReader r, double* objective, double* metric) {
  *objective = r.Required("objective").Number(NumberRange::NonNegative());
  *metric = r.Required("metric").Number(NumberRange::NonNegative());
  r.Finish();
}

// A finished point of the sweep of `job`, the one after point `before` (−1: the first). In a
// chain the points finish in order (its index is before + 1); with --pareto-start first,
// point 0 comes first and the others finish in any order (indices increasing).
ParetoPoint PointFromJson(const JsonNode& node, int before, const TuneJob& job,
                          const ParetoOptions& options) {
  JsonObjectReader r = node.Object();
  ParetoPoint p;
  const JsonNode index = r.Required("index");
  p.index = static_cast<int>(index.Integer(0, options.points - 1));
  if (options.start == ParetoStart::kChain || before < 0) {
    if (p.index != before + 1)
      index.Fail("must be " + std::to_string(before + 1) + " (the points in order)");
  } else if (p.index <= before) {
    index.Fail("must be > " + std::to_string(before) + " (the points in order)");
  }
  p.epsilon = r.Required("epsilon").NullableNumber(NumberRange::NonNegative(), NumberRange::kInf);
  p.best_x = UnitCubePointFromJson(r.Required("best_x"), job.space.size());
  ReadFigures(r.Required("training").Object(), &p.objective, &p.metric);
  ReadFigures(r.Required("validation").Object(), &p.validation_objective, &p.validation_metric);
  p.feasible = r.Required("feasible").Bool();
  p.evaluations = static_cast<int>(r.Required("evaluations").Integer(0, job.tuner.budget));
  p.lowest_metric = r.Required("lowest_metric").Number(NumberRange::NonNegative());
  const JsonNode archive = r.Required("archive");
  for (std::size_t i = 0; i < archive.ArraySize(); ++i) {
    JsonObjectReader c = archive.Element(i).Object();
    FrontCandidate candidate;
    candidate.x = UnitCubePointFromJson(c.Required("x"), job.space.size());
    candidate.objective = c.Required("objective").Number(NumberRange::NonNegative());
    candidate.metric = c.Required("metric").Number(NumberRange::NonNegative());
    c.Finish();
    p.archive.push_back(std::move(candidate));
  }
  p.dominated = r.Required("dominated").Bool();
  p.knee = r.Required("knee").Bool();
  r.Finish();
  return p;
}

}  // namespace

nlohmann::json ParetoOptionsToJson(const ParetoOptions& o) {
  nlohmann::json j = {{"metric", ConstraintMetricName(o.metric)}, {"points", o.points}};
  // A chain's job file stays as before --pareto-start (whose checkpoints still resume).
  if (o.start != ParetoStart::kChain) j["start"] = ParetoStartName(o.start);
  return j;
}

ParetoOptions ParetoOptionsFromJson(const nlohmann::json& j, const std::string& source) {
  JsonObjectReader r(JsonNode(j, "$.pareto", source));
  ParetoOptions o;
  const JsonNode metric = r.Required("metric", "total_variation, rms_torque or peak_after_start");
  if (std::string e = ParseParetoMetric(metric.String(), &o.metric); !e.empty())
    throw InputError(JobFileMessage(e, source));
  o.points = static_cast<int>(r.Required("points").Integer(std::numeric_limits<int>::min(),
                                                           std::numeric_limits<int>::max()));
  if (const std::optional<JsonNode> start = r.Get("start")) {  // absent: a chain
    if (std::string e = ParseParetoStart(start->String(), &o.start); !e.empty())
      start->Fail("allowed: chain, first");
  }
  r.Finish();
  return o;
}

nlohmann::json ParetoCheckpointToJson(const nlohmann::json& job_json,
                                      const std::vector<ParetoPoint>& finished) {
  nlohmann::json points = nlohmann::json::array();
  for (const ParetoPoint& p : finished) points.push_back(PointToJson(p));
  return {{"schema", kParetoCheckpointSchema}, {"job", job_json}, {"finished", points}};
}

std::vector<ParetoPoint> LoadParetoCheckpointFile(const std::string& path,
                                                  const nlohmann::json& job_json,
                                                  const TuneJob& job,
                                                  const ParetoOptions& options) {
  const nlohmann::json ck = ParseJsonStrict(ReadTextFile(path, "Pareto checkpoint"), path);
  JsonObjectReader root(JsonNode(ck, "$", path));
  const JsonNode schema = root.Required("schema");
  if (schema.String() != kParetoCheckpointSchema)
    schema.Fail(std::string("must be \"") + kParetoCheckpointSchema + "\"");
  if (root.Required("job").value() != job_json)
    throw InputError(path + ": the checkpoint belongs to another job");
  const JsonNode finished = root.Required("finished", "the points done");
  const std::size_t n = finished.ArraySize(0, static_cast<std::size_t>(options.points));
  std::vector<ParetoPoint> points;
  for (std::size_t k = 0; k < n; ++k) {
    const int before = points.empty() ? -1 : points.back().index;
    points.push_back(PointFromJson(finished.Element(k), before, job, options));
  }
  root.Finish();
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
