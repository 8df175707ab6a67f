#include "src/batch/study_memory.h"

#include <algorithm>

namespace adrc {

namespace {

// A glibc malloc chunk holding `bytes` (none for an empty vector).
double Block(std::size_t bytes) {
  if (bytes == 0) return 0.0;
  return static_cast<double>((bytes + 8 + 15) / 16 * 16);
}

constexpr double kFixedBytes = 64e6;

}  // namespace

StudyMemoryInput StudyMemoryInputFor(const RobustnessStudyOptions& o, const Scenario& base,
                                     std::size_t controllers) {
  StudyMemoryInput in;
  in.runs = o.runs;
  in.controllers = controllers;
  in.parameters = PerturbedParameterNames(o.spec).size();
  in.hardware = o.spec.hardware.scaled.size();
  in.dimensions = PerturbationDimensions(o.spec).size();
  in.envelope_runs = o.envelope_runs;
  in.trace_rows = ErrorTraceShapeFor(base).rows;
  return in;
}

std::uint64_t EstimateStudyMemory(const StudyMemoryInput& in) {
  const double n = static_cast<double>(std::max(0LL, in.runs));
  const double c = static_cast<double>(in.controllers);
  const double sample = static_cast<double>(sizeof(PerturbationSample)) +
                        2 * Block(8 * in.parameters) + Block(8 * in.hardware);
  const double result = static_cast<double>(sizeof(RunResult));
  const double analysis = Block(8 * in.dimensions) + 24 + c * 40 + 96;
  const double traces = c * static_cast<double>(std::min(in.envelope_runs, in.runs)) *
                        static_cast<double>(in.trace_rows) * 3 * 8;
  double held = c * result;  // the results of a new study
  if (in.resume) {
    held = std::max(3 * c * result, c * result + kResumeJsonFactor *
                                                     static_cast<double>(in.resume_file_bytes) /
                                                     std::max(1.0, n));
  }
  const double partial_copy = (sample + c * result) / 8;
  return static_cast<std::uint64_t>(n * (sample + held + partial_copy + analysis) + traces +
                                    kFixedBytes);
}

}  // namespace adrc
