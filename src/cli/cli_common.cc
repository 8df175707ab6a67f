#include "src/cli/cli_common.h"

#include <unistd.h>

#include <cctype>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "src/cli/gain_files.h"
#include "src/common/closest_match.h"
#include "src/common/input_error.h"
#include "src/io/inputs/gain_set_json.h"
#include "src/io/inputs/model_file_json.h"
#include "src/io/inputs/scenario_json.h"

namespace adrc::cli {

ControllerKind ParseControllerOrThrow(const std::string& name, const std::string& what) {
  ControllerKind kind;
  if (ParseControllerKind(name, &kind)) return kind;
  const std::vector<std::string> names(kControllerNames.begin(), kControllerNames.end());
  std::ostringstream os;
  os << what << " = \"" << name << "\": unknown controller";
  if (const std::string guess = ClosestMatch(name, names); !guess.empty()) {
    os << " (did you mean \"" << guess << "\"?)";
  }
  os << "; allowed: ";
  for (std::size_t i = 0; i < names.size(); ++i) os << (i ? ", " : "") << names[i];
  throw InputError(os.str());
}

Scenario LoadScenarioForRun(const std::string& path, const std::optional<std::string>& controller,
                            const std::optional<std::string>& gains) {
  Scenario s = LoadScenarioFile(path);  // validated
  std::optional<ControllerKind> kind;
  if (controller) kind = ParseControllerOrThrow(*controller, "--controller");
  if (gains) {
    const GainSet g = LoadGainSetFile(*gains);
    ApplyGainSet(g, kind, &s);  // checks the new controller; the plant and hardware stay
    WarnIfTunedOnOtherHardware(g, s.hardware);
  } else if (kind) {
    s.controller.kind = *kind;
    if (const std::string err = ValidateScenarioController(s); !err.empty()) {
      throw InputError(path + ": " + err);
    }
  }
  return s;
}

void ApplyModelFile(const std::string& path, Scenario* scenario) {
  // LoadModelFile validates the model (ValidateModelParameters), and nothing else in a
  // scenario depends on the nominal model: the scenario stays valid.
  scenario->nominal = LoadModelFile(path);
}

namespace {

// True when `text` (blanks around it allowed) is a decimal or 0x/0o/0b integer that does not fit
// in std::uint64_t; the option's conversion would clamp it to 2^64 - 1.
bool OverflowsUint64(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return false;
  const auto last = text.find_last_not_of(" \t");
  std::string digits = text.substr(first, last - first + 1);
  if (!digits.empty() && digits.front() == '+') digits.erase(0, 1);
  int base = 10;
  if (digits.size() > 2 && digits[0] == '0') {
    const char prefix = static_cast<char>(std::tolower(static_cast<unsigned char>(digits[1])));
    base = prefix == 'x' ? 16 : prefix == 'o' ? 8 : prefix == 'b' ? 2 : 10;
    if (base != 10) digits.erase(0, 2);
  }
  std::uint64_t value = 0;
  const char* end = digits.data() + digits.size();
  const auto [ptr, ec] = std::from_chars(digits.data(), end, value, base);
  return ec == std::errc::result_out_of_range;
}

}  // namespace

CLI::Validator SeedValidator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const auto first = text.find_first_not_of(" \t");
        if ((first != std::string::npos && text[first] == '-') || OverflowsUint64(text)) {
          return "seed = " + text + ": must be an integer in [0, 18446744073709551615]";
        }
        return std::string();
      },
      "SEED", "seed");
}

void RequireNonEmptyPath(const std::string& path, const std::string& option) {
  if (path.empty()) {
    throw InputError(option + " is empty: give a path (\".\" for the current directory)");
  }
}

void PrepareOutputDirectory(const std::string& out, const std::string& option) {
  RequireNonEmptyPath(out, option);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec || !std::filesystem::is_directory(out)) {
    throw InputError(option + " " + out + ": cannot create the output directory" +
                     (ec ? ": " + ec.message() : std::string()));
  }
  // Permissions alone do not tell (root, read-only mounts): try to write a file.
  const std::filesystem::path probe =
      std::filesystem::path(out) / (".write-check." + std::to_string(::getpid()));
  const bool writable = static_cast<bool>(std::ofstream(probe));
  std::filesystem::remove(probe, ec);
  if (!writable) {
    throw InputError(option + " " + out + ": cannot write in the output directory");
  }
}

void PrepareOutputFile(const std::string& path, const std::string& option) {
  RequireNonEmptyPath(path, option);
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st)) {
    throw InputError(
        option + " " + path + ": " +
        (std::filesystem::is_directory(st) ? "is a directory" : "is not a regular file") +
        "; give the path of a file");
  }
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (!dir.empty()) std::filesystem::create_directories(dir, ec);
  if (!dir.empty() && (ec || !std::filesystem::is_directory(dir))) {
    throw InputError(option + " " + path + ": cannot create its directory " + dir.string() +
                     (ec ? ": " + ec.message() : std::string()));
  }
  const std::filesystem::path probe = (dir.empty() ? std::filesystem::path(".") : dir) /
                                      (".write-check." + std::to_string(::getpid()));
  const bool writable = static_cast<bool>(std::ofstream(probe));
  std::filesystem::remove(probe, ec);
  if (!writable) {
    throw InputError(option + " " + path + ": cannot write in its directory " +
                     (dir.empty() ? std::string(".") : dir.string()));
  }
}

void AddModelOption(CLI::App* cmd, std::optional<std::string>* model) {
  cmd->add_option("--model", *model,
                  "Controller's nominal model from a model file (identified.json from adrc "
                  "identify, or an adrc.model/1 file) instead of the scenario's nominal_model");
}

std::vector<ControllerKind> ParseControllerList(const std::string& list) {
  std::vector<ControllerKind> kinds;
  if (list == "all") {
    for (std::size_t i = 0; i < kControllerNames.size(); ++i) {
      kinds.push_back(static_cast<ControllerKind>(i));
    }
    return kinds;
  }
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) continue;
    const ControllerKind k = ParseControllerOrThrow(item, "--controllers");
    for (ControllerKind existing : kinds) {
      if (existing == k) throw InputError("--controllers: \"" + item + "\" is listed twice");
    }
    kinds.push_back(k);
  }
  if (kinds.empty()) throw InputError("--controllers: the list is empty");
  return kinds;
}

}  // namespace adrc::cli
