#include "src/batch/plant_perturbation.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <numeric>

#include "src/common/closest_match.h"
#include "src/common/fnv1a.h"
#include "src/common/number_format.h"
#include "src/sim/counter_random.h"

namespace adrc {

namespace {

constexpr std::uint64_t kPerturbationStream = 0x7065727475726221ULL;  // "perturb!"
constexpr const char* kAmplitudeDimension = "disturbance.amplitude";
constexpr const char* kHoldDimension = "disturbance.hold_interval";

std::uint64_t DimensionKey(std::uint64_t base_seed, std::string_view name) {
  return Mix64(base_seed ^ kPerturbationStream ^ Mix64(Fnv1a64(name)));
}

// Fisher–Yates permutation of {0, …, n−1} from stream `key` (draws n − 1 … 1).
std::vector<int> Permutation(std::uint64_t key, int n) {
  std::vector<int> p(static_cast<std::size_t>(n));
  std::iota(p.begin(), p.end(), 0);
  for (int i = n - 1; i > 0; --i) {
    // Draw index n − 1 − i of the stream; j uniform in [0, i].
    const double u = CounterUniform(key, static_cast<std::uint64_t>(n - 1 - i));
    int j = static_cast<int>(u * static_cast<double>(i + 1));
    if (j > i) j = i;
    std::swap(p[static_cast<std::size_t>(i)], p[static_cast<std::size_t>(j)]);
  }
  return p;
}

// The uniforms of one dimension for all runs. The within-stratum (LHS) or plain (random)
// uniform of run i is draw i of a sub-stream, so that the permutation's draws do not overlap.
std::vector<double> DimensionUniforms(std::uint64_t key, int n, SamplingMethod sampling) {
  std::vector<double> u(static_cast<std::size_t>(n));
  const std::uint64_t point_key = Mix64(key ^ 0x706f696e74212121ULL);  // "point!!!"
  if (sampling == SamplingMethod::kRandom) {
    for (int i = 0; i < n; ++i) {
      u[static_cast<std::size_t>(i)] = CounterUniform(point_key, static_cast<std::uint64_t>(i));
    }
    return u;
  }
  const std::vector<int> perm = Permutation(key, n);
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(perm[static_cast<std::size_t>(i)]);
    const double v =
        (s + CounterUniform(point_key, static_cast<std::uint64_t>(i))) / static_cast<double>(n);
    u[static_cast<std::size_t>(i)] = std::min(v, std::nextafter(1.0, 0.0));
  }
  return u;
}

double RelativeChange(const ParameterPerturbation& p, double u) {
  if (p.kind == PerturbationKind::kUniform) return p.percent / 100.0 * (2.0 * u - 1.0);
  double z = NormalQuantile(u);
  z = std::clamp(z, -kNormalTruncation, kNormalTruncation);
  return p.percent / 100.0 * z;
}

}  // namespace

std::string_view PerturbationKindName(PerturbationKind kind) {
  return kind == PerturbationKind::kUniform ? "uniform" : "normal";
}

std::string_view SamplingMethodName(SamplingMethod method) {
  return method == SamplingMethod::kLhs ? "lhs" : "random";
}

bool ParseSamplingMethod(std::string_view name, SamplingMethod* method) {
  if (name == "lhs") {
    *method = SamplingMethod::kLhs;
    return true;
  }
  if (name == "random") {
    *method = SamplingMethod::kRandom;
    return true;
  }
  return false;
}

std::vector<std::string> ExpandParameterGroup(std::string_view name) {
  for (ParameterGroup group : kPerturbationGroups) {
    if (name == ParameterGroupName(group)) return ParameterGroupMembers(group);
  }
  return {std::string(name)};
}

std::vector<std::string> PerturbedParameterNames(const PerturbationSpec& spec) {
  std::vector<std::string> names;
  for (const ParameterPerturbation& p : spec.parameters) names.push_back(p.name);
  if (spec.identified) {
    for (std::string& name : spec.identified->Names()) names.push_back(std::move(name));
  }
  return names;
}

std::vector<std::string> PerturbableParameterNames() {
  std::vector<std::string> names;
  for (const auto& field : kModelParameters) {
    if (field.info.uncertain) names.emplace_back(field.info.name);
  }
  for (ParameterGroup group : kPerturbationGroups) names.emplace_back(ParameterGroupName(group));
  return names;
}

namespace {

// "<field>.percent = 95: must be in (0, 90] for a uniform perturbation (…)", or empty.
std::string PercentError(const std::string& field, const ParameterPerturbation& p) {
  const bool uniform = p.kind == PerturbationKind::kUniform;
  const double hi = uniform ? kMaxUniformPercent : kMaxNormalPercent;
  if (std::isfinite(p.percent) && p.percent > 0.0 && p.percent <= hi) return {};
  std::string msg = field + ".percent = " + FormatNumber(p.percent) + ": must be in (0, " +
                    FormatNumber(hi) + "] for a " + std::string(PerturbationKindName(p.kind)) +
                    " perturbation";
  if (std::isfinite(p.percent) && p.percent > hi) {
    msg += uniform ? " (a larger one can make " + p.name + " zero or negative)"
                   : " (its ±3σ truncation must keep " + p.name + " positive)";
  }
  return msg;
}

std::string AllowedList(const std::vector<std::string>& allowed) {
  std::string msg = "; allowed:";
  for (std::size_t i = 0; i < allowed.size(); ++i) msg += (i ? ", " : " ") + allowed[i];
  return msg;
}

std::string ValidateParameters(const std::vector<ParameterPerturbation>& parameters) {
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    const ParameterPerturbation& p = parameters[k];
    const std::string field = "parameters[" + std::to_string(k) + "]";
    const int index = ParameterIndex(p.name);
    if (index < 0 || p.name == "g") {
      const std::vector<std::string> allowed = PerturbableParameterNames();
      const std::string best = ClosestMatch(p.name, allowed);
      std::string msg = field + ".name = \"" + p.name + "\": ";
      msg +=
          p.name == "g" ? "gravity is not a plant parameter to perturb" : "unknown plant parameter";
      if (!best.empty() && p.name != "g") msg += " (did you mean \"" + best + "\"?)";
      return msg + AllowedList(allowed);
    }
    for (std::size_t j = 0; j < k; ++j) {
      if (parameters[j].name == p.name) {
        return field + ".name = \"" + p.name + "\": perturbed twice (also parameters[" +
               std::to_string(j) + "])";
      }
    }
    if (std::string err = PercentError(field, p); !err.empty()) return err;
  }
  return {};
}

std::string ValidateDisturbanceSweep(const DisturbanceSweep& d) {
  if (const auto& a = d.amplitude) {
    if (!std::isfinite(a->min) || a->min < 0.0) {
      return "disturbance.amplitude.min = " + FormatNumber(a->min) +
             ": must be a finite number >= 0 [N]";
    }
    if (!std::isfinite(a->max) || a->max < a->min) {
      return "disturbance.amplitude.max = " + FormatNumber(a->max) +
             ": must be a finite number >= disturbance.amplitude.min = " + FormatNumber(a->min);
    }
  }
  for (std::size_t k = 0; k < d.hold_intervals.size(); ++k) {
    if (!std::isfinite(d.hold_intervals[k]) || d.hold_intervals[k] <= 0.0) {
      return "disturbance.hold_interval[" + std::to_string(k) +
             "] = " + FormatNumber(d.hold_intervals[k]) + ": must be > 0 [s]";
    }
  }
  return {};
}

std::string ValidateHardwareSweep(const HardwareSweep& h) {
  for (std::size_t k = 0; k < h.scaled.size(); ++k) {
    const ParameterPerturbation& p = h.scaled[k];
    const std::string field = "hardware.scaled[" + std::to_string(k) + "]";
    if (!IsHardwareScaleName(p.name)) {
      const std::vector<std::string> allowed = HardwareScaleNames();
      const std::string best = ClosestMatch(p.name, allowed);
      std::string msg = field + ".name = \"" + p.name + "\": unknown hardware quantity";
      if (!best.empty()) msg += " (did you mean \"" + best + "\"?)";
      return msg + AllowedList(allowed);
    }
    for (std::size_t j = 0; j < k; ++j) {
      if (HardwareScalesOverlap(h.scaled[j].name, p.name)) {
        return field + ".name = \"" + p.name + "\": scales a value that hardware.scaled[" +
               std::to_string(j) + "] (\"" + h.scaled[j].name + "\") scales too";
      }
    }
    if (std::string err = PercentError(field, p); !err.empty()) return err;
  }
  for (std::size_t k = 0; k < h.latencies.size(); ++k) {
    if (!std::isfinite(h.latencies[k]) || h.latencies[k] < 0.0) {
      return "hardware.latency[" + std::to_string(k) + "] = " + FormatNumber(h.latencies[k]) +
             ": must be >= 0 [s] (a whole number of control periods)";
    }
  }
  return {};
}

// The hardware rules that need the scenario: each scaled quantity is there (finite, > 0), each
// latency a whole number of the controller's periods.
std::string ValidateHardwareForScenario(const HardwareSweep& h, const Scenario& scenario) {
  for (std::size_t k = 0; k < h.scaled.size(); ++k) {
    const std::string& name = h.scaled[k].name;
    if (std::string err = CheckHardwareScalable(name, scenario.hardware); !err.empty()) {
      return "hardware.scaled[" + std::to_string(k) + "].name = \"" + name + "\": " + err;
    }
  }
  for (std::size_t k = 0; k < h.latencies.size(); ++k) {
    SensorConfig sensors = scenario.hardware.sensors;
    sensors.latency = h.latencies[k];
    const std::string err = sensors.ValidateTiming(scenario.controller.sample_time);
    if (!err.empty()) {  // "latency = 0.0015: must be …" → "hardware.latency[k] = 0.0015: must …"
      return "hardware.latency[" + std::to_string(k) + "]" + err.substr(err.find(" = "));
    }
  }
  return {};
}

}  // namespace

std::string ValidatePerturbationSpec(const PerturbationSpec& spec) {
  if (spec.identified) {
    if (!spec.parameters.empty()) {
      return "parameters[0].name = \"" + spec.parameters[0].name +
             "\": the plant parameters come from the identification (" + spec.identified->source +
             "); only hardware and disturbance items may be added to it";
    }
    if (std::string err = ValidateIdentifiedDistribution(*spec.identified); !err.empty()) {
      return spec.identified->source + ": $." + err;
    }
  }
  if (std::string err = ValidateParameters(spec.parameters); !err.empty()) return err;
  if (std::string err = ValidateDisturbanceSweep(spec.disturbance); !err.empty()) return err;
  return ValidateHardwareSweep(spec.hardware);
}

std::string ValidatePerturbationForScenario(const PerturbationSpec& spec,
                                            const Scenario& scenario) {
  ModelParams plant = scenario.plant;
  for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
    const ParameterPerturbation& p = spec.parameters[k];
    const double nominal = ParameterByIndex(plant, ParameterIndex(p.name));
    if (nominal == 0.0) {
      return "parameters[" + std::to_string(k) + "].name = \"" + p.name +
             "\": its nominal value in the scenario's plant is 0, so a relative perturbation "
             "would not change it";
    }
  }
  const bool sweeps = spec.disturbance.amplitude || !spec.disturbance.hold_intervals.empty();
  if (sweeps && !scenario.disturbance.enabled) {
    return "disturbance: a disturbance sweep was given but the scenario's disturbance is "
           "disabled ($.disturbance.enabled = false)";
  }
  const std::vector<double>& holds = spec.disturbance.hold_intervals;
  for (std::size_t k = 0; k < holds.size(); ++k) {
    if (!IsWholeMultiple(holds[k], scenario.simulation.plant_step)) {
      return "disturbance.hold_interval[" + std::to_string(k) + "] = " + FormatNumber(holds[k]) +
             ": must be a whole multiple (>= 1) of the plant step " +
             FormatNumber(scenario.simulation.plant_step) + " s";
    }
  }
  return ValidateHardwareForScenario(spec.hardware, scenario);
}

double NormalQuantile(double u) {
  if (!(u > 0.0)) return -std::numeric_limits<double>::infinity();
  if (!(u < 1.0)) return std::numeric_limits<double>::infinity();
  // Acklam's algorithm.
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,
                                 -2.759285104469687e+02, 1.383577518672690e+02,
                                 -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02,
                                 -1.556989798598866e+02, 6.680131188771972e+01,
                                 -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01,
                                 -2.400758277161838e+00, -2.549732539343734e+00,
                                 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01,
                                 2.445134137142996e+00, 3.754408661907416e+00};
  constexpr double lo = 0.02425, hi = 1.0 - lo;
  double x;
  if (u < lo) {
    const double q = std::sqrt(-2.0 * std::log(u));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  } else if (u <= hi) {
    const double q = u - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  } else {
    const double q = std::sqrt(-2.0 * std::log1p(-u));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  }
  // One Halley step on Φ(x) − u = 0, Φ(x) = erfc(−x/√2)/2.
  const double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - u;
  const double g = e * std::sqrt(2.0 * 3.14159265358979323846) * std::exp(0.5 * x * x);
  x = x - g / (1.0 + 0.5 * x * g);
  return x;
}

namespace {

// One of `list` per run, uniformly: value ⌊u m⌋ of the m listed (LHS splits the strata evenly).
std::vector<double> ListChoices(const std::vector<double>& list, std::uint64_t key, int n,
                                SamplingMethod sampling) {
  const std::vector<double> u = DimensionUniforms(key, n, sampling);
  std::vector<double> out(u.size());
  const double m = static_cast<double>(list.size());
  for (std::size_t i = 0; i < u.size(); ++i) {
    out[i] = list[std::min(static_cast<std::size_t>(u[i] * m), list.size() - 1)];
  }
  return out;
}

void SampleParameters(const PerturbationSpec& spec, std::uint64_t base_seed, int n,
                      SamplingMethod sampling, std::vector<PerturbationSample>* out) {
  for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
    const ParameterPerturbation& p = spec.parameters[k];
    const int index = ParameterIndex(p.name);
    const std::vector<double> u = DimensionUniforms(DimensionKey(base_seed, p.name), n, sampling);
    for (int i = 0; i < n; ++i) {
      PerturbationSample& s = (*out)[static_cast<std::size_t>(i)];
      const double delta = RelativeChange(p, u[static_cast<std::size_t>(i)]);
      double& value = ParameterByIndex(s.plant, index);
      value = value * (1.0 + delta);
      s.relative[k] = delta;
      s.value[k] = value;
    }
  }
}

// The uniforms of run i's attempt a (≥ 1) at a draw of `keys`' dimensions (random streams).
std::vector<double> RetryUniforms(const std::vector<std::uint64_t>& keys, std::uint64_t a, int i) {
  std::vector<double> u(keys.size());
  for (std::size_t j = 0; j < keys.size(); ++j) {
    u[j] = CounterUniform(Mix64(keys[j] ^ a), static_cast<std::uint64_t>(i));
  }
  return u;
}

// One run's accepted draw from the identified distribution (Names() order): its first attempt
// from `first` (the uniforms of the z components, then of the fallback parameters).
std::vector<double> IdentifiedRunDraw(const IdentifiedPlantDistribution& d,
                                      const Eigen::MatrixXd& l,
                                      const std::vector<std::uint64_t>& keys, std::vector<double> u,
                                      int i) {
  const std::size_t k = d.identified.size();
  for (int a = 0; a < kMaxDrawAttempts; ++a) {
    if (a > 0) u = RetryUniforms(keys, static_cast<std::uint64_t>(a), i);
    std::vector<double> z(u.begin(), u.begin() + static_cast<std::ptrdiff_t>(k));
    // Φ⁻¹ of a uniform; u = 0 (probability 2⁻⁵³) would give −∞: a large finite z instead.
    for (double& x : z) x = std::clamp(NormalQuantile(x), -8.0, 8.0);
    const std::vector<double> fallback_u(u.begin() + static_cast<std::ptrdiff_t>(k), u.end());
    std::vector<double> v = IdentifiedDraw(d, l, z, fallback_u);
    if (AcceptIdentifiedDraw(d, &v)) return v;
  }
  return IdentifiedEstimates(d);
}

void SampleIdentified(const IdentifiedPlantDistribution& d, std::size_t offset,
                      std::uint64_t base_seed, int n, SamplingMethod sampling,
                      std::vector<PerturbationSample>* out) {
  const Eigen::MatrixXd l = CovarianceFactor(d.covariance);
  std::vector<std::uint64_t> keys;
  for (std::size_t c = 0; c < d.identified.size(); ++c) {
    keys.push_back(DimensionKey(base_seed, "identified.z" + std::to_string(c)));
  }
  for (const IdentifiedPlantDistribution::Parameter& p : d.fallback) {
    keys.push_back(DimensionKey(base_seed, "identified." + p.name));
  }
  std::vector<std::vector<double>> u;
  for (std::uint64_t key : keys) u.push_back(DimensionUniforms(key, n, sampling));
  const std::vector<std::string> names = d.Names();
  for (int i = 0; i < n; ++i) {
    std::vector<double> first(keys.size());
    for (std::size_t j = 0; j < keys.size(); ++j) first[j] = u[j][static_cast<std::size_t>(i)];
    const std::vector<double> v = IdentifiedRunDraw(d, l, keys, first, i);
    PerturbationSample& s = (*out)[static_cast<std::size_t>(i)];
    for (std::size_t j = 0; j < names.size(); ++j) {
      double& value = ParameterByIndex(s.plant, ParameterIndex(names[j]));
      const double p0 = value;
      value = v[j];
      s.relative[offset + j] = p0 != 0.0 ? v[j] / p0 - 1.0 : std::nan("");
      s.value[offset + j] = v[j];
    }
  }
}

void SampleDisturbance(const DisturbanceSweep& d, std::uint64_t base_seed, int n,
                       SamplingMethod sampling, std::vector<PerturbationSample>* out) {
  if (const auto& a = d.amplitude) {
    const std::vector<double> u =
        DimensionUniforms(DimensionKey(base_seed, kAmplitudeDimension), n, sampling);
    for (int i = 0; i < n; ++i) {
      const double f = a->min + (a->max - a->min) * u[static_cast<std::size_t>(i)];
      (*out)[static_cast<std::size_t>(i)].disturbance_amplitude = std::array<double, 2>{f, f};
    }
  }
  if (!d.hold_intervals.empty()) {
    const std::vector<double> h =
        ListChoices(d.hold_intervals, DimensionKey(base_seed, kHoldDimension), n, sampling);
    for (std::size_t i = 0; i < h.size(); ++i) (*out)[i].hold_interval = h[i];
  }
}

void SampleHardware(const HardwareSweep& h, const PlantHardware& nominal, std::uint64_t base_seed,
                    int n, SamplingMethod sampling, std::vector<PerturbationSample>* out) {
  for (std::size_t k = 0; k < h.scaled.size(); ++k) {
    const ParameterPerturbation& p = h.scaled[k];
    const std::vector<double> u = DimensionUniforms(DimensionKey(base_seed, p.name), n, sampling);
    for (int i = 0; i < n; ++i) {
      (*out)[static_cast<std::size_t>(i)].hardware_relative[k] =
          RelativeChange(p, u[static_cast<std::size_t>(i)]);
    }
  }
  if (!h.latencies.empty()) {
    const std::vector<double> l =
        ListChoices(h.latencies, DimensionKey(base_seed, kLatencyDimension), n, sampling);
    for (std::size_t i = 0; i < l.size(); ++i) (*out)[i].latency = l[i];
  }
  for (PerturbationSample& s : *out) {
    s.hardware = PerturbedHardware(h, nominal, s.hardware_relative, s.latency);
  }
}

}  // namespace

std::vector<PerturbationSample> SamplePerturbations(const PerturbationSpec& spec,
                                                    const ModelParams& nominal_plant,
                                                    const PlantHardware& nominal_hardware,
                                                    int n_runs, std::uint64_t base_seed,
                                                    SamplingMethod sampling) {
  const int n = std::max(0, n_runs);
  const std::vector<std::string> names = PerturbedParameterNames(spec);
  std::vector<PerturbationSample> out(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    PerturbationSample& s = out[static_cast<std::size_t>(i)];
    s.index = i;
    s.seed = base_seed + static_cast<std::uint64_t>(i);
    s.plant = nominal_plant;
    s.relative.resize(names.size());
    s.value.resize(names.size());
    s.hardware_relative.resize(spec.hardware.scaled.size());
  }
  if (n == 0) return out;
  SampleParameters(spec, base_seed, n, sampling, &out);
  if (spec.identified) {
    SampleIdentified(*spec.identified, spec.parameters.size(), base_seed, n, sampling, &out);
  }
  SampleDisturbance(spec.disturbance, base_seed, n, sampling, &out);
  if (!spec.hardware.empty()) {
    SampleHardware(spec.hardware, nominal_hardware, base_seed, n, sampling, &out);
  }
  return out;
}

PlantHardware PerturbedHardware(const HardwareSweep& sweep, const PlantHardware& nominal,
                                const std::vector<double>& relative,
                                std::optional<double> latency) {
  PlantHardware h = nominal;
  for (std::size_t k = 0; k < sweep.scaled.size() && k < relative.size(); ++k) {
    ScaleHardware(sweep.scaled[k].name, 1.0 + relative[k], &h);
  }
  if (latency) h.sensors.latency = *latency;
  return h;
}

void ApplyPerturbation(const PerturbationSample& sample, Scenario* scenario) {
  scenario->plant = sample.plant;
  if (sample.disturbance_amplitude) scenario->disturbance.amplitude = *sample.disturbance_amplitude;
  if (sample.hold_interval) scenario->disturbance.hold_interval = *sample.hold_interval;
  if (sample.hardware) scenario->hardware = *sample.hardware;
}

Scenario ApplyPerturbation(const Scenario& base, const PerturbationSample& sample) {
  Scenario s = base;
  ApplyPerturbation(sample, &s);
  return s;
}

}  // namespace adrc
