#include "optim/tuner/search_space.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "src/common/closest_match.h"
#include "src/common/number_format.h"
#include "src/control/gain_field_table.h"
#include "src/model/mobile_manipulator.h"

namespace adrc {

namespace {

// The catalogue: the per-channel rows of the gain table, named by their path in the controller
// JSON object ("adrc.eso.gamma1").
struct Entry {
  TunableParameter info;
  const GainField* field;
};

const std::vector<Entry>& Catalogue() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const GainField& f : kGainFields) {
      if (f.layout() == GainLayout::kPerChannel) v.push_back(FieldPath(f));
    }
    return v;
  }();
  static const std::vector<Entry> entries = [] {
    std::vector<Entry> v;
    std::size_t k = 0;
    for (const GainField& f : kGainFields) {
      if (f.layout() != GainLayout::kPerChannel) continue;
      const TunableParameter info = {names[k++],
                                     f.doc,
                                     FieldUsedBy(f, ControllerKind::kFuzzyAdrc),
                                     f.section == GainSection::kFuzzy,
                                     FieldUsedBy(f, ControllerKind::kLadrc),
                                     FieldUsedBy(f, ControllerKind::kCtcPd)};
      v.push_back({info, &f});
    }
    return v;
  }();
  return entries;
}

const Entry* Find(std::string_view name) {
  for (const Entry& e : Catalogue()) {
    if (e.info.name == name) return &e;
  }
  return nullptr;
}

// "dimensions[k]", k the index of the space file's entry when known.
std::string DimensionPath(const SearchSpace& space, std::size_t d) {
  const int entry = space.dimensions[d].entry;
  return "dimensions[" + std::to_string(entry >= 0 ? static_cast<std::size_t>(entry) : d) + "]";
}

}  // namespace

const std::vector<TunableParameter>& TunableParameters() {
  static const std::vector<TunableParameter> list = [] {
    std::vector<TunableParameter> v;
    for (const Entry& e : Catalogue()) v.push_back(e.info);
    return v;
  }();
  return list;
}

bool ParameterUsedBy(std::string_view name, ControllerKind kind) {
  const Entry* e = Find(name);
  if (e == nullptr) return false;
  switch (kind) {
    case ControllerKind::kFuzzyAdrc:
      return e->info.for_adrc;
    case ControllerKind::kAdrc:
      return e->info.for_adrc && !e->info.fuzzy_only;
    case ControllerKind::kLadrc:
      return e->info.for_ladrc;
    case ControllerKind::kCtcPd:
      return e->info.for_ctc_pd;
  }
  return false;
}

bool GetGain(const ControllerConfig& config, std::string_view name, int channel, double* value) {
  const Entry* e = Find(name);
  if (e == nullptr || channel < 0 || channel >= kChannels) return false;
  *value = FieldOf(*e->field, config, static_cast<std::size_t>(channel));
  return true;
}

bool SetGain(ControllerConfig* config, std::string_view name, int channel, double value) {
  const Entry* e = Find(name);
  if (e == nullptr || channel < 0 || channel >= kChannels) return false;
  FieldOf(*e->field, *config, static_cast<std::size_t>(channel)) = value;
  return true;
}

std::string SearchDimension::Label() const {
  if (channel < 0) return parameter;
  return parameter + "[" + kChannelNames[channel] + "]";
}

double SearchSpace::ToValue(int d, double x) const {
  const SearchDimension& dim = dimensions[static_cast<std::size_t>(d)];
  x = std::clamp(x, 0.0, 1.0);
  if (dim.log_scale) return dim.lower * std::pow(dim.upper / dim.lower, x);
  return dim.lower + x * (dim.upper - dim.lower);
}

double SearchSpace::ToUnit(int d, double value) const {
  const SearchDimension& dim = dimensions[static_cast<std::size_t>(d)];
  const double x = dim.log_scale ? std::log(value / dim.lower) / std::log(dim.upper / dim.lower)
                                 : (value - dim.lower) / (dim.upper - dim.lower);
  return std::clamp(x, 0.0, 1.0);
}

ControllerConfig SearchSpace::Apply(const ControllerConfig& base,
                                    const std::vector<double>& x) const {
  ControllerConfig c = base;
  c.kind = controller;
  for (int d = 0; d < size(); ++d) {
    const SearchDimension& dim = dimensions[static_cast<std::size_t>(d)];
    const double value = ToValue(d, x[static_cast<std::size_t>(d)]);
    if (dim.channel >= 0) {
      SetGain(&c, dim.parameter, dim.channel, value);
    } else {
      for (int ch = 0; ch < kChannels; ++ch) SetGain(&c, dim.parameter, ch, value);
    }
  }
  return c;
}

std::vector<double> SearchSpace::StartPoint(const ControllerConfig& base) const {
  std::vector<double> x(dimensions.size());
  for (int d = 0; d < size(); ++d) {
    const SearchDimension& dim = dimensions[static_cast<std::size_t>(d)];
    double value = 0.0;
    if (dim.start) {
      value = *dim.start;
    } else {
      GetGain(base, dim.parameter, std::max(0, dim.channel), &value);
    }
    x[static_cast<std::size_t>(d)] = ToUnit(d, value);
  }
  return x;
}

std::string ValidateSearchSpace(const SearchSpace& space) {
  if (space.dimensions.empty()) return "dimensions: empty; give at least one parameter";
  for (std::size_t d = 0; d < space.dimensions.size(); ++d) {
    const SearchDimension& dim = space.dimensions[d];
    const std::string at = DimensionPath(space, d);
    if (Find(dim.parameter) == nullptr) {
      std::vector<std::string> names;
      std::string all;
      for (const TunableParameter& p : TunableParameters()) {
        names.emplace_back(p.name);
        if (ParameterUsedBy(p.name, space.controller))
          all += (all.empty() ? "" : ", ") + std::string(p.name);
      }
      const std::string best = ClosestMatch(dim.parameter, names);
      return at + ".parameter = \"" + dim.parameter + "\": unknown parameter" +
             (best.empty() ? "" : " (did you mean \"" + best + "\"?)") + "; allowed for " +
             std::string(ControllerName(space.controller)) + ": " + all;
    }
    if (!ParameterUsedBy(dim.parameter, space.controller)) {
      return at + ".parameter = \"" + dim.parameter + "\": not a parameter of " +
             std::string(ControllerName(space.controller));
    }
    if (dim.channel < -1 || dim.channel >= kChannels) {
      return at + ".channel = " + std::to_string(dim.channel) +
             ": must be one of x_a, y_a, x_c, y_c (or absent for all channels)";
    }
    if (!std::isfinite(dim.lower) || !std::isfinite(dim.upper)) {
      return at + ": bounds [" + FormatNumber(dim.lower) + ", " + FormatNumber(dim.upper) +
             "] must be finite";
    }
    if (!(dim.lower < dim.upper)) {
      return at + ".lower = " + FormatNumber(dim.lower) +
             ": must be < upper = " + FormatNumber(dim.upper);
    }
    if (dim.log_scale && !(dim.lower > 0.0)) {
      return at + ".lower = " + FormatNumber(dim.lower) + ": must be > 0 for a log-scale dimension";
    }
    if (dim.start && !(*dim.start >= dim.lower && *dim.start <= dim.upper)) {
      return at + ".start = " + FormatNumber(*dim.start) + ": outside the bounds [" +
             FormatNumber(dim.lower) + ", " + FormatNumber(dim.upper) + "]";
    }
    for (std::size_t e = 0; e < d; ++e) {
      const SearchDimension& other = space.dimensions[e];
      if (other.parameter == dim.parameter &&
          (other.channel == dim.channel || other.channel < 0 || dim.channel < 0)) {
        return at + ".parameter = \"" + dim.parameter + "\": overlaps " + DimensionPath(space, e) +
               " (" + other.Label() + ")";
      }
    }
  }
  return {};
}

std::string ValidateSearchSpaceStart(const SearchSpace& space, const ControllerConfig& base) {
  for (std::size_t d = 0; d < space.dimensions.size(); ++d) {
    const SearchDimension& dim = space.dimensions[d];
    if (dim.start) continue;
    double value = 0.0;
    GetGain(base, dim.parameter, std::max(0, dim.channel), &value);
    if (!(value >= dim.lower && value <= dim.upper)) {
      return DimensionPath(space, d) + " (" + dim.Label() +
             "): the start value from the scenario's gains, " + FormatNumber(value) +
             ", is outside the bounds [" + FormatNumber(dim.lower) + ", " +
             FormatNumber(dim.upper) + "]; widen the bounds or give \"start\"";
    }
  }
  return {};
}

}  // namespace adrc
