#pragma once
// Export of a tuned gain set ("adrc.gains/1") to deployment formats (docs/deployment.md):
//
//   json        the canonical gain set: every controller field explicit (GainSetToJson, plus
//               `feedforward`, which the canonical JSON omits when off), keys
//               sorted, 2-space indent; the input's provenance kept, plus provenance.export =
//               {tool, program, source, gains_hash}
//   cpp-header  a self-contained C++17 header for the runtime library (runtime/): the gains and
//               the nominal model as constexpr adrc_runtime::Gains / ModelParams, plus the
//               schema, a hash of the gain set, the controller name and the exporter's version
//   ros2-yaml   a ROS 2 parameter file, `<node>: ros__parameters: {flat names: values}`, every
//               parameter preceded by a comment with its meaning and unit (Ros2Parameters())
//   fis, fll    the fuzzy scheduler of ONE channel as a MATLAB .fis or fuzzylite .fll engine in
//               physical units (src/io/export/fuzzy_export.h); one file per channel
//
// The gain-set hash identifies the gains, not the file: FNV-1a 64 of the canonical controller
// JSON (ControllerToJson(...).dump(), compact, sorted keys), 16 lowercase hex digits; the
// provenance does not enter it, so re-exporting the json output keeps the hash.
//
// Numbers are written in the shortest form that reads back as exactly the same double
// (std::to_chars), always with a decimal point or exponent ("100.0", "1.0e-05") so that YAML
// and ROS 2 type them as doubles; +infinity (no torque limit) is `.inf` in YAML and
// std::numeric_limits<double>::infinity() in C++.
//
// Defined in gain_export.cc (formats, complete mode, hash, json, fis/fll), gain_export_cpp.cc
// and gain_export_ros2.cc; gain_export_shared.h holds the per-channel gain table they share.

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "src/io/inputs/gain_set_json.h"
#include "src/model/model_parameters.h"

namespace adrc {

enum class ExportFormat { kJson, kCppHeader, kRos2Yaml, kFis, kFll };
inline constexpr std::array<std::string_view, 5> kExportFormatNames = {"json", "cpp-header",
                                                                       "ros2-yaml", "fis", "fll"};
std::string_view ExportFormatName(ExportFormat format);
/// Returns false if `name` is not one of kExportFormatNames.
bool ParseExportFormat(std::string_view name, ExportFormat* format);

/// Strict "complete" reading for export: everything LoadGainSetFile checks (schema version,
/// types, ranges, unknown keys, finite numbers), and in addition every field of the gain set's
/// controller must be present (no defaults): name, sample_time, linearization.{dls_threshold,
/// dls_max_damping, torque_limit} and
///   fuzzy-adrc: adrc.eso.*, adrc.feedback.*, adrc.fuzzy.*, adrc.rules.{delta_b1, delta_b2}
///   adrc:       adrc.eso.*, adrc.feedback.*
///   ladrc:      ladrc.{omega_o, omega_c, b0}
///   ctc-pd:     ctc_pd.{kp, kd}
/// Throws InputError "<source>: <JSON path>: missing required key (…)" for the first missing
/// one (the message counts and lists all of them).
GainSet GainSetFromJsonComplete(const nlohmann::json& json, const std::string& source);
GainSet LoadGainSetFileComplete(const std::string& path);
/// The JSON paths (e.g. "$.controller.adrc.fuzzy.kb1") of the fields `kind` needs that `json`
/// (a whole gain-set document) lacks; a missing section is listed once, not per leaf.
std::vector<std::string> MissingControllerFields(const nlohmann::json& json, ControllerKind kind);

/// FNV-1a 64 of ControllerToJson(config).dump(), 16 lowercase hex digits.
std::string GainSetHash(const ControllerConfig& config);

struct GainExportOptions {
  std::string source;   ///< the gain-set file (for provenance and comments)
  ModelParams nominal;  ///< nominal model for cpp-header and ros2-yaml
  std::string nominal_source = "built-in defaults (the paper robot, src/model/model_parameters.h)";
  /// The torque limits the deployed controller clips to: the robot's (a gain set has none).
  std::array<double, 4> torque_limit = {
      std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
      std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  std::string torque_limit_source = "none given (no --scenario): the controller does not clip";
  std::string node_name = "adrc_controller";  ///< ros2-yaml: the node (may include a namespace)
  std::string cpp_namespace = "adrc_gains";   ///< cpp-header: namespace of the constants
};

/// Empty if `name` is a valid ROS 2 node name (optionally with namespace, e.g. "/robot/adrc"),
/// or a fully qualified name with the wildcards of ROS 2 parameter files: a token `*` (any one
/// token) or `**` (any number of tokens), e.g. "/**", "/**/adrc", "/robot/*"; otherwise what
/// is wrong.
std::string ValidateRos2NodeName(const std::string& name);
/// Empty if `name` is a valid C++ namespace name (identifiers joined by "::").
std::string ValidateCppNamespace(const std::string& name);

std::string ExportJson(const GainSet& gains, const GainExportOptions& options);
std::string ExportCppHeader(const GainSet& gains, const GainExportOptions& options);
std::string ExportRos2Yaml(const GainSet& gains, const GainExportOptions& options);
/// The fuzzy system of `channel` (0…3 = x_a, y_a, x_c, y_c) as FIS or FLL; the engine is named
/// "<controller>_<channel>" (e.g. "fuzzy_adrc_x_a").
std::string ExportFuzzyChannel(const GainSet& gains, int channel, ExportFormat format);

/// One ROS 2 parameter of the ros2-yaml export.
struct Ros2Parameter {
  enum class Type { kString, kBool, kDouble, kInteger, kDoubleArray, kIntegerArray, kStringArray };
  std::string name;  ///< flat dotted name, e.g. "adrc.eso.gamma1"
  Type type;
  std::string doc;                   ///< meaning and unit (the comment above it)
  std::vector<double> numbers;       ///< kDouble (1), kDoubleArray, kInteger(Array), kBool (0/1)
  std::vector<std::string> strings;  ///< kString (1), kStringArray
};
/// Every parameter of the ros2-yaml export, in file order (also the table of
/// docs/deployment.md).
std::vector<Ros2Parameter> Ros2Parameters(const GainSet& gains, const GainExportOptions& options);

}  // namespace adrc
