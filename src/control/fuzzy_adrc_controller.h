#pragma once
// The paper's controller (eqs. 8–14) and, with the fuzzy correction off, its ADRC baseline.
//
// Per channel i of X = [x_a, y_a, x_c, y_c], every control period h:
//   ESO (11):      z ← current-estimator update with (X_i, Ẋ_i) and u_i⁻ (the task
//                  acceleration applied over the last period), see ExtendedStateObserver
//   errors:        e1 = X_d,i − z1,  e2 = Ẋ_d,i − z2
//   fuzzy (14):    b1 = max(0, b'1 + Δb1(e1, e2)),  b2 = max(0, b'2 + Δb2(e1, e2))   (fuzzy-adrc)
//                  b1 = b'1, b2 = b'2                                                (adrc)
//   NLSEF (12):    u0 = b1 fal(e1, θ1, δ1) + b2 fal(e2, θ2, δ2),   u = u0 − z3
//                  u = u0 − z3 + Ẍ_d,i with config.feedforward (our extension, off by default)
//   linearize (8): τ = Mr J^#(u − J̇ v) + h     (nominal model, see FeedbackLinearization)
// X_i and Ẋ_i come from the measured q, v through the nominal kinematics. As in the paper
// there is no Ẍ_d feed-forward unless config.feedforward is set.

#include "src/control/adrc_law.h"
#include "src/control/controller.h"
#include "src/control/feedback_linearization.h"
#include "src/control/prepared_point_law.h"

namespace adrc {

/// The law itself is StepAdrcLaw (adrc_law.h), shared with the batched loop.
class FuzzyAdrcController final : public Controller, public PreparedPointLaw {
 public:
  /// `use_fuzzy` false gives the plain `adrc` law with constant b'1, b'2.
  FuzzyAdrcController(const ControllerConfig& config, const ModelParams& nominal, bool use_fuzzy);

  ControllerKind kind() const override {
    return use_fuzzy_ ? ControllerKind::kFuzzyAdrc : ControllerKind::kAdrc;
  }
  void Reset(const ControllerInput& first) override;
  void Compute(const ControllerInput& in, ControllerOutput* out) override;
  const ModelParams& linearization_model() const override { return linearization_.model(); }
  void ComputeAt(const ControllerInput& in, const LinearizationPoint& point,
                 ControllerOutput* out) override;
  const AdrcLaw* adrc_law() const override { return &law_; }

 private:
  // One period of the law at the point of (in.q, in.v).
  void Step(const ControllerInput& in, const LinearizationPoint& point, ControllerOutput* out);

  FeedbackLinearization linearization_;  // the nominal model's point (Prepare)
  AdrcLaw law_;
  AdrcLawStateOf<double> state_;
  LinearizationPoint point_;
  bool use_fuzzy_;
};

}  // namespace adrc
