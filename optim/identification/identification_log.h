#pragma once
// An identification log in memory: samples of time t [s], configuration q = [x_c, y_c, φ, θ1, θ2]
// [m, rad], velocities v = [ω_l, ω_r, θ̇1, θ̇2] [rad/s], applied torques τ [N·m] and (optionally)
// the measured end-effector force F [N], split into contiguous segments. Reading and writing
// the CSV form is the io layer's (src/io/inputs/identification_log.h, docs/identification.md).

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

namespace adrc {

/// One row of a log.
struct LogSample {
  double t = 0.0;
  Eigen::Matrix<double, 5, 1> q = Eigen::Matrix<double, 5, 1>::Zero();
  Eigen::Vector4d v = Eigen::Vector4d::Zero();
  Eigen::Vector4d tau = Eigen::Vector4d::Zero();
  Eigen::Vector2d force = Eigen::Vector2d::Zero();  ///< zero when the log has no F columns
};

struct IdentificationLog {
  std::string source;  ///< file name (for messages)
  std::vector<LogSample> samples;
  std::vector<std::size_t> lines;  ///< file line of each sample (1-based)
  /// Index of the first sample of each contiguous segment (always starts with 0).
  std::vector<std::size_t> segment_starts;
  bool has_force = false;
  std::vector<std::string> ignored_columns;
  std::size_t data_rows = 0;  ///< data rows in the file (kept + skipped)
  /// One line per skipped row or accepted gap ("line 57: v_j2 = nan: not a finite number").
  std::vector<std::string> skipped;
  double median_step = 0.0;  ///< median t_k − t_{k−1} within segments [s]
  double min_step = 0.0;
  double max_step = 0.0;

  std::size_t size() const { return samples.size(); }
  /// [begin, end) sample indices of segment i.
  std::size_t SegmentBegin(std::size_t i) const { return segment_starts[i]; }
  std::size_t SegmentEnd(std::size_t i) const {
    return i + 1 < segment_starts.size() ? segment_starts[i + 1] : samples.size();
  }
};

}  // namespace adrc
