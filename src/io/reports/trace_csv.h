#pragma once
// trace.csv: one row per control step, every value printed so that it round-trips a double
// (shortest round-trip form, std::to_chars). Columns (docs/output-format.md):
//   t,
//   q_xc, q_yc, q_phi, q_theta1, q_theta2,           true plant state q
//   v_wl, v_wr, v_j1, v_j2,                          true plant state v
//   X_xa, X_ya, X_xc, X_yc,                          task coordinates X(q)
//   Xd_xa, …, dXd_xa, …, ddXd_xa, …                  reference X_d, Ẋ_d, Ẍ_d
//   e_xa, e_ya, e_xc, e_yc,                          X_d − X
//   z1_xa, z2_xa, z3_xa, …, z1_yc, z2_yc, z3_yc,     ESO states per channel (nan for ctc-pd)
//   u_xa, …, u_yc,                                   auxiliary input u (desired Ẍ)
//   tau_l, tau_r, tau_1, tau_2,                      torque the controller commanded
//   F_x, F_y,                                        end-effector disturbance force
//   b1_xa, b2_xa, …, b1_yc, b2_yc,                   feedback gains used (fuzzy-corrected)
//   sigma_min_J, saturated,
//   qm_xc, …, qm_theta2, vm_wl, …, vm_j2,            what the sensors reported (q̃, ṽ)
//   tau_applied_l, …, tau_applied_2,                 torque the drives applied (1st plant step)
//   sat_l, sat_r, sat_1, sat_2                       1 where the command is at/over the limit
// The same file is a valid identification log (time, q, v, τ, force).

#include <ostream>
#include <string>
#include <vector>

#include "src/sim/closed_loop_simulator.h"

namespace adrc {

/// The header names, in column order.
const std::vector<std::string>& TraceColumnNames();

/// Streams rows to an std::ostream as CSV (header written on construction).
class CsvTraceWriter final : public TraceSink {
 public:
  explicit CsvTraceWriter(std::ostream& out);
  void Append(const TraceRow& row) override;

 private:
  std::ostream& out_;
  std::string line_;
};

/// A small CSV for figures: t, X_*, Xd_*, e_*, dXd_*, q_phi (the trace's names), 9 significant
/// digits.
class FigureDataWriter final : public TraceSink {
 public:
  explicit FigureDataWriter(std::ostream& out);
  void Append(const TraceRow& row) override;

 private:
  std::ostream& out_;
};

/// Keeps every row in memory (tests, figures).
class MemoryTrace final : public TraceSink {
 public:
  void Append(const TraceRow& row) override { rows.push_back(row); }
  std::vector<TraceRow> rows;
};

}  // namespace adrc
