#pragma once
// Pieces shared by the subcommands: loading a scenario with command-line overrides, parsing
// controller lists, decimated traces, and the output directory.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "src/sim/closed_loop_simulator.h"

namespace adrc::cli {

/// Loads and validates a scenario file; `controller` (if given) replaces its controller kind,
/// `gains` (a gain-set file, if given) its whole controller configuration (refused when made for
/// another controller than `controller`). The scenario is validated once, by its loader; a
/// replaced controller is checked against it (ValidateScenarioController). A gain set tuned on
/// other hardware prints one warning line (WarnIfTunedOnOtherHardware). Throws InputError.
Scenario LoadScenarioForRun(const std::string& path, const std::optional<std::string>& controller,
                            const std::optional<std::string>& gains = std::nullopt);

/// Replaces the controller's nominal model (scenario.nominal) by a model file (an identified.json
/// from `adrc identify`, or an adrc.model/1 file), which its reader validates; a valid scenario
/// stays valid. Throws InputError.
void ApplyModelFile(const std::string& path, Scenario* scenario);

/// Validator for seed options (std::uint64_t): refuses a minus sign, which the conversion would
/// otherwise wrap around to a huge seed, and integers above 2^64 - 1, which it would clamp.
CLI::Validator SeedValidator();

/// Refuses (InputError) an empty path given to `option`: "" would silently mean the current
/// directory.
void RequireNonEmptyPath(const std::string& path, const std::string& option);

/// Before any work: creates the output directory `out` (given as `option`) and checks that a file
/// can be written in it; throws InputError naming the directory otherwise (and for "").
void PrepareOutputDirectory(const std::string& out, const std::string& option = "--out");

/// Before any work, after every other check: for an output file `path` given as `option`,
/// refuses an existing target that is not a regular file (a directory, a device), creates the
/// file's directory and checks that a file can be written there; throws InputError naming the
/// option and the path otherwise.
void PrepareOutputFile(const std::string& path, const std::string& option);

/// Adds `--model FILE` (the controller's nominal model from a model file) to a subcommand.
void AddModelOption(CLI::App* cmd, std::optional<std::string>* model);

/// "fuzzy-adrc,adrc" → kinds; "all" → every controller. Throws InputError naming the bad name.
std::vector<ControllerKind> ParseControllerList(const std::string& list);

/// Parses a controller name; throws InputError listing the allowed names.
ControllerKind ParseControllerOrThrow(const std::string& name, const std::string& what);

/// Forwards every `every`-th control step to another sink (figure data).
class DecimatedTrace final : public TraceSink {
 public:
  DecimatedTrace(TraceSink* target, int every) : target_(target), every_(every) {}
  void Append(const TraceRow& row) override {
    if (count_++ % every_ == 0) target_->Append(row);
  }

 private:
  TraceSink* target_;
  int every_;
  long count_ = 0;
};

}  // namespace adrc::cli
