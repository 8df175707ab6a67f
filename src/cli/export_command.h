#pragma once
// `adrc export GAINS.json --format FORMAT [--out PATH] [--force] [--scenario FILE] [--model FILE]
//              [--node-name NAME] [--namespace NS] [--channel NAME|all]`
// Writes a tuned gain set (adrc.gains/1) in a deployment format (docs/deployment.md):
//   json        the canonical gain set (every field, schema, provenance + export record)
//   cpp-header  constexpr gains and nominal model for the runtime library (runtime/)
//   ros2-yaml   a ROS 2 parameter file `NAME: ros__parameters: …` (--node-name)
//   fis, fll    the fuzzy gain scheduler of fuzzy-adrc, one engine per channel
// The gain file is read in strict "complete" mode: besides the usual checks (schema version,
// types, ranges, unknown keys, finite numbers) every field of its controller must be given.
// Without --out the result goes to stdout (fis/fll then need --channel NAME). With --out the
// file is written atomically and an existing file is never replaced unless --force is given;
// fis/fll with all channels write PATH's stem + "_<channel>" + extension per channel (e.g.
// out/g.fll → out/g_x_a.fll, out/g_y_a.fll, out/g_x_c.fll, out/g_y_c.fll), after checking
// that none exists. --scenario takes the nominal model (cpp-header, ros2-yaml) from a scenario
// file's nominal_model, --model from a model file (identified.json of adrc identify, or an
// adrc.model/1 file; it wins over --scenario); default: the model the gains were tuned with
// (provenance.nominal_model, written by adrc tune), else the built-in paper robot.
// Exit codes: 0 written; 1 usage error; 2 bad input (gain file, scenario, option value) or an
// output file that exists without --force.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace adrc::cli {

struct ExportOptions {
  std::string gains;
  std::string format;
  std::optional<std::string> out;
  bool force = false;
  std::optional<std::string> scenario;
  std::optional<std::string> model;
  std::string node_name = "adrc_controller";
  std::string cpp_namespace = "adrc_gains";
  std::string channel = "all";
};

void AddExportCommand(CLI::App& app, ExportOptions* options);
/// Returns the process exit code; throws InputError for bad input (exit code 2 in main).
int RunExport(const ExportOptions& options);

}  // namespace adrc::cli
