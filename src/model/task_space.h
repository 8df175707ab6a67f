#pragma once
// The task space X = [x_a, y_a, x_c, y_c] [m]: end-effector position (x_a, y_a) and platform
// centre (x_c, y_c), the four channels every controller, trajectory and metric is indexed by.

#include <array>

namespace adrc {

inline constexpr int kChannels = 4;
template <typename T>
using PerChannel = std::array<T, kChannels>;

/// Indices into X.
enum XIndex { kXa = 0, kYa = 1, kXcTask = 2, kYcTask = 3 };

/// Names of the task channels, in X order.
inline constexpr const char* kChannelNames[kChannels] = {"x_a", "y_a", "x_c", "y_c"};

}  // namespace adrc
