#pragma once
// Computed torque with PD on the measured task state and no observer (baseline):
//   u = Ẍ_d + kp (X_d − X) + kd (Ẋ_d − Ẋ),   τ = Mr J^#(u − J̇ v) + h   (nominal model)
// With an exact model and no disturbance each channel is ë + kd ė + kp e = 0.

#include <limits>

#include "adrc_runtime/adrc_law.h"
#include "src/control/controller.h"
#include "src/control/feedback_linearization.h"
#include "src/control/prepared_point_law.h"

namespace adrc {

class ComputedTorqueController final : public Controller, public PreparedPointLaw {
 public:
  ComputedTorqueController(const ControllerConfig& config, const ModelParams& nominal)
      : linearization_(nominal, config.linearization) {
    for (int i = 0; i < 4; ++i) {
      kp_[i] = config.ctc_pd[static_cast<std::size_t>(i)].kp;
      kd_[i] = config.ctc_pd[static_cast<std::size_t>(i)].kd;
    }
  }
  ControllerKind kind() const override { return ControllerKind::kCtcPd; }
  void Reset(const ControllerInput&) override {}
  void Compute(const ControllerInput& in, ControllerOutput* out) override {
    linearization_.Prepare(in.q, in.v, &point_);
    ApplyLaw(in, out);
  }
  const ModelParams& linearization_model() const override { return linearization_.model(); }
  void ComputeAt(const ControllerInput& in, const LinearizationPoint& point,
                 ControllerOutput* out) override {
    point_ = point;
    ApplyLaw(in, out);
  }

 private:
  void ApplyLaw(const ControllerInput& in, ControllerOutput* out) {
    Eigen::Vector4d u;
    for (int i = 0; i < 4; ++i) {
      u[i] = adrc_runtime::CtcPdLaw(kp_[i], kd_[i], in.reference.position[i],
                                    in.reference.velocity[i], in.reference.acceleration[i],
                                    point_.task_position[i], point_.task_velocity[i]);
    }
    const LinearizationResult lin = linearization_.Torque(point_, u);
    out->torque = lin.torque;
    out->u = u;
    out->saturated = lin.saturated;
    out->jacobian_sigma_min = point_.sigma_min;
    out->eso_state.setConstant(std::numeric_limits<double>::quiet_NaN());
    out->b1 = kp_;
    out->b2 = kd_;
  }

  FeedbackLinearization linearization_;
  Eigen::Vector4d kp_, kd_;
  LinearizationPoint point_;
};

}  // namespace adrc
