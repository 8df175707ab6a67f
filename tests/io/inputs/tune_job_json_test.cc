// The files of a resumable tune job: job.json reads back into the same job (the same JSON, so a
// checkpoint recognizes its job after a resume, and the same scenario and space), a checkpoint
// gives back its history and is refused for another job, and history.csv lists the gains as
// values with the best objective so far.
#include "src/io/inputs/tune_job_json.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "src/io/inputs/scenario_json.h"
#include "src/io/inputs/search_space_json.h"
#include "src/io/json/json_writing.h"
#include "src/io/reports/tune_outputs.h"

namespace adrc {
namespace {

namespace fs = std::filesystem;

TuneJob Job() {
  TuneJob job;
  job.scenario = LoadScenarioFile("scenarios/paper.json");
  job.scenario.controller.kind = ControllerKind::kFuzzyAdrc;
  job.scenario_file = "scenarios/paper.json";
  job.space_file = DefaultSearchSpacePath(ControllerKind::kFuzzyAdrc);
  job.space = LoadSearchSpaceFile(job.space_file);
  job.tuner.budget = 123;
  job.objective.kind = ObjectiveKind::kCvar;
  job.objective.alpha = 0.8;
  job.objective.weight_platform = 0.25;
  job.objective.peak_torque_limit = 50.0;
  job.perturbation.parameters.push_back({"m0", PerturbationKind::kUniform, 20.0});
  job.seed = 42;
  return job;
}

TEST(TuneJobJson, JobFileReadsBackIntoTheSameJob) {
  const TuneJob job = Job();
  const nlohmann::json j = TuneJobToJson(job);
  EXPECT_EQ(j.at("validation_seed"), 42u + kValidationSeedOffset);
  const TuneJob back = TuneJobFromJson(nlohmann::json::parse(DumpJson(j)), "job.json");
  EXPECT_EQ(TuneJobToJson(back), j);
  EXPECT_EQ(ScenarioHash(back.scenario), ScenarioHash(job.scenario));
  ASSERT_EQ(back.space.size(), job.space.size());
  for (int d = 0; d < job.space.size(); ++d) {
    EXPECT_EQ(back.space.dimensions[d].Label(), job.space.dimensions[d].Label());
    EXPECT_EQ(back.space.ToValue(d, 0.3), job.space.ToValue(d, 0.3));
  }
  EXPECT_EQ(back.objective.peak_torque_limit, 50.0);
  EXPECT_EQ(back.Validate(), "");
}

// The message of TuneJobFromJson(j), or "" when it accepts j.
std::string JobRefusal(const nlohmann::json& j) {
  try {
    TuneJobFromJson(j, "job.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Every member of job.json is checked as the command line checks its option (the same rules,
// TuneJob::Validate), for presence and type, and the message names the file and the JSON path.
TEST(TuneJobJson, EveryTamperedMemberOfAJobFileIsRefusedWithItsPath) {
  const nlohmann::json j = TuneJobToJson(Job());
  ASSERT_EQ(JobRefusal(j), "");
  const struct {
    const char* key;
    nlohmann::json value;
    std::string message;
  } cases[] = {
      {"budget", -5, "job.json: $.budget = -5: must be >= 1"},
      {"budget", 0, "job.json: $.budget = 0: must be >= 1"},
      {"budget", 1.5, "job.json: $.budget = 1.5: must be an integer in [-2147483648, "},
      {"budget", 10000000000LL, "job.json: $.budget = 10000000000: must be an integer"},
      {"budget", "many", "job.json: $.budget = \"many\": must be an integer"},
      {"train_seeds", 0, "job.json: $.train_seeds = 0: must be in [1, 100000]"},
      {"validate_seeds", 0, "job.json: $.validate_seeds = 0: must be in [1, 100000]"},
      {"validate_seeds", 100001, "job.json: $.validate_seeds = 100001: must be in [1, 100000]"},
      {"seed", -1, "job.json: $.seed = -1: must be an integer in [0, 18446744073709551615]"},
      {"validation_seed", 7, "job.json: $.validation_seed = 7: must be $.seed + 1000000 = 1000042"},
      {"nlopt_seed", "1", "job.json: $.nlopt_seed = \"1\": must be an integer"},
      {"global_algorithm", "GN_NOPE", "job.json: $.global_algorithm = \"GN_NOPE\": unknown NLopt"},
      {"global_algorithm", "LN_SBPLX", "job.json: $.global_algorithm = \"LN_SBPLX\": not a global"},
      {"local_algorithm", 3, "job.json: $.local_algorithm = 3: must be a string, not a number"},
      {"global_fraction", 2, "job.json: $.global_fraction = 2"},
      {"time_limit", -1, "job.json: $.time_limit = -1"},
      {"objective", "median", "job.json: $.objective = \"median\": unknown objective"},
      {"objective", "cvar:2", "job.json: $.objective cvar:ALPHA with ALPHA = 2: must be in (0, 1)"},
      {"weights", {0, 0}, "job.json: $.weights = 0,0: both must be >= 0 and not both 0"},
      {"weights", {1}, "job.json: $.weights = [1]: must be an array of 2 numbers (got 1)"},
      {"diverged_penalty", 0, "job.json: $.diverged_penalty = 0: must be > 0"},
      {"peak_torque_limit", -3, "job.json: $.peak_torque_limit = -3: must be > 0"},
      {"constraints", {"rms<=3"}, "job.json: $.constraints[0] = \"rms<=3\": unknown metric"},
      {"perturbation", "m0=-20%", "job.json: $.perturbation"},
      {"sampling", "random", "job.json: $.sampling = \"random\": must be \"lhs\""},
      {"schema", "adrc.tune-job/0", "job.json: $.schema = \"adrc.tune-job/0\": must be"},
      {"space_file", nullptr, "job.json: $.space_file = null: must be a string, not null"},
      {"extra", 1, "job.json: $.extra = 1: unknown key"},
  };
  for (const auto& c : cases) {
    nlohmann::json bad = j;
    bad[c.key] = c.value;
    const std::string refusal = JobRefusal(bad);
    EXPECT_EQ(refusal.rfind(c.message, 0), 0u)
        << c.key << " = " << c.value.dump() << ": " << refusal;
  }
  for (const auto& [key, value] : j.items()) {
    nlohmann::json bad = j;
    bad.erase(key);
    EXPECT_EQ(JobRefusal(bad).rfind("job.json: $." + key + ": missing required key", 0), 0u)
        << key << ": " << JobRefusal(bad);
  }
  // The embedded scenario and space are read as their files, at their path in job.json.
  nlohmann::json bad = j;
  bad["scenario"]["plant"]["m0"] = -3;
  EXPECT_EQ(JobRefusal(bad).rfind("job.json: $.scenario: $.plant.m0 = -3: must be > 0", 0), 0u)
      << JobRefusal(bad);
  // The start gains outside the space: the rule of a new job, at the space's path in job.json.
  bad = j;
  bad["space"]["dimensions"][0]["lower"] = 2000;
  bad["space"]["dimensions"][0]["upper"] = 3000;
  EXPECT_EQ(JobRefusal(bad).rfind("job.json: $.space.dimensions[0] (", 0), 0u) << JobRefusal(bad);
  EXPECT_NE(JobRefusal(bad).find("is outside the bounds [2000, 3000]"), std::string::npos);
}

TEST(TuneJobJson, AJobFromAnIdentificationHoldsItsDistributionAndReadsBack) {
  TuneJob job = Job();
  job.perturbation.parameters.clear();
  job.perturbation.hardware.latencies = {0.0, 0.001};
  auto d = std::make_shared<IdentifiedPlantDistribution>();
  d->identified = {{"m0", 24.1}, {"J0", 0.93}};
  d->covariance.resize(2, 2);
  d->covariance << 0.09, -0.001, -0.001, 0.0004;
  d->fallback = {{"m1", 8.0}};
  d->coupling = Eigen::MatrixXd::Constant(2, 1, 0.0);
  d->coupling(0, 0) = 1.0;
  d->source = "identify/identified.json";
  d->source_fnv1a64 = "0123456789abcdef";
  job.perturbation.identified = d;
  const nlohmann::json j = TuneJobToJson(job);
  EXPECT_EQ(j.at("perturbation"), "latency=0/0.001");
  EXPECT_EQ(j.at("perturb_from").at("source"), "identify/identified.json");
  EXPECT_EQ(j.at("perturb_from").at("source_fnv1a64"), "0123456789abcdef");
  const TuneJob back = TuneJobFromJson(nlohmann::json::parse(DumpJson(j)), "job.json");
  EXPECT_EQ(TuneJobToJson(back), j);
  ASSERT_TRUE(back.perturbation.identified);
  EXPECT_EQ(back.perturbation.identified->covariance, d->covariance);
  EXPECT_EQ(back.Validate(), "");
  // A job written before --perturb-from (no "perturb_from") still loads, without it.
  nlohmann::json old = TuneJobToJson(Job());
  ASSERT_FALSE(old.contains("perturb_from"));
  EXPECT_FALSE(TuneJobFromJson(old, "job.json").perturbation.identified);
  // Plant items next to the distribution are refused.
  nlohmann::json both = j;
  both["perturbation"] = "m0=20%";
  try {
    TuneJobFromJson(both, "job.json");
    FAIL() << "expected a refusal";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("job.json: $.perturbation: parameters[0].name = \"m0\": "
                                         "the plant parameters come from the identification"),
              std::string::npos)
        << e.what();
  }
  // A damaged distribution is refused with its path in job.json.
  nlohmann::json bad = j;
  bad["perturb_from"]["covariance"]["matrix"][0][0] = -1.0;
  try {
    TuneJobFromJson(bad, "job.json");
    FAIL() << "expected a refusal";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "job.json: $.perturb_from.covariance.matrix[0][0] = -1: must be >= 0"),
              std::string::npos)
        << e.what();
  }
}

// A valid history of Job(): a start and a global evaluation.
std::vector<TuningRecord> History(const TuneJob& job) {
  std::vector<TuningRecord> history(2);
  history[0].stage = "start";
  history[0].x.assign(job.space.size(), 1.0 / 3.0);
  history[0].objective = 0.25;
  history[1].stage = "global";
  history[1].x.assign(job.space.size(), 0.7);
  history[1].objective = 0.125;
  history[1].diverged = 3;
  return history;
}

TEST(TuneJobJson, CheckpointGivesBackItsHistoryForItsJobOnly) {
  const fs::path dir = fs::temp_directory_path() / ("adrc-tune-json-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const TuneJob job = Job();
  const std::vector<TuningRecord> history = History(job);
  const fs::path path = dir / "checkpoint.json";
  std::ofstream(path) << DumpJson(TuneCheckpointToJson(TuneJobToJson(job), history));
  const std::vector<TuningRecord> back = LoadTuneCheckpointFile(path.string(), job, "job.json");
  ASSERT_EQ(back.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back[i].stage, history[i].stage);
    EXPECT_EQ(back[i].x, history[i].x);  // bitwise
    EXPECT_EQ(back[i].objective, history[i].objective);
    EXPECT_EQ(back[i].diverged, history[i].diverged);
  }
  TuneJob other = job;
  other.tuner.budget = 124;
  try {
    LoadTuneCheckpointFile(path.string(), other, "job.json");
    FAIL() << "expected a refusal";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              path.string() + ": the checkpoint belongs to another job than job.json");
  }
  fs::remove_all(dir);
}

// Every member of a checkpoint is checked for presence, type, range and against its job.
TEST(TuneJobJson, EveryTamperedMemberOfACheckpointIsRefusedWithItsPath) {
  const fs::path dir = fs::temp_directory_path() / ("adrc-tune-ck-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path path = dir / "checkpoint.json";
  TuneJob job = Job();
  job.tuner.budget = 3;
  const nlohmann::json ck = TuneCheckpointToJson(TuneJobToJson(job), History(job));
  const auto refusal = [&](const nlohmann::json& bad) -> std::string {
    std::ofstream(path) << bad.dump();
    try {
      LoadTuneCheckpointFile(path.string(), job, "job.json");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  ASSERT_EQ(refusal(ck), "");
  const std::string n = std::to_string(job.space.size());
  const struct {
    const char* pointer;
    nlohmann::json value;  // null: erase the member
    std::string message;
  } cases[] = {
      {"/history/1/stage", nullptr, "$.history[1].stage: missing required key"},
      {"/history/1/stage", "middle", "$.history[1].stage = \"middle\": must be \"start\", "},
      {"/history/0/x", {0.5}, "$.history[0].x = [0.5]: must be an array of " + n + " elements"},
      {"/history/0/x/2", 1.5, "$.history[0].x[2] = 1.5: must be in [0, 1]"},
      {"/history/0/x/2", "0", "$.history[0].x[2] = \"0\": must be a number, not a string"},
      {"/history/0/objective", -1, "$.history[0].objective = -1: must be >= 0"},
      {"/history/0/objective", nullptr, "$.history[0].objective: missing required key"},
      {"/history/1/diverged", 9, "$.history[1].diverged = 9: must be an integer in [0, 8]"},
      {"/history/1/wall_time", -2, "$.history[1].wall_time = -2: must be >= 0"},
      {"/history/1/constraints", {1.0}, "$.history[1].constraints = [1.0]: unknown key"},
      {"/history/1/index", 1, "$.history[1].index = 1: unknown key"},
      {"/history", {1, 2}, "$.history[0] = 1: must be an object, not a number"},
      {"/history", "none", "$.history = \"none\": must be an array"},
      {"/history", nullptr, "$.history: missing required key"},
      {"/schema", "adrc.tune-checkpoint/2", "$.schema = \"adrc.tune-checkpoint/2\": must be"},
      {"/extra", true, "$.extra = true: unknown key"},
  };
  for (const auto& c : cases) {
    nlohmann::json bad = ck;
    const nlohmann::json::json_pointer at(c.pointer);
    if (c.value.is_null()) {
      bad[at.parent_pointer()].erase(at.back());
    } else {
      bad[at] = c.value;
    }
    EXPECT_EQ(refusal(bad).rfind(path.string() + ": " + c.message, 0), 0u)
        << c.pointer << ": " << refusal(bad);
  }
  // More evaluations than the budget.
  nlohmann::json bad = ck;
  for (int i = 0; i < 2; ++i) bad["history"].push_back(ck["history"][1]);
  EXPECT_TRUE(refusal(bad).find("$.history = [") != std::string::npos &&
              refusal(bad).find("4 evaluations, more than the job's budget ($.budget = 3 in "
                                "job.json)") != std::string::npos)
      << refusal(bad);
  // With constraints, each record holds one statistic per constraint.
  job.objective.constraints.resize(1);
  job.objective.constraints[0].metric = ConstraintMetric::kTotalVariation;
  job.objective.constraints[0].limit = 10;
  job.tuner.global_algorithm = "GN_ISRES";
  std::vector<TuningRecord> constrained = History(job);
  for (TuningRecord& r : constrained) r.constraints = {4.0};
  nlohmann::json with = TuneCheckpointToJson(TuneJobToJson(job), constrained);
  ASSERT_EQ(refusal(with), "");
  with["history"][0]["constraints"] = {4.0, 5.0};
  EXPECT_EQ(
      refusal(with).rfind(path.string() + ": $.history[0].constraints = [4.0,5.0]: must be an "
                                          "array of 1 elements (got 2)",
                          0),
      0u)
      << refusal(with);
  with["history"][0].erase("constraints");
  EXPECT_EQ(
      refusal(with).rfind(path.string() + ": $.history[0].constraints: missing required key", 0),
      0u)
      << refusal(with);
  fs::remove_all(dir);
}

TEST(TuneJobJson, HistoryCsvListsGainValuesAndTheBestSoFar) {
  SearchSpace space;
  space.controller = ControllerKind::kLadrc;
  SearchDimension d;
  d.parameter = "ladrc.omega_o";
  d.lower = 10.0;
  d.upper = 1000.0;
  d.log_scale = true;
  space.dimensions = {d};
  std::vector<TuningRecord> history(3);
  const double objectives[] = {2.0, 3.0, 1.5};
  const double x[] = {0.0, 0.5, 1.0};
  for (int i = 0; i < 3; ++i) {
    history[i].stage = i == 0 ? "start" : "global";
    history[i].x = {x[i]};
    history[i].objective = objectives[i];
  }
  EXPECT_EQ(TuneHistoryCsv(space, history),
            "evaluation,stage,objective,best_so_far,diverged_runs,wall_time,ladrc.omega_o\n"
            "0,start,2,2,0,0,10\n"
            "1,global,3,2,0,0,100\n"
            "2,global,1.5,1.5,0,0,1000\n");
}

}  // namespace
}  // namespace adrc
