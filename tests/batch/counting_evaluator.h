#pragma once
// A RunEvaluator that counts the batches it passes on to another (and can be told to fail
// them): what a test of a caller's batching looks at.
#include <atomic>
#include <stdexcept>

#include "src/batch/run_evaluator.h"

namespace adrc {

class CountingEvaluator final : public RunEvaluator {
 public:
  explicit CountingEvaluator(const RunEvaluator& inner) : inner_(inner) {}
  mutable std::atomic<int> calls{0};
  bool fail = false;  ///< throw std::runtime_error("inner evaluator failed") instead

 protected:
  std::vector<std::vector<RunResult>> Evaluate(const Scenario& base,
                                               std::span<const ControllerConfig> configs,
                                               std::span<const PerturbationSample> runs,
                                               const BatchOptions& options) const override {
    ++calls;
    if (fail) throw std::runtime_error("inner evaluator failed");
    return inner_.Run(base, configs, runs, options);
  }

 private:
  const RunEvaluator& inner_;
};

}  // namespace adrc
