#pragma once
// Fixture of the layer check (tests/CMakeLists.txt): a report writer using an export and the
// runtime's API.

#include "src/io/inputs/scenario_json.h"
#include "src/io/export/gain_export.h"
#include "adrc_runtime/gains.h"
