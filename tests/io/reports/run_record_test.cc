// One definition of a run's record (src/batch/run_record.h): SameRecord (a robustness study's
// worst-run replay check) and RunRecordJson (runs.json's record, whose equality is the check of
// `adrc simulate --replay`, CheckReplay) must agree on which fields make a run the same run.
// Every field of a RunResult is changed alone; both must see the change, or both miss it.
#include "src/batch/run_record.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "src/io/reports/robustness_runs_json.h"

namespace adrc {
namespace {

// Every field a value of its own.
RunResult Distinct(RunStatus status) {
  RunResult r;
  r.status = status;
  r.divergence =
      status == RunStatus::kDiverged ? DivergenceReason::kErrorBound : DivergenceReason::kNone;
  r.failure = status == RunStatus::kFailed ? FailureReason::kSaturation : FailureReason::kNone;
  r.seed = 17;
  r.steps = 1234;
  double x = 0.5;
  const auto next = [&x] { return x += 0.25; };
  auto fill = [&next](ChannelMetrics* c) {
    c->itae = next();
    c->iae = next();
    c->ise = next();
    c->rms = next();
    c->max_abs = next();
  };
  RunMetrics& m = r.metrics;
  for (ChannelMetrics& c : m.channel) fill(&c);
  fill(&m.sum);
  fill(&m.window);
  m.control_effort = next();
  m.peak_torque = next();
  m.jacobian_sigma_min = next();
  m.duration = next();
  m.window_start = next();
  for (ActuatorMetrics& a : m.deployment.actuator) {
    a.saturation_fraction = next();
    a.peak_demanded = next();
    a.peak_applied = next();
    a.peak_applied_after_start = next();
    a.rms_applied = next();
    a.total_variation = next();
  }
  m.deployment.longest_saturation = next();
  m.deployment.heading_excursion = next();
  m.deployment.peak_heading_rate = next();
  for (int i = 0; i < 5; ++i) r.final_state.q[i] = next();
  for (int i = 0; i < 4; ++i) r.final_state.v[i] = next();
  return r;
}

using Change = std::pair<std::string, std::function<void(RunResult*)>>;

// One change per field of RunResult (and of the structs in it), recorded or not.
std::vector<Change> EveryFieldChanged() {
  std::vector<Change> c;
  auto add = [&c](std::string name, std::function<void(RunResult*)> f) {
    c.emplace_back(std::move(name), std::move(f));
  };
  add("status completed", [](RunResult* r) { r->status = RunStatus::kCompleted; });
  add("status diverged", [](RunResult* r) { r->status = RunStatus::kDiverged; });
  add("status failed", [](RunResult* r) { r->status = RunStatus::kFailed; });
  add("divergence", [](RunResult* r) { r->divergence = DivergenceReason::kNonFiniteState; });
  add("failure", [](RunResult* r) { r->failure = FailureReason::kHeading; });
  add("seed", [](RunResult* r) { ++r->seed; });
  add("steps", [](RunResult* r) { ++r->steps; });
  const std::vector<std::pair<std::string, double ChannelMetrics::*>> channel_fields = {
      {"itae", &ChannelMetrics::itae},
      {"iae", &ChannelMetrics::iae},
      {"ise", &ChannelMetrics::ise},
      {"rms", &ChannelMetrics::rms},
      {"max_abs", &ChannelMetrics::max_abs}};
  for (const auto& [name, field] : channel_fields) {
    for (std::size_t i = 0; i < 4; ++i) {
      add("channel " + std::to_string(i) + " " + name,
          [i, f = field](RunResult* r) { r->metrics.channel[i].*f += 1.0; });
    }
    add("sum " + name, [f = field](RunResult* r) { r->metrics.sum.*f += 1.0; });
    add("window " + name, [f = field](RunResult* r) { r->metrics.window.*f += 1.0; });
  }
  add("control_effort", [](RunResult* r) { r->metrics.control_effort += 1.0; });
  add("peak_torque", [](RunResult* r) { r->metrics.peak_torque += 1.0; });
  add("jacobian_sigma_min", [](RunResult* r) { r->metrics.jacobian_sigma_min += 1.0; });
  add("duration", [](RunResult* r) { r->metrics.duration += 1.0; });
  add("window_start", [](RunResult* r) { r->metrics.window_start += 1.0; });
  const std::vector<std::pair<std::string, double ActuatorMetrics::*>> actuator_fields = {
      {"saturation_fraction", &ActuatorMetrics::saturation_fraction},
      {"peak_demanded", &ActuatorMetrics::peak_demanded},
      {"peak_applied", &ActuatorMetrics::peak_applied},
      {"peak_applied_after_start", &ActuatorMetrics::peak_applied_after_start},
      {"rms_applied", &ActuatorMetrics::rms_applied},
      {"total_variation", &ActuatorMetrics::total_variation}};
  for (const auto& [name, field] : actuator_fields) {
    for (std::size_t i = 0; i < 4; ++i) {
      add("actuator " + std::to_string(i) + " " + name,
          [i, f = field](RunResult* r) { r->metrics.deployment.actuator[i].*f += 1.0; });
    }
  }
  add("longest_saturation", [](RunResult* r) { r->metrics.deployment.longest_saturation += 1; });
  add("heading_excursion", [](RunResult* r) { r->metrics.deployment.heading_excursion += 1; });
  add("peak_heading_rate", [](RunResult* r) { r->metrics.deployment.peak_heading_rate += 1; });
  for (int i = 0; i < 5; ++i) {
    add("final q " + std::to_string(i), [i](RunResult* r) { r->final_state.q[i] += 1.0; });
  }
  for (int i = 0; i < 4; ++i) {
    add("final v " + std::to_string(i), [i](RunResult* r) { r->final_state.v[i] += 1.0; });
  }
  return c;
}

TEST(RunRecord, SameRecordAndTheJsonRecordAgreeOnEveryField) {
  for (RunStatus status : {RunStatus::kCompleted, RunStatus::kDiverged, RunStatus::kFailed}) {
    const RunResult a = Distinct(status);
    ASSERT_TRUE(SameRecord(a, a));
    ReplayRun replay;  // `adrc simulate --replay` of a run recorded as a
    replay.record = RunRecordJson(a);
    int recorded = 0;
    for (const auto& [name, change] : EveryFieldChanged()) {
      RunResult b = a;
      change(&b);
      const bool same = SameRecord(a, b);
      EXPECT_EQ(same, CheckReplay(replay, b).matches_record)
          << RunStatusName(status) << " run, " << name << " changed";
      EXPECT_EQ(same, SameRecord(b, a)) << RunStatusName(status) << " run, " << name;
      recorded += !same;
    }
    // What is recorded: 4 × 5 channel metrics, 4 × 3 actuator metrics, heading_excursion,
    // control_effort, peak_torque, jacobian_sigma_min, duration, steps, the two other statuses
    // and the run's reason when it diverged or failed.
    const int reason = status == RunStatus::kCompleted ? 0 : 1;
    EXPECT_EQ(recorded, 20 + 12 + 5 + 1 + 2 + reason) << RunStatusName(status);
  }
}

}  // namespace
}  // namespace adrc
