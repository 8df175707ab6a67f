#include "src/io/inputs/search_space_json.h"

#include <filesystem>

#include "src/common/message_prefix.h"
#include "src/io/json/json_reader.h"
#include "src/model/mobile_manipulator.h"

namespace adrc {

SearchSpace SearchSpaceFromJson(const nlohmann::json& j, const std::string& source) {
  JsonObjectReader root(JsonNode(j, "$", source));
  const JsonNode schema =
      root.Required("schema", std::string("must be \"") + kSearchSpaceSchema + "\"");
  if (!schema.value().is_string() || schema.value().get<std::string>() != kSearchSpaceSchema) {
    schema.Fail(std::string("unsupported schema; this build reads \"") + kSearchSpaceSchema + "\"");
  }
  SearchSpace space;
  const JsonNode controller = root.Required("controller", "fuzzy-adrc, adrc, ladrc or ctc-pd");
  if (!ParseControllerKind(controller.String(), &space.controller)) {
    controller.Fail("unknown controller; allowed: fuzzy-adrc, adrc, ladrc, ctc-pd");
  }
  const JsonNode dims = root.Required("dimensions", "an array of parameter objects");
  const std::size_t n = dims.ArraySize(1, 1000);
  for (std::size_t i = 0; i < n; ++i) {
    JsonObjectReader d = dims.Element(i).Object();
    SearchDimension dim;
    dim.entry = static_cast<int>(i);
    dim.parameter = d.Required("parameter", "a tunable parameter name").String();
    dim.lower = d.Required("lower").Number();
    dim.upper = d.Required("upper").Number();
    d.Read("log", &dim.log_scale);
    if (const auto s = d.Get("start")) dim.start = s->Number();
    std::vector<int> channels = {-1};
    if (const auto c = d.Get("channels")) {
      if (c->value().is_string()) {
        const std::string mode = c->String();
        if (mode == "each") {
          channels = {0, 1, 2, 3};
        } else if (mode != "shared") {
          c->Fail("must be \"shared\", \"each\" or a list of channel names (x_a, y_a, x_c, y_c)");
        }
      } else {
        const std::size_t m = c->ArraySize(1, 4);
        channels.clear();
        for (std::size_t k = 0; k < m; ++k) {
          const JsonNode e = c->Element(k);
          const std::string name = e.String();
          int ch = -1;
          for (int q = 0; q < 4; ++q) {
            if (name == kChannelNames[q]) ch = q;
          }
          if (ch < 0) e.Fail("unknown channel; allowed: x_a, y_a, x_c, y_c");
          channels.push_back(ch);
        }
      }
    }
    d.Finish();
    for (int ch : channels) {
      dim.channel = ch;
      space.dimensions.push_back(dim);
    }
  }
  root.Finish();
  if (const std::string err = ValidateSearchSpace(space); !err.empty()) {
    // ValidateSearchSpace names fields relative to the space ("dimensions[0].lower …"): as a
    // JSON path in the file, like every other message.
    throw InputError(MessagePrefix(source) + "$." + err);
  }
  return space;
}

SearchSpace LoadSearchSpaceFile(const std::string& path) {
  return SearchSpaceFromJson(ParseJsonStrict(ReadTextFile(path, "search-space file"), path), path);
}

nlohmann::json SearchSpaceToJson(const SearchSpace& space) {
  nlohmann::json dims = nlohmann::json::array();
  for (const SearchDimension& d : space.dimensions) {
    nlohmann::json e = {
        {"parameter", d.parameter}, {"lower", d.lower}, {"upper", d.upper}, {"log", d.log_scale}};
    if (d.channel >= 0) e["channels"] = nlohmann::json::array({kChannelNames[d.channel]});
    if (d.start) e["start"] = *d.start;
    dims.push_back(e);
  }
  return {{"schema", kSearchSpaceSchema},
          {"controller", ControllerName(space.controller)},
          {"dimensions", dims}};
}

std::string DefaultSearchSpaceName(ControllerKind kind) {
  return "optim/spaces/" + std::string(ControllerName(kind)) + ".json";
}

std::string DefaultSearchSpacePath(ControllerKind kind) {
  return (std::filesystem::path(ADRC_SOURCE_DIR) / DefaultSearchSpaceName(kind)).string();
}

}  // namespace adrc
