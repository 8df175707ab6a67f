#pragma once
// Shared by the constrained-tune and Pareto tests: a small ladrc tune job on the paper's robot
// with realistic hardware (torque limits 20, 20, 15, 10 N·m, 2 ms drive lag, a computation
// delay, sensor noise, encoders, 1 ms latency) and a nominal model off by 9 % (m0) and 6 % (m1),
// for `duration` seconds, m0 and m2 perturbed by ±20 %.

#include <fstream>
#include <nlohmann/json.hpp>

#include "optim/tuner/tune_job.h"
#include "src/io/inputs/scenario_json.h"
#include "src/io/inputs/search_space_json.h"

namespace adrc::tune_test {

inline TuneJob RobotLikeLadrcJob(double duration, int budget, int train_seeds, int validate_seeds) {
  std::ifstream in("scenarios/paper.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j["plant"]["actuators"] = {
      {"torque_limit", {20, 20, 15, 10}}, {"lag", 0.002}, {"computation_delay", true}};
  j["plant"]["sensors"] = {{"q", {{"noise", {0.001, 0.001, 0.001, 0.0005, 0.0005}}}},
                           {"v", {{"noise", 0.01}}},
                           {"encoder_counts", {4096, 4096, 16384, 16384}},
                           {"latency", 0.001}};
  j["nominal_model"] = {{"m0", 24}, {"m1", 7.5}};
  j["simulation"]["duration"] = duration;
  TuneJob job;
  job.scenario = ScenarioFromJson(j, "");
  job.scenario.controller.kind = ControllerKind::kLadrc;
  job.space = LoadSearchSpaceFile(DefaultSearchSpacePath(ControllerKind::kLadrc));
  job.tuner.global_algorithm = "GN_ORIG_DIRECT_L";
  job.tuner.local_algorithm = "LN_COBYLA";
  job.tuner.budget = budget;
  job.perturbation.parameters.push_back({"m0", PerturbationKind::kUniform, 20.0});
  job.perturbation.parameters.push_back({"m2", PerturbationKind::kUniform, 20.0});
  job.train_seeds = train_seeds;
  job.validate_seeds = validate_seeds;
  return job;
}

}  // namespace adrc::tune_test
