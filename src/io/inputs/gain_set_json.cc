#include "src/io/inputs/gain_set_json.h"

#include "src/common/output_marker.h"
#include "src/io/inputs/controller_json.h"
#include "src/io/inputs/scenario_json.h"
#include "src/io/json/json_reader.h"

namespace adrc {

GainSet GainSetFromJson(const nlohmann::json& j, const std::string& source) {
  JsonObjectReader root(JsonNode(j, "$", source));
  const JsonNode schema =
      root.Required("schema", std::string("must be \"") + kGainSetSchema + "\"");
  if (!schema.value().is_string() || schema.value().get<std::string>() != kGainSetSchema) {
    schema.Fail(std::string("unsupported gain-set schema; this build reads \"") + kGainSetSchema +
                "\"");
  }
  GainSet g;
  g.source = source;
  {
    JsonObjectReader controller = root.Object("controller");
    controller.Required("name",
                        "the controller this gain set is for: fuzzy-adrc, adrc, ladrc, "
                        "ctc-pd");
    g.controller = ReadController(controller);
  }
  if (const auto p = root.Get("provenance")) {
    if (!p->value().is_object()) p->Fail("must be an object");
    g.provenance = p->value();
  }
  root.Finish();
  return g;
}

GainSet LoadGainSetFile(const std::string& path) {
  RequireCompleteOutput(path, "gain-set file");
  const std::string text = ReadTextFile(path, "gain-set file");
  return GainSetFromJson(ParseJsonStrict(text, path), path);
}

nlohmann::json GainSetToJson(const GainSet& g) {
  return {{"schema", kGainSetSchema},
          {"controller", ControllerToJson(g.controller)},
          {"provenance", g.provenance}};
}

void ApplyGainSet(const GainSet& gains, std::optional<ControllerKind> requested,
                  Scenario* scenario) {
  if (requested && *requested != gains.controller.kind) {
    throw InputError(
        gains.source + ": $.controller.name = \"" +
        std::string(ControllerName(gains.controller.kind)) + "\": this gain set is for " +
        std::string(ControllerName(gains.controller.kind)) +
        ", not for the requested controller \"" + std::string(ControllerName(*requested)) + "\"");
  }
  scenario->controller = gains.controller;
  // The rest of the scenario was validated by its loader; only the new controller is checked.
  if (const std::string err = ValidateScenarioController(*scenario); !err.empty()) {
    throw InputError(gains.source + " applied to scenario \"" + scenario->name + "\": " + err);
  }
}

}  // namespace adrc
