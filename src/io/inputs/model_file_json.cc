#include "src/io/inputs/model_file_json.h"

#include "src/common/input_error.h"
#include "src/common/message_prefix.h"
#include "src/common/output_marker.h"
#include "src/io/inputs/model_parameters_json.h"
#include "src/io/json/json_reader.h"

namespace adrc {

using nlohmann::json;

namespace {

ModelParams ReadFullModel(const JsonNode& node) {
  JsonObjectReader obj(node);
  ModelParams p;
  ReadModelParameterKeys(obj, ModelKeys::kRequired, &p);
  obj.Finish();
  if (const std::string err = ValidateModelParameters(p); !err.empty()) {
    throw InputError(MessagePrefix(node.source()) + node.path() + "." + err);
  }
  return p;
}

}  // namespace

json ModelParamsToJson(const ModelParams& p) {
  return ModelParametersJson(p, [](const std::array<double, 4>& a) { return json(a); });
}

std::string ModelFileText(const ModelParams& model, const std::string& description) {
  return std::string("{\n  \"schema\": \"") + kModelSchema +
         "\",\n  \"description\": " + json(description).dump() +
         ",\n  \"model\": " + ModelParamsToJson(model).dump() + "\n}\n";
}

ModelParams ModelFileFromJson(const json& j, const std::string& source) {
  const JsonNode root_node(j, "$", source);
  JsonObjectReader root(root_node);
  std::string schema;
  if (const auto s = root.Get("schema")) {
    if (!s->value().is_string()) s->Fail("must be a string");
    schema = s->String();
    if (schema != kIdentificationSchema && schema != kModelSchema) {
      s->Fail(std::string("unsupported schema; a model file is \"") + kModelSchema +
              "\" or an identified.json (\"" + kIdentificationSchema + "\")");
    }
  }
  const JsonNode model = root.Required("model", "the identified or nominal model parameters");
  if (schema == kIdentificationSchema) return ReadFullModel(model);
  root.Allow("description");
  root.Finish();
  return ReadFullModel(model);
}

ModelParams LoadModelFile(const std::string& path) {
  RequireCompleteOutput(path, "model file");
  const std::string text = ReadTextFile(path, "model file");
  const json j = ParseJsonStrict(text, path);
  return ModelFileFromJson(j, path);
}

}  // namespace adrc
