// The memory estimate of a robustness study: proportional to runs and controllers beyond the
// fixed part, more for a resumed study, and the documented maximum (10^7 runs, four
// controllers) far beyond what the default study needs.
#include "src/batch/study_memory.h"

#include <gtest/gtest.h>

namespace adrc {
namespace {

StudyMemoryInput Input(long long runs, std::size_t controllers) {
  return {.runs = runs,
          .controllers = controllers,
          .parameters = 3,
          .dimensions = 3,
          .envelope_runs = 100,
          .trace_rows = 1002};
}

TEST(StudyMemory, GrowsWithTheRunsAndTheControllers) {
  const double fixed = static_cast<double>(EstimateStudyMemory(Input(0, 4)));
  const double a = static_cast<double>(EstimateStudyMemory(Input(1'000'000, 4))) - fixed;
  const double b = static_cast<double>(EstimateStudyMemory(Input(2'000'000, 4))) - fixed;
  EXPECT_NEAR(b / a, 2.0, 0.01);  // the traces (first 100 runs) are a small fixed part
  const double per_run = a / 1e6;
  EXPECT_GT(per_run, 4.0 * sizeof(RunResult));
  EXPECT_LT(per_run, 4.0 * sizeof(RunResult) + 2000.0);
  EXPECT_GT(EstimateStudyMemory(Input(1'000'000, 4)), EstimateStudyMemory(Input(1'000'000, 1)));
}

TEST(StudyMemory, AResumedStudyNeedsMore) {
  StudyMemoryInput resumed = Input(100'000, 4);
  resumed.resume = true;
  resumed.resume_file_bytes = 100'000ULL * 3800;  // runs.json: ~3.8 kB per run of 4 controllers
  EXPECT_GT(EstimateStudyMemory(resumed), EstimateStudyMemory(Input(100'000, 4)));
  EXPECT_GT(EstimateStudyMemory(resumed), 100'000ULL * 3800 * 12);
}

TEST(StudyMemory, TheDocumentedMaximumNeedsTensOfGigabytes) {
  EXPECT_GT(EstimateStudyMemory(Input(kMaxStudyRuns, 4)), 20'000'000'000ULL);
  EXPECT_LT(EstimateStudyMemory(Input(100, 4)), 200'000'000ULL);
}

}  // namespace
}  // namespace adrc
