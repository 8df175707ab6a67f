// The controller comparison of `adrc compare`: Validate() names the bad field; every controller
// runs the seeds S, S+1, …; the ITAE summaries are the mean and sample std of the runs, the best
// controller per channel has the lowest mean, and the results do not depend on the threads.
#include "src/batch/controller_comparison.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/io/inputs/scenario_json.h"

namespace adrc {
namespace {

TEST(ComparisonOptions, ValidateNamesTheBadField) {
  EXPECT_EQ(ComparisonOptions().Validate(), "");
  ComparisonOptions o;
  o.seeds = 0;
  EXPECT_EQ(o.Validate(), "seeds = 0: must be in [1, 100000]");
  o.seeds = 3;
  o.threads = -1;
  EXPECT_EQ(o.Validate(), "threads = -1: must be >= 1 (or 0 = all)");
}

TEST(CompareControllers, SummarizesTheSameSeedsForEveryControllerWhateverTheThreads) {
  Scenario base = LoadScenarioFile("scenarios/paper.json");
  base.simulation.duration = 1.0;
  std::vector<ControllerConfig> configs(2, base.controller);
  configs[0].kind = ControllerKind::kAdrc;
  configs[1].kind = ControllerKind::kCtcPd;
  ComparisonOptions o;
  o.seeds = 3;
  o.first_seed = 11;
  o.threads = 1;
  const ControllerComparison one = CompareControllers(base, configs, o);
  o.threads = 2;
  const ControllerComparison two = CompareControllers(base, configs, o);
  EXPECT_EQ(one.seeds, (std::vector<std::uint64_t>{11, 12, 13}));
  ASSERT_EQ(one.results.size(), 2u);
  for (std::size_t c = 0; c < 2; ++c) {
    ASSERT_EQ(one.results[c].size(), 3u);
    double sum = 0.0;
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(one.results[c][k].seed, 11 + k);
      EXPECT_EQ(one.results[c][k].metrics.sum.itae, two.results[c][k].metrics.sum.itae);
      sum += one.results[c][k].metrics.sum.itae;
    }
    EXPECT_DOUBLE_EQ(one.itae[c][4].mean, sum / 3.0);
    double ss = 0.0;
    for (const RunResult& r : one.results[c]) {
      ss += std::pow(r.metrics.sum.itae - one.itae[c][4].mean, 2);
    }
    EXPECT_DOUBLE_EQ(one.itae[c][4].std, std::sqrt(ss / 2.0));
    EXPECT_EQ(one.diverged[c], 0);
  }
  for (std::size_t ch = 0; ch < kComparisonChannels; ++ch) {
    const std::size_t other = 1 - one.best[ch];
    EXPECT_LE(one.itae[one.best[ch]][ch].mean, one.itae[other][ch].mean);
  }
  EXPECT_EQ(one.threads, 1);
}

}  // namespace
}  // namespace adrc
