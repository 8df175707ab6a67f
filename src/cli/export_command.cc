#include "src/cli/export_command.h"

#include <cstdio>
#include <filesystem>
#include <utility>
#include <vector>

#include "src/cli/cli_common.h"
#include "src/common/atomic_file.h"
#include "src/common/input_error.h"
#include "src/io/export/gain_export.h"
#include "src/io/inputs/hardware_provenance.h"
#include "src/io/inputs/model_file_json.h"
#include "src/io/inputs/plant_hardware_json.h"
#include "src/io/inputs/scenario_json.h"
#include "src/model/mobile_manipulator.h"
#include "src/sim/controller_for_plant.h"

namespace adrc::cli {

namespace fs = std::filesystem;

void AddExportCommand(CLI::App& app, ExportOptions* o) {
  CLI::App* cmd = app.add_subcommand(
      "export",
      "Export a gain set to a deployment format: json, cpp-header, ros2-yaml, fis, fll "
      "(docs/deployment.md)");
  cmd->add_option("gains", o->gains, "Gain-set file (adrc.gains/1, e.g. out/tune/gains.json)")
      ->required();
  std::vector<std::string> formats(kExportFormatNames.begin(), kExportFormatNames.end());
  cmd->add_option("--format", o->format, "json | cpp-header | ros2-yaml | fis | fll")
      ->required()
      ->check(CLI::IsMember(formats));
  cmd->add_option("--out", o->out,
                  "Output file (default: stdout); fis/fll with all channels: one file per "
                  "channel, PATH's stem + _<channel>");
  cmd->add_flag("--force", o->force, "Replace existing output files");
  cmd->add_option("--scenario", o->scenario,
                  "The robot the gains are deployed on: its torque limits "
                  "(plant.actuators, which the controller clips to) and the nominal model "
                  "(cpp-header, ros2-yaml; default: the gain set's provenance.nominal_model, "
                  "written by adrc tune, else the built-in paper robot; without it the "
                  "torque limits come from the gain set's provenance.hardware, else the "
                  "controller has none)");
  AddModelOption(cmd, &o->model);
  cmd->add_option("--node-name", o->node_name, "ros2-yaml: the node the parameters are for")
      ->capture_default_str();
  cmd->add_option("--namespace", o->cpp_namespace, "cpp-header: C++ namespace of the constants")
      ->capture_default_str();
  cmd->add_option("--channel", o->channel, "fis/fll: x_a, y_a, x_c, y_c or all")
      ->capture_default_str();
}

namespace {

// PATH with "_<suffix>" inserted before the extension.
fs::path WithSuffix(const fs::path& path, const std::string& suffix) {
  fs::path out = path;
  out.replace_filename(path.stem().string() + "_" + suffix + path.extension().string());
  return out;
}

// The format and channel of an export, checked against each other. Returns a usage-error
// message ("" if fine); throws InputError for an unknown channel name.
struct ExportTarget {
  ExportFormat format = ExportFormat::kJson;
  int channel = -1;  ///< -1: every channel
};

std::string ParseExportTarget(const ExportOptions& o, ExportTarget* target) {
  if (!ParseExportFormat(o.format, &target->format)) {
    return "--format \"" + o.format + "\": unknown format";
  }
  if (o.channel != "all") {
    for (int i = 0; i < kChannels; ++i) {
      if (o.channel == kChannelNames[i]) target->channel = i;
    }
    if (target->channel < 0) {
      throw InputError("--channel \"" + o.channel + "\": unknown channel; allowed: x_a, y_a, " +
                       "x_c, y_c, all");
    }
  }
  const bool fuzzy_format =
      target->format == ExportFormat::kFis || target->format == ExportFormat::kFll;
  if (!fuzzy_format && o.channel != "all") {
    return "--channel applies to the fis and fll formats only";
  }
  if (fuzzy_format && target->channel < 0 && !o.out) {
    return "--format " + o.format +
           " writes one file per channel: give --out PATH, or --channel NAME to write one "
           "channel to stdout";
  }
  return "";
}

// The export options with the nominal model chosen by precedence: --model, then --scenario,
// then the gain set's provenance.nominal_model (adrc tune writes it), else the built-in robot;
// the torque limits from --scenario, else the gain set's provenance.hardware, else none.
GainExportOptions ExportOptionsFor(const ExportOptions& o, const GainSet& gains) {
  GainExportOptions options;
  options.source = o.gains;
  options.node_name = o.node_name;
  options.cpp_namespace = o.cpp_namespace;
  if (!o.scenario && !o.model && gains.provenance.contains("nominal_model")) {
    options.nominal = ModelFileFromJson(gains.provenance.at("nominal_model"),
                                        o.gains + " ($.provenance.nominal_model)");
    options.nominal_source =
        "the model the gains were tuned with ($.provenance.nominal_model of " + o.gains + ")";
  }
  if (const auto limits = o.scenario ? std::nullopt : ProvenanceTorqueLimits(gains)) {
    options.torque_limit = *limits;
    options.torque_limit_source =
        "the hardware the gains were tuned on ($.provenance.hardware of " + o.gains + ": " +
        ProvenanceHardwareSummary(gains) + ")";
  }
  if (o.scenario) {  // read (and so checked) even when --model wins
    const Scenario s = LoadScenarioFile(*o.scenario);
    options.torque_limit =
        ControllerForPlant(gains.controller, s.hardware).linearization.torque_limit;
    options.torque_limit_source =
        "$.plant.actuators of " + *o.scenario + " (" + HardwareSummary(s.hardware) + ")";
    options.nominal = s.nominal;
    options.nominal_source =
        "nominal_model of " + *o.scenario + " (scenario hash " + ScenarioHash(s) + ")";
  }
  if (o.model) {
    options.nominal = LoadModelFile(*o.model);
    options.nominal_source = "model file " + *o.model;
  }
  return options;
}

// Every file of the export, generated (and so checked) before anything is written. One entry
// with an empty path: the text for stdout.
std::vector<std::pair<fs::path, std::string>> RenderExport(const ExportOptions& o,
                                                           const ExportTarget& target,
                                                           const GainSet& gains) {
  const GainExportOptions options = ExportOptionsFor(o, gains);
  GainSet deployed = gains;  // with the robot's torque limits, for the runtime formats
  deployed.controller.linearization.torque_limit = options.torque_limit;
  const fs::path out = o.out ? fs::path(*o.out) : fs::path();
  switch (target.format) {
    case ExportFormat::kJson:
      return {{out, ExportJson(deployed, options)}};
    case ExportFormat::kCppHeader:
      return {{out, ExportCppHeader(deployed, options)}};
    case ExportFormat::kRos2Yaml:
      return {{out, ExportRos2Yaml(deployed, options)}};
    case ExportFormat::kFis:
    case ExportFormat::kFll:
      break;
  }
  if (target.channel >= 0)
    return {{out, ExportFuzzyChannel(deployed, target.channel, target.format)}};
  std::vector<std::pair<fs::path, std::string>> files;
  for (int i = 0; i < kChannels; ++i) {
    files.emplace_back(WithSuffix(out, kChannelNames[i]),
                       ExportFuzzyChannel(deployed, i, target.format));
  }
  return files;
}

// Refuses (InputError) targets that exist and are not regular files (directories, symlinks,
// devices, FIFOs, sockets: --force replaces only regular files), and, without --force, any
// target that exists.
void CheckExportTargets(const std::vector<std::pair<fs::path, std::string>>& files, bool force) {
  for (const auto& [path, content] : files) {
    std::error_code ec;
    const fs::file_status st = fs::symlink_status(path, ec);
    if (fs::is_directory(st)) {
      throw InputError(path.string() + ": is a directory; --out needs a file path");
    }
    if (fs::exists(st) && !fs::is_regular_file(st)) {
      throw InputError(path.string() + ": exists and is not a regular file (" +
                       (fs::is_symlink(st) ? "a symbolic link" : "a device, FIFO or socket") +
                       "); not replaced, even with --force: --out needs a regular file path");
    }
  }
  for (const auto& [path, content] : files) {
    std::error_code ec;
    if (!force && fs::exists(fs::symlink_status(path, ec))) {
      throw InputError(path.string() + ": exists; not overwritten (pass --force to replace it)");
    }
  }
}

}  // namespace

int RunExport(const ExportOptions& o) {
  ExportTarget target;
  if (const std::string usage = ParseExportTarget(o, &target); !usage.empty()) {
    std::fprintf(stderr, "error: %s\n", usage.c_str());
    return 1;
  }
  if (o.out) RequireNonEmptyPath(*o.out, "--out");
  const GainSet gains = LoadGainSetFileComplete(o.gains);
  const auto files = RenderExport(o, target, gains);
  if (!o.out) {
    const std::string& text = files.front().second;
    std::fwrite(text.data(), 1, text.size(), stdout);
    return std::fflush(stdout) == 0 ? 0 : 4;
  }
  CheckExportTargets(files, o.force);
  WriteFilesAtomically(files);  // the channels of one export: all or none
  for (const auto& [path, content] : files) {
    std::printf("wrote %s (%s, %s, gains hash %s)\n", path.c_str(), o.format.c_str(),
                std::string(ControllerName(gains.controller.kind)).c_str(),
                GainSetHash(gains.controller).c_str());
  }
  return 0;
}

}  // namespace adrc::cli
