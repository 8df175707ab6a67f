#pragma once
// How much the log excites each motion of the robot (identifier.h): the RMS over the equations
// of the smoothed velocity and acceleration of the platform's forward speed
// V = r (θ̇_l + θ̇_r) / 2, its yaw rate ω = r (θ̇_r − θ̇_l) / (2b) (with the prior's r, b), and
// the joint rates θ̇1, θ̇2. A motion counts as moving when either RMS exceeds 5 × its noise
// level (the measurement-noise estimate of the rates times the kernel's noise gains,
// differentiator.h), and at least 1e-9.

#include <vector>

#include "optim/identification/differentiator.h"
#include "optim/identification/identification_result.h"
#include "src/model/model_parameters.h"

namespace adrc {

/// One entry per motion: forward speed, yaw rate, turret rate, pitch rate.
std::vector<MotionExcitation> MeasureMotionExcitation(const EquationSampleSet& equations,
                                                      const ModelParams& prior);

}  // namespace adrc
