#pragma once
// The random end-effector force of a run (DisturbanceConfig): F_x, F_y each uniform in
// [−amplitude, amplitude] N, held for hold_interval seconds; draw n = 2 k + axis of the stream
// mix64(seed ^ "disturb!") for hold interval k = ⌊plant step / hold steps⌋ (counter_random.h).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "src/sim/counter_random.h"
#include "src/sim/scenario.h"

namespace adrc {

class DisturbanceForce {
 public:
  DisturbanceForce(const DisturbanceConfig& config, double plant_step, std::uint64_t seed)
      : config_(config),
        hold_steps_(std::max(1L, std::lround(config.hold_interval / plant_step))),
        key_(Mix64(seed ^ kDisturbanceStream)) {}

  Eigen::Vector2d At(long plant_step_index) const {
    if (!config_.enabled) return Eigen::Vector2d::Zero();
    const auto k = static_cast<std::uint64_t>(plant_step_index / hold_steps_);
    return Eigen::Vector2d(config_.amplitude[0] * (2.0 * CounterUniform(key_, 2 * k) - 1.0),
                           config_.amplitude[1] * (2.0 * CounterUniform(key_, 2 * k + 1) - 1.0));
  }

  /// At(i) for i = 0, 1, 2, … in this order: the same values with one draw per hold interval.
  const Eigen::Vector2d& Next() {
    if (left_ == 0) {
      held_ = At(next_);
      left_ = hold_steps_;
    }
    --left_;
    ++next_;
    return held_;
  }

 private:
  DisturbanceConfig config_;
  long hold_steps_;
  std::uint64_t key_;
  long next_ = 0;
  long left_ = 0;
  Eigen::Vector2d held_ = Eigen::Vector2d::Zero();
};

}  // namespace adrc
