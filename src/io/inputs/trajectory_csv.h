#pragma once
// The CSV file of a scenario's sampled trajectory ({"type": "sampled", "csv": …},
// docs/scenario-format.md): the header "t,x_a,y_a,x_c,y_c", then one knot per line.

#include <string>

#include "src/common/input_error.h"
#include "src/trajectory/task_trajectory.h"

namespace adrc {

/// Reads a trajectory CSV (header "t,x_a,y_a,x_c,y_c", then one knot per line) into `out` and
/// calls Prepare(). Throws InputError naming "<path>:<line>" on any problem.
void LoadTrajectoryCsv(const std::string& path, SampledTrajectory* out);

}  // namespace adrc
