#pragma once
// Fixture of the layer check (tests/CMakeLists.txt): a higher layer using a lower one.

#include "src/low/upward.h"
