#include "src/io/inputs/model_parameters_json.h"

#include <string>

namespace adrc {

namespace {

// "a model lists every plant parameter (m0, m1, …, viscous)": the keys of the table.
std::string EveryKeyHint() {
  std::string hint = "a model lists every plant parameter (";
  for (const auto& field : kModelParameters) {
    if (!field.info.FirstOfKey()) continue;
    if (hint.back() != '(') hint += ", ";
    hint += field.info.key;
  }
  return hint + ")";
}

}  // namespace

NumberRange JsonRange(ParameterRange range) {
  return range == ParameterRange::kPositive ? NumberRange::Positive() : NumberRange::NonNegative();
}

void ReadModelParameterKeys(JsonObjectReader& obj, ModelKeys keys, ModelParams* p) {
  const std::string hint = keys == ModelKeys::kRequired ? EveryKeyHint() : std::string();
  for (const auto& field : kModelParameters) {
    const ModelParameterInfo& info = field.info;
    if (!info.FirstOfKey()) continue;  // the array member is read whole, at component 0
    const std::optional<JsonNode> node =
        keys == ModelKeys::kRequired ? obj.Required(info.key, hint) : obj.Get(info.key);
    if (!node) continue;
    const NumberRange range = JsonRange(info.range);
    if (info.IsComponent()) {
      p->*field.array = node->Numbers<4>(range, ArrayForm::kScalarOrArray);
    } else {
      p->*field.scalar = node->Number(range);
    }
  }
}

nlohmann::json ModelParametersJson(
    const ModelParams& p,
    const std::function<nlohmann::json(const std::array<double, 4>&)>& array_json) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& field : kModelParameters) {
    const ModelParameterInfo& info = field.info;
    if (!info.FirstOfKey()) continue;
    nlohmann::json& value = out[std::string(info.key)];
    if (info.IsComponent()) {
      value = array_json(p.*field.array);
    } else {
      value = p.*field.scalar;
    }
  }
  return out;
}

}  // namespace adrc
