// The cpp-header export (ExportCppHeader, ValidateCppNamespace; src/io/export/gain_export.h): a
// self-contained C++17 header for the runtime library, written section by section: the comment
// block, the include guard and constants, MakeGains() (linearization, the per-channel gains of
// every controller family, the rule tables), MakeNominalModel() and the public constants.

#include <cctype>
#include <cmath>
#include <ostream>
#include <sstream>

#include "adrc/version.h"
#include "adrc_runtime/gains.h"
#include "src/common/input_error.h"
#include "src/common/number_format.h"
#include "src/io/export/gain_export.h"
#include "src/io/export/gain_export_shared.h"
#include "src/model/model_parameter_table.h"

namespace adrc {

namespace {

using gain_export::OneLine;

// Term names for comments (as kFuzzyTermNames in src/control/fuzzy_gain_scheduler.h).
constexpr std::array<const char*, 7> kFuzzyTermNamesForExport = {"NB", "NM", "NS", "ZO",
                                                                 "PS", "PM", "PB"};

// The C++ literal of a double (finite or +inf).
std::string CppDouble(double x) {
  if (std::isinf(x)) {
    return x > 0 ? "std::numeric_limits<double>::infinity()"
                 : "-std::numeric_limits<double>::infinity()";
  }
  return FormatNumberWithPoint(x);
}

// A C++ string literal: control and non-ASCII bytes as octal escapes.
std::string CppString(const std::string& s) {
  return gain_export::Quoted(
      s, [](unsigned char byte) { return byte < 0x20 || byte >= 0x7f; }, "\\%03o");
}

const char* RuntimeKindName(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::kFuzzyAdrc:
      return "adrc_runtime::ControllerKind::kFuzzyAdrc";
    case ControllerKind::kAdrc:
      return "adrc_runtime::ControllerKind::kAdrc";
    case ControllerKind::kLadrc:
      return "adrc_runtime::ControllerKind::kLadrc";
    case ControllerKind::kCtcPd:
      return "adrc_runtime::ControllerKind::kCtcPd";
  }
  return "";
}

std::string RuleTableCpp(const FuzzyRuleTable& t, const std::string& indent) {
  std::string s = "{{\n";
  for (std::size_t i = 0; i < 7; ++i) {
    s += indent + "    {{";
    for (std::size_t k = 0; k < 7; ++k) s += (k ? ", " : "") + std::to_string(t[i][k]);
    s += "}},  // e = " + std::string(kFuzzyTermNamesForExport[i]) + "\n";
  }
  return s + indent + "}}";
}

// ADRC_GAINS_<NAMESPACE, '::' as '__'>_<hash>_H_
std::string IncludeGuard(const std::string& cpp_namespace, const std::string& hash) {
  std::string guard = "ADRC_GAINS_";
  for (const char ch : cpp_namespace) {
    guard += ch == ':' ? '_' : static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  }
  return guard + "_" + hash + "_H_";
}

// What the header holds and how to use it.
void WriteHeaderComment(std::ostream& o, const ControllerConfig& c, const std::string& hash,
                        const GainExportOptions& options) {
  const std::string& ns = options.cpp_namespace;
  o << "// " << gain_export::GeneratedBy("cpp-header") << ". Do not edit: re-export.\n"
    << "//\n"
    << "// Gain set:      " << OneLine(options.source.empty() ? "(stdin)" : options.source) << "\n"
    << "// Controller:    " << ControllerName(c.kind) << ", sample time "
    << FormatNumberWithPoint(c.sample_time) << " s\n"
    << "// Schema:        " << kGainSetSchema << "\n"
    << "// Gains hash:    " << hash << " (FNV-1a 64 of the canonical controller JSON)\n"
    << "// Nominal model: " << OneLine(options.nominal_source) << "\n"
    << "// Torque limits: " << OneLine(options.torque_limit_source) << "\n"
    << "//\n"
    << "// C++17, needs only the runtime library's headers (runtime/include) on the include path:\n"
    << "//   #include \"adrc_runtime/controller.h\"\n"
    << "//   #include \"<this header>\"\n"
    << "//   adrc_runtime::Controller controller;\n"
    << "//   if (controller.Configure(" << ns << "::kGains, " << ns << "::kNominalModel) !=\n"
    << "//       adrc_runtime::Status::kOk) { /* refuse to start */ }\n"
    << "//   controller.Reset(first_measurement);\n"
    << "//   every period: torque = controller.Step(measurement, reference);\n"
    << "// Units: SI. Channels [x_a, y_a, x_c, y_c]; actuators [tau_l, tau_r, tau_1, tau_2].\n";
}

// The include guard, the includes, the namespace and the identifying constants.
void WriteOpening(std::ostream& o, const std::string& guard, const ControllerConfig& c,
                  const std::string& hash, const std::string& cpp_namespace) {
  o << "#ifndef " << guard << "\n"
    << "#define " << guard << "\n\n"
    << "#include <limits>\n\n"
    << "#include \"adrc_runtime/gains.h\"\n\n"
    << "namespace " << cpp_namespace << " {\n\n"
    << "static_assert(adrc_runtime::kApiVersion == " << adrc_runtime::kApiVersion << ",\n"
    << "              \"this header was generated for adrc_runtime API version "
    << adrc_runtime::kApiVersion << "\");\n\n"
    << "inline constexpr int kRuntimeApiVersion = " << adrc_runtime::kApiVersion << ";\n"
    << "inline constexpr const char* kGainSetSchema = " << CppString(kGainSetSchema) << ";\n"
    << "inline constexpr const char* kGainSetHash = " << CppString(hash) << ";\n"
    << "inline constexpr const char* kControllerName = "
    << CppString(std::string(ControllerName(c.kind))) << ";\n"
    << "inline constexpr const char* kExporterVersion = " << CppString(kVersion) << ";\n"
    << "inline constexpr const char* kExporterCommit = " << CppString(kGitCommit) << ";\n\n";
}

// One assignment per value of the table's global and per-actuator fields, with the unit:
// "g.sample_time = …;  // [s]", "g.linearization.torque_limit[0] = …;  // [N·m]"; the
// feed-forward flag after the top-level fields.
void WriteLinearization(std::ostream& o, const ControllerConfig& c) {
  for (const GainSection section : {GainSection::kTop, GainSection::kLinearization}) {
    for (const GainField& field : kGainFields) {
      if (field.section != section) continue;
      const std::string member = section == GainSection::kTop
                                     ? std::string(field.name)
                                     : std::string(adrc_runtime::GainSectionMember(section)) + "." +
                                           std::string(field.name);
      for (int i = 0; i < field.size(); ++i) {
        o << "  g." << member;
        if (field.layout() == GainLayout::kPerActuator) o << "[" << i << "]";
        o << " = " << CppDouble(FieldOf(field, c, static_cast<std::size_t>(i))) << ";  // ["
          << gain_export::UnitSpelling(field.unit, "·", "²") << "]\n";
      }
    }
    if (section == GainSection::kTop) {
      o << "  g.feedforward = " << (c.feedforward ? "true" : "false")
        << ";  // fuzzy-adrc, adrc: + Xdd_d in u (our extension of eq. 12)\n";
    }
  }
}

// Per channel, every field of the per-channel gain table: "g.eso[0].gamma1 = …;".
void WriteChannelGains(std::ostream& o, const ControllerConfig& c) {
  for (std::size_t i = 0; i < 4; ++i) {
    o << "  // channel " << i << " (" << kChannelNames[i] << ")\n";
    for (const GainField& field : kGainFields) {
      if (field.layout() != GainLayout::kPerChannel) continue;
      o << "  g." << adrc_runtime::GainSectionMember(field.section) << "[" << i << "]."
        << field.name << " = " << CppDouble(FieldOf(field, c, i)) << ";\n";
    }
  }
}

void WriteMakeGains(std::ostream& o, const ControllerConfig& c) {
  o << "constexpr adrc_runtime::Gains MakeGains() {\n"
    << "  adrc_runtime::Gains g{};\n"
    << "  g.kind = " << RuntimeKindName(c.kind) << ";\n";
  WriteLinearization(o, c);
  WriteChannelGains(o, c);
  o << "  // Rule tables: rows e = NB..PB, columns edot = NB..PB, entries -3 (NB) .. 3 (PB).\n"
    << "  g.rules_delta_b1 = " << RuleTableCpp(c.adrc.rules.delta_b1, "  ") << ";\n"
    << "  g.rules_delta_b2 = " << RuleTableCpp(c.adrc.rules.delta_b2, "  ") << ";\n"
    << "  return g;\n"
    << "}\n\n";
}

// One assignment per row of the model parameter table: "m.viscous[0] = …;  // [N·m·s/rad]".
void WriteMakeNominalModel(std::ostream& o, const ModelParams& m) {
  o << "constexpr adrc_runtime::ModelParams MakeNominalModel() {\n"
    << "  adrc_runtime::ModelParams m{};\n";
  for (const auto& field : kModelParameters) {
    const ModelParameterInfo& info = field.info;
    o << "  m." << info.key;
    if (info.IsComponent()) o << "[" << info.component << "]";
    o << " = " << CppDouble(field.Of(m)) << ";  // ["
      << gain_export::UnitSpelling(info.unit, "·", "²") << "]\n";
  }
  o << "  return m;\n"
    << "}\n\n";
}

void WriteClosing(std::ostream& o, const std::string& guard, const std::string& cpp_namespace) {
  o << "/// The gain set, ready for adrc_runtime::Controller::Configure().\n"
    << "inline constexpr adrc_runtime::Gains kGains = detail::MakeGains();\n"
    << "/// The controller's nominal model.\n"
    << "inline constexpr adrc_runtime::ModelParams kNominalModel = detail::MakeNominalModel();\n\n"
    << "}  // namespace " << cpp_namespace << "\n\n"
    << "#endif  // " << guard << "\n";
}

}  // namespace

std::string ValidateCppNamespace(const std::string& name) {
  if (name.empty()) return "must not be empty";
  std::size_t start = 0;
  while (true) {
    const std::size_t sep = name.find("::", start);
    const std::string id =
        name.substr(start, sep == std::string::npos ? std::string::npos : sep - start);
    if (id.empty() || !(std::isalpha(static_cast<unsigned char>(id[0])) || id[0] == '_'))
      return "\"" + id + "\" is not a C++ identifier";
    for (const char c : id) {
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
        return "\"" + id + "\" is not a C++ identifier";
    }
    if (id.find("__") != std::string::npos ||
        (id.size() > 1 && id[0] == '_' && std::isupper(static_cast<unsigned char>(id[1]))))
      return "\"" + id + "\" is reserved for the implementation";
    if (sep == std::string::npos) break;
    start = sep + 2;
  }
  return {};
}

std::string ExportCppHeader(const GainSet& gains, const GainExportOptions& options) {
  if (const std::string err = ValidateCppNamespace(options.cpp_namespace); !err.empty()) {
    throw InputError("--namespace \"" + options.cpp_namespace + "\": " + err);
  }
  const ControllerConfig& c = gains.controller;
  const std::string hash = GainSetHash(c);
  const std::string guard = IncludeGuard(options.cpp_namespace, hash);
  std::ostringstream o;
  WriteHeaderComment(o, c, hash, options);
  WriteOpening(o, guard, c, hash, options.cpp_namespace);
  o << "namespace detail {\n\n";
  WriteMakeGains(o, c);
  WriteMakeNominalModel(o, options.nominal);
  o << "}  // namespace detail\n\n";
  WriteClosing(o, guard, options.cpp_namespace);
  return o.str();
}

}  // namespace adrc
