#pragma once
// The deployment controller (runtime/, adrc_runtime::Controller) behind the workbench's
// Controller interface, so that the simulator, the batch runner and the tests can run the code
// that goes onto the robot in the loop (docs/deployment.md).
//
// ToRuntimeGains copies the rows of the gain table (the workbench's gain structs are the
// runtime's, src/control/gain_field_table.h), ToRuntimeModel those of the model parameter table
// (the runtime's model mirrors the workbench's); the adapter converts the Eigen inputs to plain
// arrays and back. With the default build (x86-64, SSE2) RuntimeControllerAdapter produces
// bit-for-bit the torques, task accelerations, observer states and gains of the workbench
// controller MakeController() builds (tests/runtime/runtime_controller_test.cc).

#include <string>

#include "adrc_runtime/controller.h"
#include "src/control/controller.h"

namespace adrc {

/// The runtime's gain struct for a workbench configuration (every row of the gain table, the
/// kind, feedforward and the rule tables).
adrc_runtime::Gains ToRuntimeGains(const ControllerConfig& config);
/// The runtime's model struct (every field copied).
adrc_runtime::ModelParams ToRuntimeModel(const ModelParams& model);

class RuntimeControllerAdapter final : public Controller {
 public:
  /// Configures the runtime controller; throws std::invalid_argument with the runtime's status
  /// message if it refuses the configuration (a config that passed ValidateControllerConfig and
  /// ValidateModelParameters is always accepted).
  RuntimeControllerAdapter(const ControllerConfig& config, const ModelParams& nominal);

  ControllerKind kind() const override { return kind_; }
  void Reset(const ControllerInput& first) override;
  void Compute(const ControllerInput& in, ControllerOutput* out) override;

  const adrc_runtime::Controller& runtime() const { return runtime_; }

 private:
  ControllerKind kind_;
  adrc_runtime::Controller runtime_;
};

}  // namespace adrc
