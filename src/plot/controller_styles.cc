#include "src/plot/controller_styles.h"

#include <algorithm>
#include <cstdio>
#include <numeric>

namespace adrc {

namespace {

struct Known {
  const char* name;
  ControllerStyle style;
};

const Known kKnown[] = {
    {"fuzzy-adrc", {"#0072b2", "solid", 3.5}},
    {"adrc", {"#d55e00", "(8,5)", 2.0}},
    {"ladrc", {"#009e73", "(12,4,3,4)", 1.5}},
    {"ctc-pd", {"#cc79a7", "(2,3)", 1.5}},
};

// Colours for other names (none of the four above).
constexpr const char* kOtherColours[] = {"#e69f00", "#56b4e9", "#000000", "#999999"};

}  // namespace

std::string ControllerStyle::LineType() const {
  char w[32];
  std::snprintf(w, sizeof w, "%g", width);
  return "lc rgb '" + colour + "' lw " + w + " dt " + dash;
}

ControllerStyle StyleOfController(const std::string& name, std::size_t index) {
  for (const Known& k : kKnown) {
    if (name == k.name) return k.style;
  }
  return {kOtherColours[index % (sizeof kOtherColours / sizeof *kOtherColours)], "solid", 1.5};
}

std::vector<std::string> ControllerLineStyles(const std::vector<std::string>& names) {
  std::vector<std::string> styles;
  for (std::size_t i = 0; i < names.size(); ++i) {
    styles.push_back(StyleOfController(names[i], i).LineType());
  }
  return styles;
}

std::vector<std::size_t> WidestFirst(const std::vector<std::string>& names) {
  std::vector<std::size_t> order(names.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return StyleOfController(names[a], a).width > StyleOfController(names[b], b).width;
  });
  return order;
}

}  // namespace adrc
