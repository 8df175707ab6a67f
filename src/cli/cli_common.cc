#include "src/cli/cli_common.h"

#include <sstream>

#include "src/cli/gain_files.h"
#include "src/common/closest_match.h"
#include "src/common/input_error.h"
#include "src/io/gain_set_json.h"
#include "src/io/identification_json.h"
#include "src/io/scenario_json.h"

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

CLI::Validator SeedValidator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const auto first = text.find_first_not_of(" \t");
        if (first != std::string::npos && text[first] == '-') {
          return "seed = " + text + ": must be an integer in [0, 18446744073709551615]";
        }
        return std::string();
      },
      "SEED", "seed");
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
