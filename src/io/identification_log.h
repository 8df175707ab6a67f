#pragma once
// Identification logs: CSV files of time, configuration q, velocities v, applied torques τ and
// (optionally) the measured end-effector force F, one row per sample (docs/identification.md).
//
//   required columns  t, q_xc, q_yc, q_phi, q_theta1, q_theta2, v_wl, v_wr, v_j1, v_j2,
//                     tau_l, tau_r, tau_1, tau_2
//   optional columns  F_x, F_y (both or neither; world frame, N)
//   other columns     ignored (never parsed), so the simulator's trace.csv is a valid log.
//
// Columns are found by name (any order); a header row is mandatory. Every row must have as many
// fields as the header. Time must be strictly increasing (always an error, with the line
// number). Time steps may be irregular. Bad rows are rejected with their line number:
//   * a required field that is empty, not a number, or not finite (NaN, inf);
//   * a wrong number of fields;
//   * a gap: a step t_k − t_{k−1} > max_gap_factor × the median step.
// With skip_bad_rows such rows are dropped instead (and gaps accepted): the log is then split
// into contiguous segments at every dropped row and at every gap, and no differentiator window
// or simulation segment crosses a segment boundary.
//
// Line numbers are 1-based lines of the file (the header is line 1). Errors are thrown as
// adrc::InputError "<file>:<line>: <column> = <value>: <what is wrong>".

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <string_view>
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

struct LogReadOptions {
  bool skip_bad_rows = false;
  /// A step larger than this multiple of the median step is a gap.
  double max_gap_factor = 5.0;
  /// Fewer kept samples than this is an error ("too few samples").
  std::size_t min_samples = 10;
};

/// The required column names, in the order of LogSample's fields.
const std::vector<std::string>& RequiredLogColumns();

/// Reads and validates a log file. Throws InputError.
IdentificationLog LoadIdentificationLog(const std::string& path, const LogReadOptions& options);

/// Parses log text (`source` names it in messages). Throws InputError.
IdentificationLog ParseIdentificationLog(std::string_view text, const std::string& source,
                                         const LogReadOptions& options);

/// Writes samples as a log (header t, q_*, v_*, tau_*, and F_x, F_y if `with_force`), every
/// number printed so that it reads back exactly.
std::string FormatIdentificationLog(const std::vector<LogSample>& samples, bool with_force);

}  // namespace adrc
