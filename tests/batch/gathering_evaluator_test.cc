// The gathering evaluator: three searches on threads of their own, each evaluating its own
// sequence of candidates, get the bytes a direct BatchRunner call gives for each request alone;
// requests on the same runs share one batch of the inner evaluator (fewer calls than
// requests), requests on other runs (a validation set) run in a batch of their own, a search
// that leaves early does not hold the others back, and an error of the inner evaluator reaches
// every client of that batch without hanging the rest.
#include "src/batch/gathering_evaluator.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>

#include "src/batch/batch_runner.h"
#include "src/io/inputs/scenario_json.h"
#include "src/io/reports/run_result_json.h"
#include "tests/batch/counting_evaluator.h"

namespace adrc {
namespace {

Scenario ShortScenario() {
  Scenario s = LoadScenarioFile("scenarios/paper.json");
  s.simulation.duration = 1.0;
  return s;
}

std::vector<PerturbationSample> Runs(const Scenario& base, int n, std::uint64_t seed) {
  PerturbationSpec spec;
  spec.parameters.push_back({"m0", PerturbationKind::kUniform, 20.0});
  return SamplePerturbations(spec, base.plant, base.hardware, n, seed, SamplingMethod::kLhs);
}

// Candidate j of search k: the scenario's gains with the feedback gains scaled.
ControllerConfig Candidate(const Scenario& base, int k, int j) {
  ControllerConfig c = base.controller;
  for (NonlinearFeedbackGains& f : c.adrc.feedback) f.b1 *= 1.0 + 0.05 * k + 0.01 * j;
  return c;
}

std::string Bytes(const std::vector<RunResult>& rows) {
  std::string out;
  for (const RunResult& r : rows) out += RunResultToJson(r).dump();
  return out;
}

TEST(GatheringEvaluator, EachSearchGetsTheBytesOfItsRequestsAloneInSharedBatches) {
  const Scenario base = ShortScenario();
  const std::vector<PerturbationSample> train = Runs(base, 3, 1), held_out = Runs(base, 2, 1001);
  const BatchRunner runner(2);
  const CountingEvaluator counting(runner);
  // Search k evaluates 4 − k candidates on the training runs, then its last one held out.
  constexpr int kSearches = 3;
  std::vector<std::vector<std::string>> got(kSearches);
  GatheringEvaluator gather(counting, kSearches);
  std::vector<std::thread> threads;
  for (int k = 0; k < kSearches; ++k) {
    threads.emplace_back([&, k] {
      GatheringEvaluator::Membership member(gather, k);
      for (int j = 0; j < 4 - k; ++j)
        got[k].push_back(Bytes(gather.Client(k).Run(base, Candidate(base, k, j), train)));
      got[k].push_back(Bytes(gather.Client(k).Run(base, Candidate(base, k, 9), held_out)));
    });
  }
  gather.Serve();
  for (std::thread& t : threads) t.join();

  for (int k = 0; k < kSearches; ++k) {
    ASSERT_EQ(got[k].size(), static_cast<std::size_t>(5 - k));
    for (int j = 0; j < 4 - k; ++j)
      EXPECT_EQ(got[k][j], Bytes(runner.Run(base, Candidate(base, k, j), train))) << k << "," << j;
    EXPECT_EQ(got[k].back(), Bytes(runner.Run(base, Candidate(base, k, 9), held_out))) << k;
  }
  // 12 requests; rounds: {3 train}, {3 train}, {train 0, train 1, held-out 2}, {train 0,
  // held-out 1}, {held-out 0}: 7 inner batches at most (the order of arrival may merge more).
  EXPECT_EQ(gather.candidates(), 12);
  EXPECT_LE(counting.calls.load(), 7);
  EXPECT_EQ(gather.batches(), counting.calls.load());
}

TEST(GatheringEvaluator, AnInnerErrorReachesItsClientsAndNoOneHangs) {
  const Scenario base = ShortScenario();
  const std::vector<PerturbationSample> train = Runs(base, 2, 1);
  const BatchRunner runner(1);
  CountingEvaluator counting(runner);
  counting.fail = true;
  GatheringEvaluator gather(counting, 2);
  std::atomic<int> errors{0};
  std::vector<std::thread> threads;
  for (int k = 0; k < 2; ++k) {
    threads.emplace_back([&, k] {
      GatheringEvaluator::Membership member(gather, k);
      try {
        gather.Client(k).Run(base, Candidate(base, k, 0), train);
      } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "inner evaluator failed");
        ++errors;
      }
    });
  }
  gather.Serve();
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(errors.load(), 2);
  EXPECT_EQ(counting.calls.load(), 1);  // both in one batch

  GatheringEvaluator none(counting, 0);
  none.Serve();  // returns at once
}

}  // namespace
}  // namespace adrc
