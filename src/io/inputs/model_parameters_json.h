#pragma once
// The model parameters as a JSON object (a scenario's "plant" and "nominal_model", the "model"
// of identified.json and of adrc.model/1 files), read and written by iterating the parameter
// table (src/model/model_parameter_table.h): one key per member, in the table's order
//   m0 m1 m2 l1 l2 J0 J1 J2 r b d g viscous
// each a finite number in its table range (> 0 or >= 0); "viscous" is one number (the same for
// all four components) or an array of 4.

#include <functional>
#include <nlohmann/json.hpp>

#include "src/io/json/json_reader.h"
#include "src/model/model_parameters.h"

namespace adrc {

/// The JSON range of a table range: NumberRange::Positive() or NumberRange::NonNegative().
NumberRange JsonRange(ParameterRange range);

/// Whether every key must be present.
enum class ModelKeys {
  kOptional,  ///< an absent key keeps the value *p has (a scenario's defaults)
  kRequired,  ///< an absent key fails: "missing required key (a model lists every plant …)"
};

/// Reads the parameter keys of `obj` (marking them allowed; the caller calls Finish()) into *p
/// in table order, so that the first bad key is the one named. Throws InputError.
void ReadModelParameterKeys(JsonObjectReader& obj, ModelKeys keys, ModelParams* p);

/// One key per member in table order; `array_json` writes the array member ("viscous").
nlohmann::json ModelParametersJson(
    const ModelParams& p,
    const std::function<nlohmann::json(const std::array<double, 4>&)>& array_json);

}  // namespace adrc
