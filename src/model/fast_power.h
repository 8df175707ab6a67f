#pragma once
// a^θ = exp(θ · log a) without libm (fdlibm's log and exp kernels): the runtime library's
// implementation, shared so that the workbench and the deployed controller compute the same
// bits. See runtime/include/adrc_runtime/fast_power.h; on lanes: fast_power_lanes.h.

#include "adrc_runtime/fast_power.h"

namespace adrc {

using adrc_runtime::FastPower;

}  // namespace adrc
