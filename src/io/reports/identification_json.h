#pragma once
// identified.json (schema "adrc.identification/1", written by `adrc identify`,
// docs/identification.md §7); its model is read back by LoadModelFile
// (src/io/inputs/model_file_json.h).

#include <nlohmann/json.hpp>
#include <string>

#include "optim/identification/identifier.h"
#include "src/io/inputs/model_file_json.h"
#include "src/model/model_parameters.h"

namespace adrc {

/// What the report needs besides the result.
struct IdentificationReportInput {
  std::string log_file;
  const IdentificationLog* log = nullptr;
  std::string prior_source;  ///< scenario file, or "" for the paper's defaults
  const IdentificationOptions* options = nullptr;
  std::string figure;  ///< torque figure (PNG path) or ""
};

/// The whole identified.json document (deterministic: no wall-clock times).
nlohmann::json IdentificationResultToJson(const IdentificationResult& result,
                                          const IdentificationReportInput& input);

/// Writes DIR/identified.json (IdentificationResultToJson) and DIR/model.json (ModelFileText of
/// the estimate, described as identified by `adrc identify` from input.log_file), atomically,
/// in that order.
void WriteIdentificationFiles(const std::string& dir, const IdentificationResult& result,
                              const IdentificationReportInput& input);

}  // namespace adrc
