#pragma once
// `adrc tune SCENARIO … --pareto METRIC [--points N]` and its `--resume DIR`: the Pareto front
// of the training objective against a deployment metric (optim/tuner/pareto_sweep.h; files in
// src/io/reports/pareto_outputs.h; docs/tuning.md#pareto-fronts).

#include <filesystem>
#include <optional>

#include "optim/tuner/pareto_sweep.h"
#include "src/cli/tune_command.h"

namespace adrc::cli {

/// The sweep's options: --pareto/--points of a new job (validated against the job's budget),
/// or the "pareto" object of a resumed job's DIR/job.json; nullopt for a plain tune. Throws
/// InputError on bad values (what is allowed).
std::optional<ParetoOptions> ParetoOptionsFor(const TuneOptions& options,
                                              const std::filesystem::path& out, int budget);

/// Runs (or resumes) the sweep into `out`; returns the exit code (130 when interrupted).
int RunParetoTune(const TuneOptions& options, const TuneJob& job, const ParetoOptions& pareto,
                  const std::filesystem::path& out);

}  // namespace adrc::cli
