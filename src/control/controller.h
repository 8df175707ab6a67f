#pragma once
// The one interface every control law implements, so that the simulator, the batch runner and
// the tuner treat them alike.
//
// A controller is discrete: the simulator calls Compute() once per control period with the
// measured q, v and the reference sample, and holds the returned torque (zero-order hold) until
// the next call. Compute() never allocates and never throws. What only the batched loop needs
// (a law evaluated at a nominal point prepared outside) is PreparedPointLaw
// (prepared_point_law.h); a controller for a plant's hardware comes from MakeControllerForPlant
// (src/sim/controller_for_plant.h).

#include <Eigen/Core>
#include <memory>
#include <string_view>

#include "src/control/controller_gains.h"
#include "src/model/model_parameters.h"
#include "src/trajectory/task_sample.h"

namespace adrc {

struct ControllerInput {
  double time = 0.0;                                                    ///< [s]
  Eigen::Matrix<double, 5, 1> q = Eigen::Matrix<double, 5, 1>::Zero();  ///< measured q
  Eigen::Vector4d v = Eigen::Vector4d::Zero();                          ///< measured v
  TaskSample reference;
};

/// What a controller returns, plus its internals for traces (NaN where a law has no such
/// quantity, e.g. ESO states for ctc-pd).
struct ControllerOutput {
  Eigen::Vector4d torque = Eigen::Vector4d::Zero();  ///< τ = [τ_l, τ_r, τ1, τ2] after limits [N·m]
  Eigen::Vector4d u = Eigen::Vector4d::Zero();       ///< auxiliary input (desired Ẍ) [m/s²]
  Eigen::Matrix<double, 4, 3> eso_state;             ///< z1, z2, z3 per channel
  Eigen::Vector4d b1;                                ///< feedback gains actually used
  Eigen::Vector4d b2;
  double jacobian_sigma_min = 0.0;  ///< σ_min(J) at the measured q (nominal model)
  bool saturated = false;           ///< a torque limit was active this step
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual ControllerKind kind() const = 0;
  /// Re-initializes the internal state (observers start at the first measurement, z3 = 0).
  virtual void Reset(const ControllerInput& first) = 0;
  virtual void Compute(const ControllerInput& in, ControllerOutput* out) = 0;
};

/// Builds the controller named by config.kind with its own copy of the nominal model.
/// The config must have passed ValidateControllerConfig.
std::unique_ptr<Controller> MakeController(const ControllerConfig& config,
                                           const ModelParams& nominal);

}  // namespace adrc
