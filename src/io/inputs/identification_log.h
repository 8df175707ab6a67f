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

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "optim/identification/identification_log.h"  // LogSample, IdentificationLog

namespace adrc {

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
