#pragma once
// The peak memory of a robustness study, estimated before the work so that a study that cannot
// fit is refused instead of growing until the system kills it (docs/robustness.md#memory).
//
// The study keeps, per run, its perturbation sample and one RunResult per controller; the batch
// fills them in place, the analysis needs a few numbers per run and controller for a moment,
// runs.json is streamed. So, with n runs and C controllers (sizes in bytes, heap blocks rounded
// as glibc's malloc does: 16-byte chunks with an 8-byte header):
//   sample    = sizeof(PerturbationSample) + 2 · block(8 P) + block(8 H)   (P parameters, H
//               scaled hardware quantities)
//   result    = sizeof(RunResult)
//   analysis  = block(8 D) + 24 + C · 40 + 96   (D sampled dimensions: their values per run,
//               the paired ITAE of 5 channels, one controller's sorting and bootstrap vectors)
//   traces    = C · min(M, n) · rows · 3 · 8    (M envelope runs, rows per trace)
//   peak      = n · (sample + C · result) · (k + 1/8) + n · analysis + traces + 64 MB
//               (program, scenario, thread stacks; 1/8: a study interrupted early is analysed
//               on a copy of its finished runs, at most an eighth of them)
// with k = 1 for a new study; a resumed one holds the finished runs read back twice more (the
// caller's copy and the study's) and, for a moment, the parsed runs.json (about
// kResumeJsonFactor bytes per byte of the file), whichever is more.

#include <cstdint>

#include "src/batch/robustness_study.h"

namespace adrc {

/// Bytes of the parsed JSON of a runs.json per byte of the file (nlohmann::json: a map node per
/// key, a 16-byte value per number; measured on runs.json files of 1 to 4 controllers).
inline constexpr double kResumeJsonFactor = 12.0;

struct StudyMemoryInput {
  long long runs = 0;
  std::size_t controllers = 1;
  std::size_t parameters = 0;           ///< P: perturbed plant parameters
  std::size_t hardware = 0;             ///< H: scaled hardware quantities
  std::size_t dimensions = 0;           ///< D: sampled dimensions (PerturbationDimensions)
  long long envelope_runs = 0;          ///< M
  std::size_t trace_rows = 0;           ///< rows of an envelope trace (ErrorTraceShape::rows)
  std::uint64_t resume_file_bytes = 0;  ///< size of the runs.json resumed from; 0: a new study
  bool resume = false;
};

/// The input of a study of `controllers` controllers on `base` with `options`.
StudyMemoryInput StudyMemoryInputFor(const RobustnessStudyOptions& options, const Scenario& base,
                                     std::size_t controllers);

/// The estimated peak [bytes] (see the header comment).
std::uint64_t EstimateStudyMemory(const StudyMemoryInput& input);

}  // namespace adrc
