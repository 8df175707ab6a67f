#pragma once
// `adrc excite SCENARIO --out FILE [--duration S] [--period S] [--harmonics N] [--budget N]
//              [--starts N] [--seed N] [--channels LIST] [--max-speed V] [--max-yaw-rate W]
//              [--max-joint-rate W] [--max-torque T|Tl,Tr,T1,T2] [--theta2-range LO,HI]
//              [--gain W] [--no-force] [--design FILE]`
// Designs an exciting trajectory (finite Fourier series per motion, coefficients chosen with
// NLopt to minimize the condition number of the identification problem within speed, pitch
// and torque limits; optim/identification/excitation.h), tracks it in simulation on the
// scenario's plant with a joint-space computed-torque controller built on the scenario's
// nominal model (disturbance and measurement noise as in the scenario) and writes the log
// FILE (t, q, v, tau and F_x, F_y unless --no-force), ready for `adrc identify`.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

namespace adrc::cli {

struct ExciteOptions {
  std::string scenario;
  std::string out;
  double duration = 30.0;
  double period = 10.0;
  int harmonics = 5;
  int budget = 1500;
  int starts = 3;
  std::optional<std::uint64_t> seed;
  std::string channels = "V,omega,theta1,theta2";
  std::optional<double> max_speed;
  std::optional<double> max_yaw_rate;
  std::optional<double> max_joint_rate;
  std::optional<std::string> max_torque;
  std::optional<std::string> theta2_range;
  double gain = 10.0;
  bool no_force = false;
  std::optional<std::string> design;
};

void AddExciteCommand(CLI::App& app, ExciteOptions* options);
int RunExcite(const ExciteOptions& options);

}  // namespace adrc::cli
