#include "src/io/json/json_writing.h"

#include "adrc/version.h"

namespace adrc {

nlohmann::json ProgramInfoJson() { return {{"version", kVersion}, {"git_commit", kGitCommit}}; }

std::string DumpJson(const nlohmann::json& json) { return json.dump(2) + "\n"; }

}  // namespace adrc
