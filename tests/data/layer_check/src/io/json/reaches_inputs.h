#pragma once
// Fixture of the layer check (tests/CMakeLists.txt): the JSON plumbing reading an input format.

#include "src/io/inputs/scenario_json.h"
