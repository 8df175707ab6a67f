#pragma once
// The one interface every control law implements, so that the simulator, the batch runner and
// the tuner treat them alike.
//
// A controller is discrete: the simulator calls Compute() once per control period with the
// measured q, v and the reference sample, and holds the returned torque (zero-order hold) until
// the next call. Compute() never allocates and never throws.

#include <Eigen/Core>
#include <memory>
#include <string_view>

#include "src/control/controller_gains.h"
#include "src/control/linearization_point.h"
#include "src/model/model_parameters.h"
#include "src/trajectory/task_sample.h"

namespace adrc {

template <typename T>
struct AdrcLawOf;
using AdrcLaw = AdrcLawOf<double>;  // adrc_law.h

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

  /// The nominal model whose point (PrepareLinearizationPoint at the measured q, v) Compute
  /// evaluates first, or null for a law that does not: the batched loop
  /// (src/sim/lane_simulator.h) evaluates the points of K runs at once and calls ComputeAt.
  virtual const ModelParams* linearization_model() const { return nullptr; }
  /// Compute with that point already evaluated at (in.q, in.v): the same output, bit for bit.
  virtual void ComputeAt(const ControllerInput& in, const LinearizationPoint& point,
                         ControllerOutput* out) {
    (void)point;
    Compute(in, out);
  }
  /// The gains of a fuzzy-adrc / adrc law (adrc_law.h), or null: the batched loop then runs
  /// that law for K runs at once (StepAdrcLawLanes) instead of calling ComputeAt, with the
  /// same bits. Such a controller must take a prepared point (linearization_model()).
  virtual const AdrcLaw* adrc_law() const { return nullptr; }
};

/// Builds the controller named by config.kind with its own copy of the nominal model.
/// The config must have passed ValidateControllerConfig.
std::unique_ptr<Controller> MakeController(const ControllerConfig& config,
                                           const ModelParams& nominal);

}  // namespace adrc
