#pragma once
// Model files (docs/identification.md §7). LoadModelFile reads the "model" object of
//   * an identified.json ("schema": "adrc.identification/1", src/io/reports/identification_json.h):
//     every other top-level key (the report) is ignored;
//   * a plain model file: {"schema": "adrc.model/1", "description": "…", "model": {…}} where
//     "schema" and "description" are optional and no other top-level key is allowed.
// "model" has the keys of a scenario's "plant" object (docs/scenario-format.md): m0, m1, m2,
// l1, l2, J0, J1, J2, r, b, d, g, viscous — ALL of them are required (a model used as a
// controller's nominal model must not silently fall back on the paper's values), with the same
// ranges (masses, lengths, inertias, r, b, d > 0; l1, g, viscous ≥ 0; viscous one number or 4),
// no unknown keys (did-you-mean), and ValidateModelParameters. Errors are InputError
//   "<file>: $.model.m2 = -1: must be > 0"   /   "<file>: $.model.J1: missing required key …".
// The returned ModelParams is exactly the file's values (doubles round-trip), so that
//   scenario.nominal = LoadModelFile(path);
// makes the identified model the controller's model.

#include <nlohmann/json.hpp>
#include <string>

#include "src/model/model_parameters.h"

namespace adrc {

inline constexpr const char* kIdentificationSchema = "adrc.identification/1";
inline constexpr const char* kModelSchema = "adrc.model/1";

/// Reads the model of an identified.json or a plain model file (see above). Throws InputError.
ModelParams LoadModelFile(const std::string& path);

/// As LoadModelFile, from parsed JSON; `source` prefixes the messages.
ModelParams ModelFileFromJson(const nlohmann::json& json, const std::string& source);

/// A "model" / "plant" object with every parameter (the scenario format).
nlohmann::json ModelParamsToJson(const ModelParams& model);

/// A plain model file (adrc.model/1, read by LoadModelFile): schema, description and the
/// "model" object on one line, so that shell scripts can splice it into a scenario's
/// "nominal_model".
std::string ModelFileText(const ModelParams& model, const std::string& description);

}  // namespace adrc
