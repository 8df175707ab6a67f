// The ros2-yaml export (Ros2Parameters, ExportRos2Yaml, ValidateRos2NodeName;
// src/io/export/gain_export.h): the parameter list built section by section (provenance, controller
// and linearization, the per-channel gains of the ADRC families, the rule tables, LADRC and
// CTC-PD, the nominal model), then written as one YAML file.

#include <cctype>
#include <cmath>
#include <sstream>

#include "adrc_runtime/gains.h"
#include "src/common/input_error.h"
#include "src/common/number_format.h"
#include "src/io/export/gain_export.h"
#include "src/io/export/gain_export_shared.h"
#include "src/model/model_parameter_table.h"

namespace adrc {

namespace {

using T = Ros2Parameter::Type;
using Parameters = std::vector<Ros2Parameter>;

void AddString(Parameters* p, const std::string& name, const std::string& doc,
               const std::string& value) {
  p->push_back({name, T::kString, doc, {}, {value}});
}
void AddDouble(Parameters* p, const std::string& name, const std::string& doc, double value) {
  p->push_back({name, T::kDouble, doc, {value}, {}});
}
void AddDoubleArray(Parameters* p, const std::string& name, const std::string& doc,
                    std::vector<double> values) {
  p->push_back({name, T::kDoubleArray, doc, std::move(values), {}});
}

std::vector<double> RuleValues(const FuzzyRuleTable& t) {
  std::vector<double> v;
  for (const auto& row : t) {
    for (int x : row) v.push_back(x);
  }
  return v;
}

// gain_set.*, runtime.api_version and the channel order.
void AddProvenance(Parameters* p, const ControllerConfig& c, const GainExportOptions& options) {
  AddString(p, "gain_set.schema", "format of the source gain set", kGainSetSchema);
  AddString(p, "gain_set.hash",
            "FNV-1a 64 of the canonical controller JSON: identifies these gains (not the file)",
            GainSetHash(c));
  AddString(p, "gain_set.source", "the gain-set file this was exported from", options.source);
  AddString(p, "gain_set.exporter", "program that wrote this file",
            gain_export::ProgramVersionText());
  p->push_back({"runtime.api_version",
                T::kInteger,
                "adrc_runtime API version these parameters are laid out for",
                {static_cast<double>(adrc_runtime::kApiVersion)},
                {}});
  p->push_back({"channels",
                T::kStringArray,
                "order of every per-channel array below (task coordinates)",
                {},
                {"x_a", "y_a", "x_c", "y_c"}});
}

// The global and per-actuator fields of `section` (gain_field_table.h), by their JSON path:
// "sample_time", "linearization.dls_threshold", "linearization.torque_limit" (an array).
void AddTableFields(Parameters* p, const ControllerConfig& c, GainSection section) {
  for (const GainField& field : kGainFields) {
    if (field.section != section) continue;
    if (field.layout() == GainLayout::kGlobal) {
      AddDouble(p, FieldPath(field), std::string(field.doc), FieldOf(field, c, 0));
    } else {
      AddDoubleArray(p, FieldPath(field), std::string(field.doc),
                     gain_export::FieldValues(field, c));
    }
  }
}

// controller, sample_time, feedforward and linearization.*.
void AddControllerAndLinearization(Parameters* p, const ControllerConfig& c) {
  AddString(p, "controller", "control law: fuzzy-adrc, adrc, ladrc or ctc-pd",
            std::string(ControllerName(c.kind)));
  AddTableFields(p, c, GainSection::kTop);  // sample_time
  p->push_back({"feedforward",
                T::kBool,
                "fuzzy-adrc, adrc: add the reference acceleration to u (our extension of eq. 12); "
                "ladrc and ctc-pd always do",
                {c.feedforward ? 1.0 : 0.0},
                {}});
  AddTableFields(p, c, GainSection::kLinearization);
}

// One array over the channels per row of the per-channel gain table whose section is (or is
// not, `under_adrc` = false) part of the "adrc" object: "adrc.eso.gamma1: [...]".
void AddChannelGains(Parameters* p, const ControllerConfig& c, bool under_adrc) {
  for (const GainField& field : kGainFields) {
    if (field.layout() != GainLayout::kPerChannel) continue;
    if (SectionJson(field.section).UnderAdrc() != under_adrc) continue;
    AddDoubleArray(p, FieldPath(field),
                   std::string(field.doc) + ", per channel [x_a, y_a, x_c, y_c]",
                   gain_export::FieldValues(field, c));
  }
}

void AddRuleTables(Parameters* p, const FuzzyRules& rules) {
  p->push_back({"adrc.rules.delta_b1",
                T::kIntegerArray,
                "delta b1 rule table, 49 entries row-major: row = e term, column = edot term, "
                "both NB..PB; entry = consequent -3 (NB) .. 3 (PB); shared by all channels",
                RuleValues(rules.delta_b1),
                {}});
  p->push_back({"adrc.rules.delta_b2",
                T::kIntegerArray,
                "delta b2 rule table, same layout",
                RuleValues(rules.delta_b2),
                {}});
}

// model.source, then one parameter per key of the model parameter table (an array for the
// per-actuator members).
void AddNominalModel(Parameters* p, const GainExportOptions& options) {
  const ModelParams& m = options.nominal;
  AddString(p, "model.source", "where the nominal model below comes from", options.nominal_source);
  AddString(p, "linearization.torque_limit_source",
            "where the torque limits come from (the robot's)", options.torque_limit_source);
  for (const auto& field : kModelParameters) {
    const ModelParameterInfo& info = field.info;
    if (!info.FirstOfKey()) continue;
    const std::string name = "model." + std::string(info.key);
    std::string doc = "[";
    doc.append(gain_export::UnitSpelling(info.unit, "*", "^2"))
        .append("] ")
        .append(info.description);
    if (info.IsComponent()) {
      AddDoubleArray(p, name, doc, {(m.*field.array).begin(), (m.*field.array).end()});
    } else {
      AddDouble(p, name, doc, m.*field.scalar);
    }
  }
}

std::string YamlDouble(double x) {
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  if (std::isnan(x)) return ".nan";
  return FormatNumberWithPoint(x);
}

// A double-quoted YAML scalar: control bytes as hex escapes.
std::string YamlString(const std::string& s) {
  return gain_export::Quoted(
      s, [](unsigned char byte) { return byte < 0x20; }, "\\x%02x");
}

// The parameter's value as YAML: a scalar, a flow list, or the integer tables 7 to a line.
// (The lists are streamed whole: `"[" + o.str()` trips GCC 12's false -Wrestrict.)
std::string YamlValue(const Ros2Parameter& p) {
  std::ostringstream o;
  switch (p.type) {
    case T::kString:
      return YamlString(p.strings.at(0));
    case T::kBool:
      return p.numbers.at(0) != 0.0 ? "true" : "false";
    case T::kDouble:
      return YamlDouble(p.numbers.at(0));
    case T::kInteger:
      return std::to_string(static_cast<long long>(p.numbers.at(0)));
    case T::kDoubleArray:
      o << "[";
      for (std::size_t i = 0; i < p.numbers.size(); ++i) {
        o << (i ? ", " : "") << YamlDouble(p.numbers[i]);
      }
      o << "]";
      break;
    case T::kIntegerArray:
      o << "[";
      for (std::size_t i = 0; i < p.numbers.size(); ++i) {
        if (i % 7 == 0) o << "\n      ";
        o << static_cast<long long>(p.numbers[i]) << (i + 1 < p.numbers.size() ? ", " : "");
      }
      o << "\n    ]";
      break;
    case T::kStringArray:
      o << "[";
      for (std::size_t i = 0; i < p.strings.size(); ++i) {
        o << (i ? ", " : "") << YamlString(p.strings[i]);
      }
      o << "]";
      break;
  }
  return o.str();
}

}  // namespace

std::string ValidateRos2NodeName(const std::string& name) {
  if (name.empty()) return "must not be empty";
  const bool wildcard = name.find('*') != std::string::npos;
  if (wildcard && name[0] != '/') {
    return "a name with wildcards must be fully qualified (start with '/'), as ROS 2 parameter "
           "files match them against the node's full name, e.g. /**/adrc";
  }
  std::size_t start = name[0] == '/' ? 1 : 0;
  if (start == name.size()) return "must name a node, not only the root namespace";
  while (start <= name.size()) {
    const std::size_t slash = name.find('/', start);
    const std::string token =
        name.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
    if (token.empty()) return "has an empty namespace token (\"//\" or a trailing \"/\")";
    const bool last = slash == std::string::npos;
    if (token == "**" || token == "*") {  // any tokens / one token (ROS 2 parameter files)
      if (last) break;
      start = slash + 1;
      continue;
    }
    if (!(std::isalpha(static_cast<unsigned char>(token[0])) || token[0] == '_'))
      return "token \"" + token + "\" must start with a letter or '_' (or be * or **)";
    for (const char c : token) {
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
        return "token \"" + token + "\" may contain only letters, digits and '_' (or be * or **)";
    }
    if (last) break;
    start = slash + 1;
  }
  return {};
}

std::vector<Ros2Parameter> Ros2Parameters(const GainSet& gains, const GainExportOptions& options) {
  const ControllerConfig& c = gains.controller;
  Parameters p;
  AddProvenance(&p, c, options);
  AddControllerAndLinearization(&p, c);
  AddChannelGains(&p, c, /*under_adrc=*/true);
  AddRuleTables(&p, c.adrc.rules);
  AddChannelGains(&p, c, /*under_adrc=*/false);
  AddNominalModel(&p, options);
  return p;
}

std::string ExportRos2Yaml(const GainSet& gains, const GainExportOptions& options) {
  if (const std::string err = ValidateRos2NodeName(options.node_name); !err.empty()) {
    throw InputError("--node-name \"" + options.node_name + "\": " + err);
  }
  std::ostringstream o;
  o << "# ROS 2 parameters of the adrc runtime controller (docs/deployment.md).\n"
    << "# " << gain_export::GeneratedBy("ros2-yaml") << "; do not edit, re-export.\n"
    << "# Gain set " << gain_export::OneLine(options.source) << ", controller "
    << ControllerName(gains.controller.kind) << ", hash " << GainSetHash(gains.controller) << ".\n"
    << "# Units SI; per-channel arrays in the order of `channels`.\n"
    << options.node_name << ":\n"
    << "  ros__parameters:\n";
  for (const Ros2Parameter& p : Ros2Parameters(gains, options)) {
    o << "    # " << gain_export::OneLine(p.doc) << "\n"
      << "    " << p.name << ": " << YamlValue(p) << "\n";
  }
  return o.str();
}

}  // namespace adrc
