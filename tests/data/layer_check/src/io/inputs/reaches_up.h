#pragma once
// Fixture of the layer check (tests/CMakeLists.txt): an input format using a report writer, an
// export and the runtime's API, none of which io_inputs may include.

#include "src/io/json/json_reader.h"
#include "src/io/reports/run_result_json.h"
#include "src/io/export/gain_export.h"
#include "adrc_runtime/gains.h"
