#pragma once
// The torque figure of a run (`adrc simulate`): 2 × 2 panels, one per actuator (τ_l, τ_r left
// and right wheel, τ_1, τ_2 the arm joints) against t, from the trace CSV:
//   demanded   the controller's torque, columns tau_l, tau_r, tau_1, tau_2
//   applied    the torque the plant applied after its actuator limits, columns
//              tau_applied_l, …, tau_applied_2 (when the trace has them: TorqueColumns)
//   limit      ±τ_max dashed, for each actuator with a finite limit (none for +inf)
//   saturated  a point on every plotted sample where the actuator saturated: the flags
//              sat_l, …, sat_2 (0/1) when the trace has them, else the samples whose torque
//              reaches the limit (|τ| ≥ τ_max (1 − 1e-9))
// Without the applied columns the one torque of the trace is drawn ("torque"). Decimation as
// in gnuplot_figures.h (the marks are those of the plotted samples).

#include <array>
#include <string>

#include "src/plot/gnuplot_figures.h"

namespace adrc {

/// Which optional torque columns a trace has.
struct TorqueColumns {
  bool applied = false;           ///< tau_applied_l, tau_applied_r, tau_applied_1, tau_applied_2
  bool saturation_flags = false;  ///< sat_l, sat_r, sat_1, sat_2
};

/// The optional columns found in the header of `trace_csv` (all four of a kind, or not).
TorqueColumns TorqueColumnsOf(const std::string& trace_csv);

/// Draws <out_stem>.{png,svg,gp}. `limits` [N·m] in the order l, r, 1, 2; +inf = no limit.
/// Throws as gnuplot_figures.h says.
FigureFiles PlotTorques(const std::string& trace_csv, const TorqueColumns& columns,
                        const std::array<double, 4>& limits, const std::string& out_stem,
                        const std::string& title, int max_points_per_line = 3000);

}  // namespace adrc
