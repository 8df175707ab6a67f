#include "src/io/gain_export.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sstream>

#include "adrc/version.h"
#include "adrc_runtime/gains.h"
#include "src/common/fnv1a.h"
#include "src/common/message_prefix.h"
#include "src/common/number_format.h"
#include "src/io/fuzzy_export.h"
#include "src/io/json_reader.h"
#include "src/io/run_result_json.h"
#include "src/io/scenario_json.h"
#include "src/model/mobile_manipulator.h"
#include "src/model/model_parameter_table.h"

namespace adrc {

namespace {

using nlohmann::json;

// Term names for comments (as kFuzzyTermNames in src/control/fuzzy_gain_scheduler.h).
constexpr std::array<const char*, 7> kFuzzyTermNamesForExport = {"NB", "NM", "NS", "ZO",
                                                                 "PS", "PM", "PB"};

// ---------------------------------------------------------------------------------------------
// Complete mode

struct FieldSpec {
  const char* key;
  std::vector<FieldSpec> children;  // empty: a leaf
};

std::vector<FieldSpec> RequiredControllerFields(ControllerKind kind) {
  std::vector<FieldSpec> fields = {
      {"name", {}},
      {"sample_time", {}},
      {"linearization", {{"dls_threshold", {}}, {"dls_max_damping", {}}, {"torque_limit", {}}}}};
  const FieldSpec eso{"eso",
                      {{"gamma1", {}}, {"gamma2", {}}, {"gamma3", {}}, {"eta1", {}}, {"eta2", {}}}};
  const FieldSpec feedback{
      "feedback",
      {{"b1", {}}, {"b2", {}}, {"theta1", {}}, {"delta1", {}}, {"theta2", {}}, {"delta2", {}}}};
  const FieldSpec fuzzy{"fuzzy",
                        {{"ke", {}},
                         {"kec", {}},
                         {"kb1", {}},
                         {"kb2", {}},
                         {"input_shape", {}},
                         {"output_shape", {}}}};
  const FieldSpec rules{"rules", {{"delta_b1", {}}, {"delta_b2", {}}}};
  switch (kind) {
    case ControllerKind::kFuzzyAdrc:
      fields.push_back({"adrc", {eso, feedback, fuzzy, rules}});
      break;
    case ControllerKind::kAdrc:
      fields.push_back({"adrc", {eso, feedback}});
      break;
    case ControllerKind::kLadrc:
      fields.push_back({"ladrc", {{"omega_o", {}}, {"omega_c", {}}, {"b0", {}}}});
      break;
    case ControllerKind::kCtcPd:
      fields.push_back({"ctc_pd", {{"kp", {}}, {"kd", {}}}});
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

// The table's ASCII unit ("kg m^2", "N m s/rad") with `product` between the factors and `square`
// for "^2": "kg·m²" in the C++ header, "kg*m^2" in the ROS 2 YAML.
std::string UnitSpelling(std::string_view unit, std::string_view product, std::string_view square) {
  std::string out;
  for (std::size_t i = 0; i < unit.size(); ++i) {
    if (unit[i] == ' ') {
      out += product;
    } else if (unit.substr(i, 2) == "^2") {
      out += square;
      ++i;
    } else {
      out += unit[i];
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Number formatting

// The C++ literal of a double (finite or +inf).
std::string CppDouble(double x) {
  if (std::isinf(x)) {
    return x > 0 ? "std::numeric_limits<double>::infinity()"
                 : "-std::numeric_limits<double>::infinity()";
  }
  return FormatNumberWithPoint(x);
}

std::string YamlDouble(double x) {
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  if (std::isnan(x)) return ".nan";
  return FormatNumberWithPoint(x);
}

std::string YamlString(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned char>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string CppString(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\%03o", static_cast<unsigned char>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// A comment line's text without line breaks.
std::string OneLine(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return s;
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

template <typename S>
std::vector<double> ChannelValues(const PerChannel<S>& channels, double S::*field) {
  std::vector<double> v;
  for (const S& s : channels) v.push_back(s.*field);
  return v;
}

std::vector<double> RuleValues(const FuzzyRuleTable& t) {
  std::vector<double> v;
  for (const auto& row : t) {
    for (int x : row) v.push_back(x);
  }
  return v;
}

std::string ProgramVersionText() {
  return std::string("adrc ") + kVersion + ", commit " + kGitCommit;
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
  const std::string text = ReadTextFile(path, "gain-set file");
  return GainSetFromJsonComplete(ParseJsonStrict(text, path), path);
}

std::string GainSetHash(const ControllerConfig& config) {
  return Fnv1a64Hex(ControllerToJson(config).dump());
}

std::string ValidateRos2NodeName(const std::string& name) {
  if (name == "/**") return {};
  if (name.empty()) return "must not be empty";
  std::size_t start = name[0] == '/' ? 1 : 0;
  if (start == name.size()) return "must name a node, not only the root namespace";
  while (start <= name.size()) {
    const std::size_t slash = name.find('/', start);
    const std::string token =
        name.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
    if (token.empty()) return "has an empty namespace token (\"//\" or a trailing \"/\")";
    if (!(std::isalpha(static_cast<unsigned char>(token[0])) || token[0] == '_'))
      return "token \"" + token + "\" must start with a letter or '_'";
    for (const char c : token) {
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
        return "token \"" + token + "\" may contain only letters, digits and '_'";
    }
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return {};
}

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

std::string ExportJson(const GainSet& gains, const GainExportOptions& options) {
  json j = GainSetToJson(gains);
  j["provenance"]["export"] = {{"tool", "adrc export"},
                               {"program", ProgramInfoJson()},
                               {"source", options.source},
                               {"gains_hash", GainSetHash(gains.controller)}};
  return DumpJson(j);
}

std::string ExportCppHeader(const GainSet& gains, const GainExportOptions& options) {
  if (const std::string err = ValidateCppNamespace(options.cpp_namespace); !err.empty()) {
    throw InputError("--namespace \"" + options.cpp_namespace + "\": " + err);
  }
  const ControllerConfig& c = gains.controller;
  const std::string hash = GainSetHash(c);
  const std::string name(ControllerName(c.kind));
  std::string guard = "ADRC_GAINS_";
  for (const char ch : options.cpp_namespace) {
    guard += ch == ':' ? '_' : static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  }
  guard += "_" + hash + "_H_";
  std::ostringstream o;
  o << "// Generated by `adrc export --format cpp-header` (" << ProgramVersionText()
    << "). Do not edit: re-export.\n"
    << "//\n"
    << "// Gain set:      " << OneLine(options.source.empty() ? "(stdin)" : options.source) << "\n"
    << "// Controller:    " << name << ", sample time " << FormatNumberWithPoint(c.sample_time)
    << " s\n"
    << "// Schema:        " << kGainSetSchema << "\n"
    << "// Gains hash:    " << hash << " (FNV-1a 64 of the canonical controller JSON)\n"
    << "// Nominal model: " << OneLine(options.nominal_source) << "\n"
    << "//\n"
    << "// C++17, needs only the runtime library's headers (runtime/include) on the include path:\n"
    << "//   #include \"adrc_runtime/controller.h\"\n"
    << "//   #include \"<this header>\"\n"
    << "//   adrc_runtime::Controller controller;\n"
    << "//   if (controller.Configure(" << options.cpp_namespace << "::kGains, "
    << options.cpp_namespace << "::kNominalModel) !=\n"
    << "//       adrc_runtime::Status::kOk) { /* refuse to start */ }\n"
    << "//   controller.Reset(first_measurement);\n"
    << "//   every period: torque = controller.Step(measurement, reference);\n"
    << "// Units: SI. Channels [x_a, y_a, x_c, y_c]; actuators [tau_l, tau_r, tau_1, tau_2].\n"
    << "#ifndef " << guard << "\n"
    << "#define " << guard << "\n\n"
    << "#include <limits>\n\n"
    << "#include \"adrc_runtime/gains.h\"\n\n"
    << "namespace " << options.cpp_namespace << " {\n\n"
    << "static_assert(adrc_runtime::kApiVersion == " << adrc_runtime::kApiVersion << ",\n"
    << "              \"this header was generated for adrc_runtime API version "
    << adrc_runtime::kApiVersion << "\");\n\n"
    << "inline constexpr int kRuntimeApiVersion = " << adrc_runtime::kApiVersion << ";\n"
    << "inline constexpr const char* kGainSetSchema = " << CppString(kGainSetSchema) << ";\n"
    << "inline constexpr const char* kGainSetHash = " << CppString(hash) << ";\n"
    << "inline constexpr const char* kControllerName = " << CppString(name) << ";\n"
    << "inline constexpr const char* kExporterVersion = " << CppString(kVersion) << ";\n"
    << "inline constexpr const char* kExporterCommit = " << CppString(kGitCommit) << ";\n\n"
    << "namespace detail {\n\n"
    << "constexpr adrc_runtime::Gains MakeGains() {\n"
    << "  adrc_runtime::Gains g{};\n"
    << "  g.kind = " << RuntimeKindName(c.kind) << ";\n"
    << "  g.sample_time = " << CppDouble(c.sample_time) << ";  // [s]\n"
    << "  g.linearization.dls_threshold = " << CppDouble(c.linearization.dls_threshold)
    << ";  // [m/rad]\n"
    << "  g.linearization.dls_max_damping = " << CppDouble(c.linearization.dls_max_damping)
    << ";  // [m/rad]\n";
  for (std::size_t i = 0; i < 4; ++i) {
    o << "  g.linearization.torque_limit[" << i
      << "] = " << CppDouble(c.linearization.torque_limit[i]) << ";  // [N·m]\n";
  }
  for (std::size_t i = 0; i < 4; ++i) {
    // (Built with append: `"[" + std::to_string(i)` trips GCC 12's false -Wrestrict.)
    const std::string ch = std::string("[").append(std::to_string(i)).append("]");
    const EsoGains& e = c.adrc.eso[i];
    const NonlinearFeedbackGains& f = c.adrc.feedback[i];
    const FuzzyChannelParams& z = c.adrc.fuzzy[i];
    o << "  // channel " << i << " (" << kChannelNames[i] << ")\n"
      << "  g.eso" << ch << ".gamma1 = " << CppDouble(e.gamma1) << ";\n"
      << "  g.eso" << ch << ".gamma2 = " << CppDouble(e.gamma2) << ";\n"
      << "  g.eso" << ch << ".gamma3 = " << CppDouble(e.gamma3) << ";\n"
      << "  g.eso" << ch << ".eta1 = " << CppDouble(e.eta1) << ";\n"
      << "  g.eso" << ch << ".eta2 = " << CppDouble(e.eta2) << ";\n"
      << "  g.feedback" << ch << ".b1 = " << CppDouble(f.b1) << ";\n"
      << "  g.feedback" << ch << ".b2 = " << CppDouble(f.b2) << ";\n"
      << "  g.feedback" << ch << ".theta1 = " << CppDouble(f.theta1) << ";\n"
      << "  g.feedback" << ch << ".delta1 = " << CppDouble(f.delta1) << ";\n"
      << "  g.feedback" << ch << ".theta2 = " << CppDouble(f.theta2) << ";\n"
      << "  g.feedback" << ch << ".delta2 = " << CppDouble(f.delta2) << ";\n"
      << "  g.fuzzy" << ch << ".ke = " << CppDouble(z.ke) << ";\n"
      << "  g.fuzzy" << ch << ".kec = " << CppDouble(z.kec) << ";\n"
      << "  g.fuzzy" << ch << ".kb1 = " << CppDouble(z.kb1) << ";\n"
      << "  g.fuzzy" << ch << ".kb2 = " << CppDouble(z.kb2) << ";\n"
      << "  g.fuzzy" << ch << ".input_shape = " << CppDouble(z.input_shape) << ";\n"
      << "  g.fuzzy" << ch << ".output_shape = " << CppDouble(z.output_shape) << ";\n"
      << "  g.ladrc" << ch << ".omega_o = " << CppDouble(c.ladrc[i].omega_o) << ";\n"
      << "  g.ladrc" << ch << ".omega_c = " << CppDouble(c.ladrc[i].omega_c) << ";\n"
      << "  g.ladrc" << ch << ".b0 = " << CppDouble(c.ladrc[i].b0) << ";\n"
      << "  g.ctc_pd" << ch << ".kp = " << CppDouble(c.ctc_pd[i].kp) << ";\n"
      << "  g.ctc_pd" << ch << ".kd = " << CppDouble(c.ctc_pd[i].kd) << ";\n";
  }
  o << "  // Rule tables: rows e = NB..PB, columns edot = NB..PB, entries -3 (NB) .. 3 (PB).\n"
    << "  g.rules_delta_b1 = " << RuleTableCpp(c.adrc.rules.delta_b1, "  ") << ";\n"
    << "  g.rules_delta_b2 = " << RuleTableCpp(c.adrc.rules.delta_b2, "  ") << ";\n"
    << "  return g;\n"
    << "}\n\n";
  const ModelParams& m = options.nominal;
  o << "constexpr adrc_runtime::ModelParams MakeNominalModel() {\n"
    << "  adrc_runtime::ModelParams m{};\n";
  for (const auto& field : kModelParameters) {
    const ModelParameterInfo& info = field.info;
    o << "  m." << info.key;
    if (info.IsComponent()) o << "[" << info.component << "]";
    o << " = " << CppDouble(field.Of(m)) << ";  // [" << UnitSpelling(info.unit, "·", "²") << "]\n";
  }
  o << "  return m;\n"
    << "}\n\n"
    << "}  // namespace detail\n\n"
    << "/// The gain set, ready for adrc_runtime::Controller::Configure().\n"
    << "inline constexpr adrc_runtime::Gains kGains = detail::MakeGains();\n"
    << "/// The controller's nominal model.\n"
    << "inline constexpr adrc_runtime::ModelParams kNominalModel = detail::MakeNominalModel();\n\n"
    << "}  // namespace " << options.cpp_namespace << "\n\n"
    << "#endif  // " << guard << "\n";
  return o.str();
}

std::vector<Ros2Parameter> Ros2Parameters(const GainSet& gains, const GainExportOptions& options) {
  using T = Ros2Parameter::Type;
  const ControllerConfig& c = gains.controller;
  const ModelParams& m = options.nominal;
  const std::string per_channel = ", per channel [x_a, y_a, x_c, y_c]";
  std::vector<Ros2Parameter> p;
  auto str = [&](const std::string& name, const std::string& doc, const std::string& value) {
    p.push_back({name, T::kString, doc, {}, {value}});
  };
  auto num = [&](const std::string& name, const std::string& doc, double value) {
    p.push_back({name, T::kDouble, doc, {value}, {}});
  };
  auto arr = [&](const std::string& name, const std::string& doc, std::vector<double> values) {
    p.push_back({name, T::kDoubleArray, doc, std::move(values), {}});
  };
  str("gain_set.schema", "format of the source gain set", kGainSetSchema);
  str("gain_set.hash",
      "FNV-1a 64 of the canonical controller JSON: identifies these gains (not the file)",
      GainSetHash(c));
  str("gain_set.source", "the gain-set file this was exported from", options.source);
  str("gain_set.exporter", "program that wrote this file", ProgramVersionText());
  p.push_back({"runtime.api_version",
               T::kInteger,
               "adrc_runtime API version these parameters are laid out for",
               {static_cast<double>(adrc_runtime::kApiVersion)},
               {}});
  p.push_back({"channels",
               T::kStringArray,
               "order of every per-channel array below (task coordinates)",
               {},
               {"x_a", "y_a", "x_c", "y_c"}});
  str("controller", "control law: fuzzy-adrc, adrc, ladrc or ctc-pd",
      std::string(ControllerName(c.kind)));
  num("sample_time", "[s] control period h (call the controller every h)", c.sample_time);
  num("linearization.dls_threshold",
      "[m/rad] epsilon: damped least squares below this smallest singular value of J",
      c.linearization.dls_threshold);
  num("linearization.dls_max_damping", "[m/rad] lambda_max: damping at sigma_min(J) = 0",
      c.linearization.dls_max_damping);
  arr("linearization.torque_limit",
      "[N*m] |tau_i| limit for [tau_l, tau_r, tau_1, tau_2]; .inf = no limit",
      {c.linearization.torque_limit.begin(), c.linearization.torque_limit.end()});
  const auto& e = c.adrc.eso;
  arr("adrc.eso.gamma1", "[1/s] ESO gain gamma1 (eq. 11)" + per_channel,
      ChannelValues(e, &EsoGains::gamma1));
  arr("adrc.eso.gamma2", "[1/s] ESO gain gamma2" + per_channel,
      ChannelValues(e, &EsoGains::gamma2));
  arr("adrc.eso.gamma3", "[1/s^2] ESO gain gamma3" + per_channel,
      ChannelValues(e, &EsoGains::gamma3));
  arr("adrc.eso.eta1", "[1/s] ESO gain eta1" + per_channel, ChannelValues(e, &EsoGains::eta1));
  arr("adrc.eso.eta2", "[-] ESO gain eta2" + per_channel, ChannelValues(e, &EsoGains::eta2));
  const auto& f = c.adrc.feedback;
  using F = NonlinearFeedbackGains;
  arr("adrc.feedback.b1", "b'1, proportional gain of the NLSEF (eq. 12)" + per_channel,
      ChannelValues(f, &F::b1));
  arr("adrc.feedback.b2", "b'2, derivative gain of the NLSEF" + per_channel,
      ChannelValues(f, &F::b2));
  arr("adrc.feedback.theta1", "[-] fal exponent of e1, in (0, 1)" + per_channel,
      ChannelValues(f, &F::theta1));
  arr("adrc.feedback.delta1", "[m] fal linear zone of e1" + per_channel,
      ChannelValues(f, &F::delta1));
  arr("adrc.feedback.theta2", "[-] fal exponent of e2, in (0, 1)" + per_channel,
      ChannelValues(f, &F::theta2));
  arr("adrc.feedback.delta2", "[m/s] fal linear zone of e2" + per_channel,
      ChannelValues(f, &F::delta2));
  const auto& z = c.adrc.fuzzy;
  using Z = FuzzyChannelParams;
  arr("adrc.fuzzy.ke", "[1/m] fuzzy input scale of e1 (eq. 14)" + per_channel,
      ChannelValues(z, &Z::ke));
  arr("adrc.fuzzy.kec", "[s/m] fuzzy input scale of e2" + per_channel, ChannelValues(z, &Z::kec));
  arr("adrc.fuzzy.kb1", "output scale of delta b1 (same unit as b1)" + per_channel,
      ChannelValues(z, &Z::kb1));
  arr("adrc.fuzzy.kb2", "output scale of delta b2 (same unit as b2)" + per_channel,
      ChannelValues(z, &Z::kb2));
  arr("adrc.fuzzy.input_shape", "[-] alpha: input term centres sgn(j)(|j|/3)^alpha" + per_channel,
      ChannelValues(z, &Z::input_shape));
  arr("adrc.fuzzy.output_shape", "[-] beta: output singletons sgn(m)(|m|/3)^beta" + per_channel,
      ChannelValues(z, &Z::output_shape));
  p.push_back({"adrc.rules.delta_b1",
               T::kIntegerArray,
               "delta b1 rule table, 49 entries row-major: row = e term, column = edot term, "
               "both NB..PB; entry = consequent -3 (NB) .. 3 (PB); shared by all channels",
               RuleValues(c.adrc.rules.delta_b1),
               {}});
  p.push_back({"adrc.rules.delta_b2",
               T::kIntegerArray,
               "delta b2 rule table, same layout",
               RuleValues(c.adrc.rules.delta_b2),
               {}});
  arr("ladrc.omega_o", "[rad/s] LADRC observer bandwidth" + per_channel,
      ChannelValues(c.ladrc, &LadrcChannelGains::omega_o));
  arr("ladrc.omega_c", "[rad/s] LADRC controller bandwidth" + per_channel,
      ChannelValues(c.ladrc, &LadrcChannelGains::omega_c));
  arr("ladrc.b0", "[-] LADRC input gain estimate" + per_channel,
      ChannelValues(c.ladrc, &LadrcChannelGains::b0));
  arr("ctc_pd.kp", "[1/s^2] computed-torque proportional gain" + per_channel,
      ChannelValues(c.ctc_pd, &CtcPdChannelGains::kp));
  arr("ctc_pd.kd", "[1/s] computed-torque derivative gain" + per_channel,
      ChannelValues(c.ctc_pd, &CtcPdChannelGains::kd));
  str("model.source", "where the nominal model below comes from", options.nominal_source);
  for (const auto& field : kModelParameters) {
    const ModelParameterInfo& info = field.info;
    if (!info.FirstOfKey()) continue;
    const std::string name = "model." + std::string(info.key);
    std::string doc = "[";
    doc.append(UnitSpelling(info.unit, "*", "^2")).append("] ").append(info.description);
    if (info.IsComponent()) {
      arr(name, doc, {(m.*field.array).begin(), (m.*field.array).end()});
    } else {
      num(name, doc, m.*field.scalar);
    }
  }
  return p;
}

std::string ExportRos2Yaml(const GainSet& gains, const GainExportOptions& options) {
  if (const std::string err = ValidateRos2NodeName(options.node_name); !err.empty()) {
    throw InputError("--node-name \"" + options.node_name + "\": " + err);
  }
  const std::vector<Ros2Parameter> params = Ros2Parameters(gains, options);
  std::ostringstream o;
  o << "# ROS 2 parameters of the adrc runtime controller (docs/deployment.md).\n"
    << "# Generated by `adrc export --format ros2-yaml` (" << ProgramVersionText()
    << "); do not edit, re-export.\n"
    << "# Gain set " << OneLine(options.source) << ", controller "
    << ControllerName(gains.controller.kind) << ", hash " << GainSetHash(gains.controller) << ".\n"
    << "# Units SI; per-channel arrays in the order of `channels`.\n"
    << options.node_name << ":\n"
    << "  ros__parameters:\n";
  for (const Ros2Parameter& p : params) {
    o << "    # " << OneLine(p.doc) << "\n";
    o << "    " << p.name << ": ";
    using T = Ros2Parameter::Type;
    switch (p.type) {
      case T::kString:
        o << YamlString(p.strings.at(0));
        break;
      case T::kDouble:
        o << YamlDouble(p.numbers.at(0));
        break;
      case T::kInteger:
        o << static_cast<long long>(p.numbers.at(0));
        break;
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
    o << "\n";
  }
  return o.str();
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
