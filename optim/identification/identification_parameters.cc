#include "optim/identification/identification_parameters.h"

#include <algorithm>
#include <array>
#include <sstream>
#include <utility>

#include "src/common/closest_match.h"
#include "src/common/input_error.h"
#include "src/common/number_format.h"

namespace adrc {

int IdentificationParameterIndex(std::string_view name) {
  for (int i = 0; i < kNumIdentificationParameters; ++i) {
    if (kIdentificationParameterNames[static_cast<std::size_t>(i)] == name) return i;
  }
  return -1;
}

namespace {

using G = ParameterGroup;

// The model table's groups that --params accepts (their members are the table's).
constexpr std::array<G, 4> kModelGroups = {G::kMass, G::kInertia, G::kViscous, G::kGeometry};
// "default" = masses, inertias, viscous.
constexpr std::array<G, 3> kDefaultGroups = {G::kMass, G::kInertia, G::kViscous};

// Every group name, in the order the "allowed" list of an error message gives them.
std::vector<std::string> GroupNames() {
  return {std::string(ParameterGroupName(G::kMass)),
          std::string(ParameterGroupName(G::kInertia)),
          std::string(ParameterGroupName(G::kViscous)),
          "coulomb",
          std::string(ParameterGroupName(G::kGeometry)),
          "default",
          "all"};
}

std::vector<std::string> GroupMembers(std::string_view name) {
  for (G g : kModelGroups) {
    if (name == ParameterGroupName(g)) return ParameterGroupMembers(g);
  }
  if (name == "coulomb") return {kCoulombParameterNames.begin(), kCoulombParameterNames.end()};
  std::vector<std::string> members;
  if (name == "default") {
    for (G g : kDefaultGroups) {
      for (std::string& m : ParameterGroupMembers(g)) members.push_back(std::move(m));
    }
  }
  if (name == "all") {
    for (int i = 0; i < kNumIdentificationParameters; ++i) {
      if (i != kGravityIndex) members.emplace_back(kIdentificationParameterNames[i]);
    }
  }
  return members;
}

}  // namespace

std::vector<int> ParseIdentificationParameterList(const std::string& list) {
  std::vector<std::string> candidates;
  for (std::string_view n : kIdentificationParameterNames) candidates.emplace_back(n);
  for (std::string& g : GroupNames()) candidates.push_back(std::move(g));
  std::vector<char> chosen(kNumIdentificationParameters, 0);
  std::size_t start = 0;
  bool any = false;
  while (start <= list.size()) {
    std::size_t comma = list.find(',', start);
    if (comma == std::string::npos) comma = list.size();
    std::string item = list.substr(start, comma - start);
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    start = comma + 1;
    if (item.empty()) continue;
    std::vector<std::string> members = GroupMembers(item);
    if (members.empty()) {
      if (item == "g") {
        throw InputError(
            "--params: g is known (the scenario's value, 9.81 m/s^2 by default) and is not "
            "identified; remove it from the list");
      }
      if (IdentificationParameterIndex(item) < 0) {
        std::ostringstream os;
        os << "--params: unknown parameter \"" << item << "\"";
        const std::string near = ClosestMatch(item, candidates);
        if (!near.empty()) os << " (did you mean \"" << near << "\"?)";
        os << "; allowed:";
        for (const std::string& c : candidates) {
          if (c != "g") os << " " << c;
        }
        throw InputError(os.str());
      }
      members = {item};
    }
    for (const std::string& m : members)
      chosen[static_cast<std::size_t>(IdentificationParameterIndex(m))] = 1;
    any = true;
  }
  if (!any) throw InputError("--params: empty parameter list");
  std::vector<int> out;
  for (int i = 0; i < kNumIdentificationParameters; ++i) {
    if (chosen[static_cast<std::size_t>(i)]) out.push_back(i);
  }
  return out;
}

}  // namespace adrc
