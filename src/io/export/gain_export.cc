// The gain-set formats, the complete-mode reading, the gain-set hash, and the json and fuzzy
// (fis, fll) exports. The cpp-header export is in gain_export_cpp.cc, the ros2-yaml export in
// gain_export_ros2.cc.
#include "src/io/export/gain_export.h"

#include <utility>

#include "src/common/fnv1a.h"
#include "src/common/input_error.h"
#include "src/common/message_prefix.h"
#include "src/common/output_marker.h"
#include "src/io/export/fuzzy_export.h"
#include "src/io/export/gain_export_shared.h"
#include "src/io/inputs/controller_json.h"
#include "src/io/inputs/scenario_json.h"
#include "src/io/json/json_reader.h"
#include "src/io/json/json_writing.h"

namespace adrc {

namespace {

using nlohmann::json;

// Complete mode: the keys every controller kind needs, from the per-channel gain table.

struct FieldSpec {
  std::string key;
  std::vector<FieldSpec> children;  // empty: a leaf
};

FieldSpec Leaves(std::string key, const std::vector<std::string>& names) {
  FieldSpec spec{std::move(key), {}};
  for (const std::string& name : names) spec.children.push_back({name, {}});
  return spec;
}

// A section of the gain table as a FieldSpec ("eso": gamma1 … eta2).
FieldSpec SectionSpec(GainSection section) {
  return Leaves(std::string(SectionJson(section).key), gain_export::SectionFieldNames(section));
}

std::vector<FieldSpec> RequiredControllerFields(ControllerKind kind) {
  std::vector<FieldSpec> fields = {{"name", {}}};
  for (const std::string& name : gain_export::SectionFieldNames(GainSection::kTop)) {
    fields.push_back({name, {}});  // sample_time
  }
  fields.push_back(SectionSpec(GainSection::kLinearization));
  const FieldSpec eso = SectionSpec(GainSection::kEso);
  const FieldSpec feedback = SectionSpec(GainSection::kFeedback);
  switch (kind) {
    case ControllerKind::kFuzzyAdrc:
      fields.push_back({"adrc",
                        {eso, feedback, SectionSpec(GainSection::kFuzzy),
                         Leaves("rules", {"delta_b1", "delta_b2"})}});
      break;
    case ControllerKind::kAdrc:
      fields.push_back({"adrc", {eso, feedback}});
      break;
    case ControllerKind::kLadrc:
      fields.push_back(SectionSpec(GainSection::kLadrc));
      break;
    case ControllerKind::kCtcPd:
      fields.push_back(SectionSpec(GainSection::kCtcPd));
      break;
  }
  return fields;
}

void CollectMissing(const json& object, const std::string& path,
                    const std::vector<FieldSpec>& fields, std::vector<std::string>* missing) {
  for (const FieldSpec& f : fields) {
    const std::string child = JsonKeyPath(path, f.key);
    if (!object.is_object() || !object.contains(f.key)) {
      missing->push_back(child);
    } else if (!f.children.empty()) {
      CollectMissing(object.at(f.key), child, f.children, missing);
    }
  }
}

}  // namespace

std::string_view ExportFormatName(ExportFormat format) {
  return kExportFormatNames[static_cast<std::size_t>(format)];
}

bool ParseExportFormat(std::string_view name, ExportFormat* format) {
  for (std::size_t i = 0; i < kExportFormatNames.size(); ++i) {
    if (kExportFormatNames[i] == name) {
      *format = static_cast<ExportFormat>(i);
      return true;
    }
  }
  return false;
}

std::vector<std::string> MissingControllerFields(const json& j, ControllerKind kind) {
  std::vector<std::string> missing;
  if (!j.is_object() || !j.contains("controller")) return {"$.controller"};
  CollectMissing(j.at("controller"), "$.controller", RequiredControllerFields(kind), &missing);
  return missing;
}

GainSet GainSetFromJsonComplete(const json& j, const std::string& source) {
  GainSet g = GainSetFromJson(j, source);  // schema, types, ranges, unknown keys
  const std::vector<std::string> missing = MissingControllerFields(j, g.controller.kind);
  if (!missing.empty()) {
    std::string list;
    for (std::size_t i = 0; i < missing.size(); ++i) list += (i ? ", " : "") + missing[i];
    throw InputError(MessagePrefix(source) + missing[0] +
                     ": missing required key (adrc export needs every field of the \"" +
                     std::string(ControllerName(g.controller.kind)) +
                     "\" controller given explicitly, no defaults; " +
                     std::to_string(missing.size()) + " missing: " + list + ")");
  }
  return g;
}

GainSet LoadGainSetFileComplete(const std::string& path) {
  RequireCompleteOutput(path, "gain-set file");
  const std::string text = ReadTextFile(path, "gain-set file");
  return GainSetFromJsonComplete(ParseJsonStrict(text, path), path);
}

std::string GainSetHash(const ControllerConfig& config) {
  return Fnv1a64Hex(ControllerToJson(config).dump());
}

std::string ExportJson(const GainSet& gains, const GainExportOptions& options) {
  json j = GainSetToJson(gains);
  // Explicit even when off (the canonical controller JSON, and so the hash, omit it then).
  j["controller"]["feedforward"] = gains.controller.feedforward;
  j["provenance"]["export"] = {{"tool", "adrc export"},
                               {"program", ProgramInfoJson()},
                               {"source", options.source},
                               {"gains_hash", GainSetHash(gains.controller)}};
  return DumpJson(j);
}

std::string ExportFuzzyChannel(const GainSet& gains, int channel, ExportFormat format) {
  const ControllerConfig& c = gains.controller;
  if (c.kind != ControllerKind::kFuzzyAdrc) {
    throw InputError(MessagePrefix(gains.source) + "$.controller.name = \"" +
                     std::string(ControllerName(c.kind)) +
                     "\": the fis and fll formats export the fuzzy gain scheduler, which only "
                     "fuzzy-adrc has");
  }
  if (channel < 0 || channel > 3) throw InputError("channel index out of range");
  const std::string engine =
      std::string(ControllerName(c.kind)) + "_" + kChannelNames[static_cast<std::size_t>(channel)];
  const FuzzyChannelParams& params = c.adrc.fuzzy[static_cast<std::size_t>(channel)];
  if (format == ExportFormat::kFll) return FuzzySystemToFll(params, c.adrc.rules, engine);
  if (format == ExportFormat::kFis) return FuzzySystemToFis(params, c.adrc.rules, engine);
  throw InputError("ExportFuzzyChannel: format must be fis or fll");
}

}  // namespace adrc
