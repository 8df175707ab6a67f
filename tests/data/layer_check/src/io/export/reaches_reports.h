#pragma once
// Fixture of the layer check (tests/CMakeLists.txt): an export using a report writer.

#include "adrc_runtime/gains.h"
#include "src/io/inputs/gain_set_json.h"
#include "src/io/reports/run_result_json.h"
