#pragma once
// An excitation job (`adrc excite`, docs/identification.md §6): design an exciting trajectory
// (DesignExcitation, excitation.h) within the limits, then track it in simulation on the
// scenario's plant (SimulateExcitation) and keep the log rows.
//
// Validate() checks, in this order (messages name the command-line option):
//   --max-speed, --max-yaw-rate, --max-joint-rate, --gain, --max-torque (each of the four),
//   --duration: finite and > 0; then the design options (ExcitationDesignOptions::Validate).
//
// Warnings (ExcitationWarnings): a log is always written, but it is unlikely to serve when the
// condition number is not below 100 (a good design is ≈ 1.1–3), the limits are exceeded by more
// than 5 %, or the torque saturated on some control step (the robot could not follow).

#include <array>
#include <string>
#include <vector>

#include "optim/identification/excitation.h"
#include "src/sim/scenario.h"

namespace adrc {

struct ExcitationJob {
  ExcitationLimits limits;
  ExcitationDesignOptions design;  ///< its seed also seeds the disturbance and the noise
  double gain = 10.0;              ///< natural frequency ω_n of the tracking controller [rad/s]

  /// Empty when the job can run, otherwise the message naming the first bad field.
  std::string Validate() const;
};

struct ExcitationJobResult {
  ExcitationDesign design;
  double design_seconds = 0.0;  ///< wall time of the design [s]
  ExcitationRunStats stats;     ///< of the simulated tracking
  std::vector<LogSample> log;   ///< one row per control step
};

/// Designs and simulates. Throws InputError when job.Validate() fails or no parameter can be
/// excited, std::runtime_error when the simulation diverges.
ExcitationJobResult RunExcitationJob(const Scenario& scenario, const ExcitationJob& job);

/// The warnings about a log unlikely to serve (see above), without the "warning: " prefix.
std::vector<std::string> ExcitationWarnings(const ExcitationJobResult& result);

/// "V,omega,theta1,theta2" (any subset, comma-separated) → the enabled channels. Throws
/// InputError naming an unknown motion (with a did-you-mean).
std::array<bool, 4> ParseExcitationChannels(const std::string& list);

}  // namespace adrc
