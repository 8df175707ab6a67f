#pragma once
// The tuner's search space: which controller parameters are free, their bounds and scale.
//
// A dimension is one named gain ("adrc.eso.gamma1", "ladrc.omega_o", …; the catalogue is
// TunableParameters()) on one channel or shared by all four. The optimizer works on the unit
// cube: coordinate x ∈ [0, 1] maps to the gain
//   linear: p = lo + x (hi − lo)
//   log:    p = lo (hi / lo)^x          (lo > 0)
// so that NLopt's stopping tolerances and initial steps mean the same for every dimension.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "src/control/controller_gains.h"

namespace adrc {

/// A parameter the tuner can move (a per-channel row of the gain table,
/// src/control/gain_field_table.h): its name and which controllers use it.
struct TunableParameter {
  std::string_view name;         ///< its JSON path under the controller, e.g. "adrc.feedback.b1"
  std::string_view description;  ///< one line, with units (the table's doc)
  bool for_adrc;                 ///< used by adrc and fuzzy-adrc
  bool fuzzy_only;               ///< only fuzzy-adrc (the fuzzy correction)
  bool for_ladrc;
  bool for_ctc_pd;
};

/// The catalogue of tunable parameters (every numeric per-channel gain of ControllerConfig, in
/// the order of the gain table).
const std::vector<TunableParameter>& TunableParameters();
/// True if the parameter exists and is used by `kind`.
bool ParameterUsedBy(std::string_view name, ControllerKind kind);

/// Reads/writes one per-channel gain by catalogue name (channel 0..3). Returns false for an
/// unknown name.
bool GetGain(const ControllerConfig& config, std::string_view name, int channel, double* value);
bool SetGain(ControllerConfig* config, std::string_view name, int channel, double value);

struct SearchDimension {
  std::string parameter;  ///< catalogue name
  int channel = -1;       ///< 0..3, or −1: one value shared by all channels
  double lower = 0.0;
  double upper = 1.0;
  bool log_scale = false;
  std::optional<double> start;  ///< default: the base configuration's value (channel 0 if shared)
  /// The index of the space file's entry this dimension comes from (an entry with "channels"
  /// gives several dimensions), so that messages name the file's JSON path; −1: the index of
  /// the dimension itself.
  int entry = -1;

  /// "adrc.feedback.b1" or "adrc.feedback.b1[y_a]".
  std::string Label() const;
};

struct SearchSpace {
  ControllerKind controller = ControllerKind::kFuzzyAdrc;
  std::vector<SearchDimension> dimensions;

  int size() const { return static_cast<int>(dimensions.size()); }
  /// Unit-cube coordinate ↔ gain value for dimension d.
  double ToValue(int d, double x) const;
  double ToUnit(int d, double value) const;
  /// Writes the gains of unit-cube point x into a copy of `base`.
  ControllerConfig Apply(const ControllerConfig& base, const std::vector<double>& x) const;
  /// The unit-cube start point: each dimension's start, or the base configuration's value.
  std::vector<double> StartPoint(const ControllerConfig& base) const;
};

/// Empty when valid, otherwise a message naming the first bad field as a path relative to the
/// space ("dimensions[3].lower = 5: must be < upper = 2", the index being the dimension's
/// `entry` if set): unknown parameter (with a "did you
/// mean"), a parameter the controller does not use, duplicates, lower ≥ upper, log scale with
/// lower ≤ 0, a start outside the bounds, non-finite values, an empty space.
std::string ValidateSearchSpace(const SearchSpace& space);
/// Additionally checks that the base configuration's values of dimensions without an explicit
/// start lie within the bounds (else the start point would be clipped silently).
std::string ValidateSearchSpaceStart(const SearchSpace& space, const ControllerConfig& base);

}  // namespace adrc
