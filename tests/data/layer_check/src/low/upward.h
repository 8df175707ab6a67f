#pragma once
// Fixture of the layer check (tests/CMakeLists.txt): a low layer that includes a higher one.

#include <vector>

#include "src/high/thing.h"
