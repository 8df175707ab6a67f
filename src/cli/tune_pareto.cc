#include "src/cli/tune_pareto.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "src/cli/interrupt.h"
#include "src/cli/run_engine.h"
#include "src/common/atomic_file.h"
#include "src/common/input_error.h"
#include "src/common/output_marker.h"
#include "src/io/inputs/tune_job_json.h"
#include "src/io/json/json_reader.h"
#include "src/io/json/json_writing.h"
#include "src/io/reports/pareto_outputs.h"
#include "src/io/reports/tune_outputs.h"
#include "src/plot/tune_figures.h"

namespace adrc::cli {

std::optional<ParetoOptions> ParetoOptionsFor(const TuneOptions& o,
                                              const std::filesystem::path& out, int budget) {
  if (o.resume) {
    const std::string path = (out / "job.json").string();
    const nlohmann::json j = ParseJsonStrict(ReadTextFile(path, "tune job file"), path);
    if (!j.contains("pareto")) return std::nullopt;
    const ParetoOptions p = ParetoOptionsFromJson(j.at("pareto"), path);
    if (std::string e = ValidateParetoOptions(p, budget); !e.empty())
      throw InputError(JobFileMessage(e, path));  // the rules of a new sweep
    return p;
  }
  if (!o.pareto) {
    if (o.points) throw InputError("--points needs --pareto METRIC (the front's second axis)");
    if (o.pareto_start) throw InputError("--pareto-start needs --pareto METRIC");
    return std::nullopt;
  }
  ParetoOptions p;
  if (std::string e = ParseParetoMetric(*o.pareto, &p.metric); !e.empty()) throw InputError(e);
  if (o.points) p.points = *o.points;
  if (o.pareto_start) {
    if (std::string e = ParseParetoStart(*o.pareto_start, &p.start); !e.empty())
      throw InputError(e);
  }
  if (std::string e = ValidateParetoOptions(p, budget); !e.empty()) throw InputError(e);
  return p;
}

namespace {

std::string Metric(const ParetoOptions& p) {
  return std::string(ConstraintMetricName(p.metric)) + " [" +
         std::string(ConstraintMetricUnit(p.metric)) + "]";
}

std::string Epsilon(double e) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", e);
  return std::isfinite(e) ? buf : "none";
}

void PrintPoint(const ParetoPoint& p, const ParetoOptions& o) {
  std::fprintf(stderr,
               "pareto: point %d/%d, bound %s: objective %.6g, %s %.6g (held out: %.6g, %.6g)%s\n",
               p.index + 1, o.points, Epsilon(p.epsilon).c_str(), p.objective,
               std::string(ConstraintMetricName(o.metric)).c_str(), p.metric,
               p.validation_objective, p.validation_metric, p.feasible ? "" : " INFEASIBLE");
}

void PrintFront(const ParetoResult& r, const ParetoOptions& o, const std::filesystem::path& out) {
  std::printf("Pareto front: training objective against %s, %zu points%s\n", Metric(o).c_str(),
              r.points.size(), r.interrupted ? " (interrupted)" : "");
  std::printf(
      "  point   epsilon        objective      metric         held-out obj.  "
      "held-out metric\n");
  for (const ParetoPoint& p : r.points) {
    std::printf("  %-6d  %-13s  %-13.6g  %-13.6g  %-13.6g  %-13.6g %s%s%s\n", p.index,
                Epsilon(p.epsilon).c_str(), p.objective, p.metric, p.validation_objective,
                p.validation_metric, p.dominated ? "dominated" : "", p.knee ? "knee" : "",
                p.feasible ? "" : " infeasible");
  }
  if (r.interrupted)
    std::printf("  interrupted: continue with: adrc tune --resume %s\n", out.c_str());
  std::printf("wrote %s, %s, %s/K/gains.json\n", (out / "pareto.csv").c_str(),
              (out / "pareto.json").c_str(), (out / "points").c_str());
}

void DrawFront(const std::filesystem::path& out, const TuneJob& job, const ParetoOptions& o) {
  try {
    DrawParetoFront((out / "pareto.csv").string(), (out / "figures" / "pareto").string(),
                    "Pareto front: " + std::string(ControllerName(job.space.controller)) + " on " +
                        job.scenario.name,
                    Metric(o) + ", max over the training runs", TuneObjectiveLabel(job));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "warning: Pareto figure not drawn: %s\n", e.what());
  }
}

}  // namespace

int RunParetoTune(const TuneOptions& o, const TuneJob& job, const ParetoOptions& pareto,
                  const std::filesystem::path& out) {
  nlohmann::json job_json = TuneJobToJson(job);
  job_json["pareto"] = ParetoOptionsToJson(pareto);
  const std::string ck_path = (out / "pareto-checkpoint.json").string();
  ParetoRunOptions run;
  run.threads = o.threads;
  run.evaluator = ProcessRunEvaluator();
  run.checkpoint_every = o.checkpoint_every;
  if (o.resume && std::filesystem::exists(ck_path)) {
    run.finished = LoadParetoCheckpointFile(ck_path, job_json, job, pareto);
    for (const int k : PointsUnderWay(pareto, run.finished)) {
      const std::filesystem::path point_ck = out / ParetoPointDir(k) / "checkpoint.json";
      if (!std::filesystem::exists(point_ck)) continue;
      double epsilon = 0.0;
      const TuneJob point = ParetoPointJobAt(job, pareto, run.finished, k, &epsilon);
      run.replay[k] = LoadTuneCheckpointFile(point_ck.string(), point, ck_path);
    }
  }
  MarkOutputIncomplete(out, "adrc tune");
  if (!o.resume) WriteFileAtomically(out / "job.json", DumpJson(job_json));
  WriteFileAtomically(ck_path, DumpJson(ParetoCheckpointToJson(job_json, run.finished)));
  std::fprintf(stderr, "pareto: %d points of %s against the objective, budget %d%s\n",
               pareto.points, Metric(pareto).c_str(), job.tuner.budget,
               pareto.start == ParetoStart::kFirstPoint ? ", points 2 on at once" : "");
  if (o.resume) {
    std::size_t replayed = 0;
    for (const auto& [k, h] : run.replay) replayed += h.size();
    std::fprintf(stderr, "pareto: resuming after %zu finished points, replaying %zu evaluations\n",
                 run.finished.size(), replayed);
  }
  run.stop = InstallInterruptHandler();
  // Point jobs are rebuilt by index for their checkpoint's fingerprint.
  run.checkpoint = [&](const TuneJob& point, int k, const std::vector<TuningRecord>& h) {
    WriteFileAtomically(out / ParetoPointDir(k) / "checkpoint.json",
                        DumpJson(TuneCheckpointToJson(TuneJobToJson(point), h)));
  };
  // A line every 10 s within a point.
  const auto t0 = std::chrono::steady_clock::now();
  double last = 0.0;
  run.progress = [&](int k, const std::vector<TuningRecord>& h) {
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (t - last < 10.0) return;
    last = t;
    std::fprintf(stderr, "pareto: point %d/%d, evaluation %zu (%.0f s)\n", k + 1, pareto.points,
                 h.size(), t);
  };
  std::vector<ParetoPoint> done = run.finished;
  run.point_done = [&](const ParetoPoint& p, const TuneJob& point_job, const TuneJobResult& r) {
    WriteTuneOutputs(out / ParetoPointDir(p.index), point_job, r);
    done.insert(std::upper_bound(
                    done.begin(), done.end(), p,
                    [](const ParetoPoint& a, const ParetoPoint& b) { return a.index < b.index; }),
                p);
    WriteFileAtomically(ck_path, DumpJson(ParetoCheckpointToJson(job_json, done)));
    PrintPoint(p, pareto);
  };
  const ParetoResult result = RunParetoSweep(job, pareto, run);
  WriteParetoOutputs(out, pareto, job, result);
  DrawFront(out, job, pareto);
  MarkOutputComplete(out);
  PrintFront(result, pareto, out);
  return result.interrupted ? InterruptExitCode() : 0;
}

}  // namespace adrc::cli
