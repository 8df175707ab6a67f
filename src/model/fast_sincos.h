#pragma once
// sin and cos of one angle together (Cody-Waite reduction and fdlibm's kernels, about 1 ulp,
// independent of libm): the runtime library's implementation, shared so that the workbench and
// the deployed controller compute the same bits. See runtime/include/adrc_runtime/fast_sincos.h.

#include "adrc_runtime/fast_sincos.h"

namespace adrc {

using adrc_runtime::FastSinCos;

}  // namespace adrc
