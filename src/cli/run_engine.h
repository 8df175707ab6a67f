#pragma once
// Which RunEvaluator (src/batch/run_evaluator.h) the commands hand their batches to. The adrc
// executable leaves it unset: every command runs its batches on a BatchRunner of --threads
// threads in this process. The MPI executable (src/distributed) sets the evaluator that spreads
// the runs over the ranks before it runs the command line on rank 0.

#include "src/batch/run_evaluator.h"

namespace adrc::cli {

/// Sets the process's evaluator (not owned; must outlive the commands); null: none.
void SetProcessRunEvaluator(const RunEvaluator* evaluator);

/// The process's evaluator, or null (the commands then use a BatchRunner of their own).
const RunEvaluator* ProcessRunEvaluator();

}  // namespace adrc::cli
