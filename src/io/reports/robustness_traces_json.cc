#include "src/io/reports/robustness_traces_json.h"

#include <algorithm>
#include <exception>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "src/io/json/json_reader.h"
#include "src/io/reports/robustness_runs_json.h"

namespace adrc {

namespace {

using nlohmann::json;

std::vector<double> Numbers(const json& a) {
  std::vector<double> v;
  v.reserve(a.size());
  for (const json& x : a) v.push_back(x.get<double>());  // null (non-finite): throws
  return v;
}

// One trace line into study->envelope_traces.
void ReadTrace(const json& t, RobustnessStudy* study) {
  const std::string name = t.at("controller").get<std::string>();
  const auto it = std::find_if(study->controllers.begin(), study->controllers.end(),
                               [&](const RobustnessController& c) { return c.name == name; });
  if (it == study->controllers.end()) throw std::invalid_argument("unknown controller " + name);
  const std::size_t c = static_cast<std::size_t>(it - study->controllers.begin());
  const std::size_t index = t.at("index").get<std::size_t>();
  if (index >= study->samples.size()) throw std::invalid_argument("index out of range");
  std::vector<double> time = Numbers(t.at("time")), ee = Numbers(t.at("end_effector")),
                      platform = Numbers(t.at("platform"));
  if (time.empty() || ee.size() != time.size() || platform.size() != time.size()) {
    throw std::invalid_argument("time, end_effector and platform differ in length");
  }
  std::vector<ErrorNormTrace>& per = study->envelope_traces[c];
  const int every = study->trace_shape.every;
  if (per.size() <= index) per.resize(index + 1, ErrorNormTrace(every));
  per[index] = ErrorNormTrace(every, std::move(time), std::move(ee), std::move(platform));
}

}  // namespace

void WriteRobustnessTracesJson(std::ostream& out, const RobustnessStudy& study) {
  out << "{\n  \"schema\": " << json(kRobustnessTracesSchema).dump()
      << ",\n  \"job\": " << RobustnessJobJson(study).dump()
      << ",\n  \"every\": " << study.trace_shape.every << ",\n  \"traces\": [";
  bool first = true;
  for (std::size_t c = 0; c < study.envelope_traces.size(); ++c) {
    const std::vector<ErrorNormTrace>& per = study.envelope_traces[c];
    for (std::size_t i = 0; i < per.size(); ++i) {
      if (study.results[c][i].status != RunStatus::kCompleted || per[i].time().empty()) continue;
      const json t = {{"controller", study.controllers[c].name},
                      {"index", i},
                      {"time", per[i].time()},
                      {"end_effector", per[i].end_effector()},
                      {"platform", per[i].platform()}};
      out << (first ? "\n    " : ",\n    ") << t.dump();
      first = false;
    }
  }
  out << (first ? "]\n}\n" : "\n  ]\n}\n");
}

std::size_t LoadEnvelopeTraces(const std::string& file, RobustnessStudy* study, std::string* why) {
  std::vector<std::vector<ErrorNormTrace>> before = study->envelope_traces;
  study->envelope_traces.resize(study->controllers.size());
  try {
    const json j = ParseJsonStrict(ReadTextFile(file, "traces file"), file);
    if (!j.is_object() || j.value("schema", json()) != kRobustnessTracesSchema) {
      *why = "not a traces file of adrc robustness";
    } else if (j.value("job", json()) != RobustnessJobJson(*study)) {
      *why = "written by another job";
    } else if (j.value("every", 0) != study->trace_shape.every) {
      *why = "recorded at another decimation";
    } else {
      const json& traces = j.at("traces");
      for (const json& t : traces) ReadTrace(t, study);
      return traces.size();
    }
  } catch (const std::exception& e) {
    *why = std::string("malformed (") + e.what() + ")";
  }
  study->envelope_traces = std::move(before);
  return 0;
}

}  // namespace adrc
