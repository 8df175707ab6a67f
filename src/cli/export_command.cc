#include "src/cli/export_command.h"

#include <cstdio>
#include <filesystem>
#include <utility>
#include <vector>

#include "src/cli/cli_common.h"
#include "src/common/atomic_file.h"
#include "src/common/input_error.h"
#include "src/io/gain_export.h"
#include "src/io/identification_json.h"
#include "src/io/scenario_json.h"
#include "src/model/mobile_manipulator.h"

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
                  "Take the nominal model (cpp-header, ros2-yaml) from this scenario's "
                  "nominal_model (default: the gain set's provenance.nominal_model, written by "
                  "adrc tune, else the built-in paper robot)");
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

}  // namespace

int RunExport(const ExportOptions& o) {
  ExportFormat format;
  if (!ParseExportFormat(o.format, &format)) {
    std::fprintf(stderr, "error: --format \"%s\": unknown format\n", o.format.c_str());
    return 1;
  }
  int channel = -1;  // all
  if (o.channel != "all") {
    for (int i = 0; i < 4; ++i) {
      if (o.channel == kChannelNames[i]) channel = i;
    }
    if (channel < 0) {
      throw InputError("--channel \"" + o.channel + "\": unknown channel; allowed: x_a, y_a, " +
                       "x_c, y_c, all");
    }
  }
  const bool fuzzy_format = format == ExportFormat::kFis || format == ExportFormat::kFll;
  if (!fuzzy_format && o.channel != "all") {
    std::fprintf(stderr, "error: --channel applies to the fis and fll formats only\n");
    return 1;
  }
  if (fuzzy_format && channel < 0 && !o.out) {
    std::fprintf(stderr,
                 "error: --format %s writes one file per channel: give --out PATH, or "
                 "--channel NAME to write one channel to stdout\n",
                 o.format.c_str());
    return 1;
  }

  const GainSet gains = LoadGainSetFileComplete(o.gains);
  GainExportOptions options;
  options.source = o.gains;
  options.node_name = o.node_name;
  options.cpp_namespace = o.cpp_namespace;
  if (!o.scenario && !o.model && gains.provenance.contains("nominal_model")) {
    // The model the gain set was tuned with (adrc tune writes it into the provenance).
    options.nominal = ModelFileFromJson(gains.provenance.at("nominal_model"),
                                        o.gains + " ($.provenance.nominal_model)");
    options.nominal_source =
        "the model the gains were tuned with ($.provenance.nominal_model of " + o.gains + ")";
  }
  if (o.scenario) {
    const Scenario s = LoadScenarioFile(*o.scenario);
    options.nominal = s.nominal;
    options.nominal_source =
        "nominal_model of " + *o.scenario + " (scenario hash " + ScenarioHash(s) + ")";
  }
  if (o.model) {
    options.nominal = LoadModelFile(*o.model);
    options.nominal_source = "model file " + *o.model;
  }

  // Everything is generated (and so checked) before anything is written.
  std::vector<std::pair<fs::path, std::string>> files;
  std::string text;
  switch (format) {
    case ExportFormat::kJson:
      text = ExportJson(gains, options);
      break;
    case ExportFormat::kCppHeader:
      text = ExportCppHeader(gains, options);
      break;
    case ExportFormat::kRos2Yaml:
      text = ExportRos2Yaml(gains, options);
      break;
    case ExportFormat::kFis:
    case ExportFormat::kFll:
      if (channel >= 0) {
        text = ExportFuzzyChannel(gains, channel, format);
      } else {
        for (int i = 0; i < 4; ++i) {
          files.emplace_back(WithSuffix(*o.out, kChannelNames[i]),
                             ExportFuzzyChannel(gains, i, format));
        }
      }
      break;
  }
  if (files.empty()) {
    if (!o.out) {
      std::fwrite(text.data(), 1, text.size(), stdout);
      return std::fflush(stdout) == 0 ? 0 : 4;
    }
    files.emplace_back(*o.out, std::move(text));
  }
  if (!o.force) {
    for (const auto& [path, content] : files) {
      std::error_code ec;
      if (fs::exists(fs::symlink_status(path, ec))) {
        throw InputError(path.string() + ": exists; not overwritten (pass --force to replace it)");
      }
    }
  }
  for (const auto& [path, content] : files) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
      throw InputError(path.string() + ": is a directory; --out needs a file path");
    }
  }
  for (const auto& [path, content] : files) {
    WriteFileAtomically(path, content);
    std::printf("wrote %s (%s, %s, gains hash %s)\n", path.c_str(), o.format.c_str(),
                std::string(ControllerName(gains.controller.kind)).c_str(),
                GainSetHash(gains.controller).c_str());
  }
  return 0;
}

}  // namespace adrc::cli
