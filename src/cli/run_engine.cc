#include "src/cli/run_engine.h"

namespace adrc::cli {

namespace {
const RunEvaluator* g_evaluator = nullptr;
}  // namespace

void SetProcessRunEvaluator(const RunEvaluator* evaluator) { g_evaluator = evaluator; }

const RunEvaluator* ProcessRunEvaluator() { return g_evaluator; }

}  // namespace adrc::cli
