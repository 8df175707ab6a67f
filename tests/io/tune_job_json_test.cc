// The files of a resumable tune job: job.json reads back into the same job (the same JSON, so a
// checkpoint recognizes its job after a resume, and the same scenario and space), a checkpoint
// gives back its history and is refused for another job, and history.csv lists the gains as
// values with the best objective so far.
#include "src/io/tune_job_json.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "src/io/run_result_json.h"
#include "src/io/scenario_json.h"
#include "src/io/search_space_json.h"
#include "src/io/tune_outputs.h"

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
  // Damaged files are refused naming the file.
  nlohmann::json bad = j;
  bad.erase("budget");
  try {
    TuneJobFromJson(bad, "job.json");
    FAIL() << "expected a refusal";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("job.json: not a valid tune job file", 0), 0u);
  }
  bad = j;
  bad["schema"] = "adrc.tune-job/0";
  EXPECT_THROW(TuneJobFromJson(bad, "job.json"), InputError);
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

TEST(TuneJobJson, CheckpointGivesBackItsHistoryForItsJobOnly) {
  const fs::path dir = fs::temp_directory_path() / ("adrc-tune-json-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const nlohmann::json job_json = TuneJobToJson(Job());
  std::vector<TuningRecord> history(2);
  history[0].stage = "start";
  history[0].x = {0.1, 1.0 / 3.0};
  history[0].objective = 0.25;
  history[1].stage = "global";
  history[1].x = {0.7, 0.2};
  history[1].objective = 0.125;
  history[1].diverged = 3;
  const fs::path path = dir / "checkpoint.json";
  std::ofstream(path) << DumpJson(TuneCheckpointToJson(job_json, history));
  const std::vector<TuningRecord> back =
      LoadTuneCheckpointFile(path.string(), job_json, "job.json");
  ASSERT_EQ(back.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back[i].stage, history[i].stage);
    EXPECT_EQ(back[i].x, history[i].x);  // bitwise
    EXPECT_EQ(back[i].objective, history[i].objective);
    EXPECT_EQ(back[i].diverged, history[i].diverged);
  }
  nlohmann::json other = job_json;
  other["budget"] = 124;
  try {
    LoadTuneCheckpointFile(path.string(), other, "job.json");
    FAIL() << "expected a refusal";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              path.string() + ": the checkpoint belongs to another job than job.json");
  }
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
