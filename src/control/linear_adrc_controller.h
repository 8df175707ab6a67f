#pragma once
// Linear ADRC with bandwidth parameterization (Gao 2003), the industry-standard baseline.
//
// Per channel i, every control period:
//   ESO:  discrete current estimator of ż = A z + B u + L (y − z1), B = [0, b0, 0]ᵀ, with its
//         three discrete poles at e^{−ω_o h} (the discrete twin of L = [3ω_o, 3ω_o², ω_o³]ᵀ)
//   u  = (ω_c² (X_d − z1) + 2ω_c (Ẋ_d − z2) + Ẍ_d − z3) / b0
// followed by the same feedback linearization as every controller. Only the position is fed
// to the observer (the standard form); z2 is its velocity estimate.

#include <array>

#include "src/control/adrc_observer_bank.h"
#include "src/control/controller.h"
#include "src/control/prepared_point_law.h"

namespace adrc {

class LinearAdrcController final : public Controller, public PreparedPointLaw {
 public:
  LinearAdrcController(const ControllerConfig& config, const ModelParams& nominal);
  ControllerKind kind() const override { return ControllerKind::kLadrc; }
  void Reset(const ControllerInput& first) override;
  void Compute(const ControllerInput& in, ControllerOutput* out) override;
  const ModelParams& linearization_model() const override { return observers_.model(); }
  void ComputeAt(const ControllerInput& in, const LinearizationPoint& point,
                 ControllerOutput* out) override;

 private:
  // The law after Observe/ObserveAt: u from the observer states, then Actuate.
  void ApplyLaw(const ControllerInput& in, ControllerOutput* out);

  struct Channel {
    double kp = 0.0, kd = 0.0, b0 = 1.0;
  };
  AdrcObserverBank observers_;  // bandwidth-parameterized ESOs and the linearization
  PerChannel<Channel> channels_;
};

}  // namespace adrc
