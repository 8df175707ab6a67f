#pragma once
// Plant perturbations for Monte Carlo robustness studies (docs/robustness.md).
//
// A perturbation spec lists plant parameters (names of kModelParameterNames) and how each one
// is varied RELATIVE TO ITS NOMINAL VALUE p0 (the scenario's "plant"):
//   uniform ±P %:  p = p0 (1 + P/100 · (2u − 1)),           u ∈ [0, 1)
//   normal σ = S %: p = p0 (1 + S/100 · Φ⁻¹(u)),   Φ⁻¹(u) clipped to [−3, 3] (truncated at ±3σ)
// so that P ≤ 90 % and S ≤ 30 % keep every parameter ≥ 0.1 p0 (> 0). Only the simulated plant
// changes: the controller keeps the scenario's nominal model, so the observer has a model
// mismatch to reject. Optionally the disturbance is swept too:
//   amplitude: F_max uniform in [min, max] N, applied to both axes (F_x, F_y);
//   hold interval: one of a list of values [s] (each a multiple of the plant step), uniformly.
// and the hardware (src/batch/hardware_perturbation.h): a quantity of plant.actuators or
// plant.sensors (torque_limit, lag, q_noise, …) scaled by f = 1 + δ with δ drawn as a
// parameter's; the sensor latency one of a list of whole control periods [s], uniformly.
//
// Sampling. Each run i ∈ [0, N) and each dimension j (a parameter, the amplitude, the hold)
// gets a uniform u_ij ∈ [0, 1), mapped as above:
//   random: u_ij = U(k_j, i)                                 (CounterUniform, counter_random.h)
//   lhs:    u_ij = (π_j(i) + U(k_j, i)) / N,  π_j a permutation of {0, …, N−1} drawn by
//           Fisher–Yates from stream k_j (one run per stratum [s/N, (s+1)/N) in every dimension)
// with the stream key of dimension j
//   k_j = Mix64(base_seed ^ 0x7065727475726221 ("perturb!") ^ Mix64(FNV-1a-64(name_j)))
// (name_j is the parameter name, "disturbance.amplitude", "disturbance.hold_interval", the
// hardware quantity's name such as "torque_limit", or "latency"), so a
// dimension's draws do not depend on which other dimensions are listed. A random-sampled run is
// a pure function of (spec, base_seed, i); an LHS run of (spec, base_seed, N, i). The
// disturbance seed of run i is base_seed + i (as for `adrc compare`).
//
// From an identification (`--perturb-from`, identified_distribution.h): spec.identified holds
// the distribution; the plant parameters it names are drawn from it instead (spec.parameters
// is then empty). Component c of z (its standard normal) comes from the uniform of dimension
// "identified.z<c>" by Φ⁻¹, a fallback parameter's uniform from dimension "identified.<name>"
// (LHS strata as above); a rejected draw (truncation) is drawn again with attempt a = 1, 2, … from
// the random streams Mix64(k_j ^ a), draw i. A run stays a pure function of (distribution, spec,
// base_seed, i) (random) or of (…, N, i) (LHS).

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "src/batch/hardware_perturbation.h"
#include "src/batch/identified_distribution.h"
#include "src/model/model_parameters.h"
#include "src/sim/scenario.h"

namespace adrc {

enum class PerturbationKind { kUniform, kNormal };
/// "uniform", "normal".
std::string_view PerturbationKindName(PerturbationKind kind);

enum class SamplingMethod { kRandom, kLhs };
/// "random", "lhs".
std::string_view SamplingMethodName(SamplingMethod method);
/// Returns false if `name` is not "random" or "lhs".
bool ParseSamplingMethod(std::string_view name, SamplingMethod* method);

/// Limits enforced by ValidatePerturbationSpec.
inline constexpr double kMaxUniformPercent = 90.0;  ///< ±90 % keeps p ≥ 0.1 p0
inline constexpr double kMaxNormalPercent = 30.0;   ///< 3σ ≤ 90 %
inline constexpr double kNormalTruncation = 3.0;    ///< |z| ≤ 3

struct ParameterPerturbation {
  std::string name;  ///< one of kModelParameterNames, except "g"
  PerturbationKind kind = PerturbationKind::kUniform;
  double percent = 0.0;  ///< uniform: half-width P [%]; normal: σ S [%]. > 0.
};

/// A uniform range [min, max] (min ≤ max).
struct UniformRange {
  double min = 0.0;
  double max = 0.0;
};

struct DisturbanceSweep {
  std::optional<UniformRange> amplitude;  ///< [N], both axes; min ≥ 0
  std::vector<double> hold_intervals;     ///< [s], > 0; empty: the scenario's
};

struct HardwareSweep {
  /// name: one of HardwareScaleNames(); kind and percent as a parameter's. No two entries scale
  /// a common value ("torque_limit" and "torque_limit.tau_2" are refused together).
  std::vector<ParameterPerturbation> scaled;
  std::vector<double> latencies;  ///< sensor latency [s], ≥ 0; empty: the scenario's

  bool empty() const { return scaled.empty() && latencies.empty(); }
};

struct PerturbationSpec {
  std::vector<ParameterPerturbation> parameters;  ///< each name at most once
  DisturbanceSweep disturbance;
  HardwareSweep hardware;
  /// The plant parameters' distribution from an identification (null: none); excludes
  /// `parameters` (ValidatePerturbationSpec).
  std::shared_ptr<const IdentifiedPlantDistribution> identified;

  bool empty() const {
    return parameters.empty() && !disturbance.amplitude && disturbance.hold_intervals.empty() &&
           hardware.empty() && !identified;
  }
};

/// The plant parameters a spec perturbs, in the order of a sample's `relative` and `value`:
/// spec.parameters' names, then the identified distribution's Names().
std::vector<std::string> PerturbedParameterNames(const PerturbationSpec& spec);

/// Empty when the spec is valid on its own, otherwise a message naming the first bad field as
/// a path relative to the spec, e.g. "parameters[1].percent = 95: must be in (0, 90] for a
/// uniform perturbation (a larger one can make m0 negative)" or
/// "parameters[0].name = \"m3\": unknown plant parameter (did you mean \"m2\"?); allowed: …".
std::string ValidatePerturbationSpec(const PerturbationSpec& spec);

/// Empty when the spec suits `scenario`, otherwise a message: a perturbed parameter whose
/// nominal value is 0 (a relative perturbation would do nothing), hold intervals that are not
/// multiples of the plant step, a disturbance sweep on a scenario whose disturbance is off, a
/// scaled hardware quantity that is none or 0 in the scenario's plant, a latency that is not a
/// whole number of the controller's periods (scenario.controller.sample_time).
/// Assumes ValidatePerturbationSpec passed.
std::string ValidatePerturbationForScenario(const PerturbationSpec& spec, const Scenario& scenario);

/// One run's draw: everything that distinguishes it from the base scenario.
struct PerturbationSample {
  int index = 0;           ///< run index i
  std::uint64_t seed = 0;  ///< disturbance seed, base_seed + i
  /// Per PerturbedParameterNames entry: the relative change δ = p/p0 − 1 (NaN when p0 = 0, for a
  /// parameter drawn from an identification) and the value p.
  std::vector<double> relative;
  std::vector<double> value;
  ModelParams plant;                                           ///< the perturbed plant
  std::optional<std::array<double, 2>> disturbance_amplitude;  ///< [N] if swept
  std::optional<double> hold_interval;                         ///< [s] if swept
  /// Per spec.hardware.scaled entry, in spec order: δ = f − 1 of its factor f.
  std::vector<double> hardware_relative;
  std::optional<double> latency;          ///< [s] if swept
  std::optional<PlantHardware> hardware;  ///< the perturbed hardware if the spec perturbs any
};

/// Draws n_runs samples (see the header comment) around `nominal_plant` and
/// `nominal_hardware` (the scenario's "plant" and its hardware). Deterministic; the result does
/// not depend on threads or call order. An empty spec gives the nominal plant with seeds
/// base_seed + i. Preconditions: n_runs ≥ 0 and the spec validated.
std::vector<PerturbationSample> SamplePerturbations(const PerturbationSpec& spec,
                                                    const ModelParams& nominal_plant,
                                                    const PlantHardware& nominal_hardware,
                                                    int n_runs, std::uint64_t base_seed,
                                                    SamplingMethod sampling);

/// The nominal hardware with a run's hardware draws applied: spec.hardware.scaled[k] scaled by
/// 1 + relative[k], the latency if given. SamplePerturbations builds a sample's hardware so;
/// a replay rebuilds it from the recorded values, to the same bits.
PlantHardware PerturbedHardware(const HardwareSweep& sweep, const PlantHardware& nominal,
                                const std::vector<double>& relative, std::optional<double> latency);

/// The base scenario with the sample's plant, hardware and disturbance overrides applied (the
/// nominal model and the controller are unchanged).
void ApplyPerturbation(const PerturbationSample& sample, Scenario* scenario);
Scenario ApplyPerturbation(const Scenario& base, const PerturbationSample& sample);

/// Standard normal quantile Φ⁻¹(u) for u ∈ (0, 1) (Acklam's rational approximation refined by
/// one Halley step, |error| < 1e-15 in the body); ±infinity at 0 and 1.
double NormalQuantile(double u);

/// Parameter groups accepted wherever a parameter name is: "masses" = m0, m1, m2;
/// "inertias" = J0, J1, J2; "viscous" = viscous_l, viscous_r, viscous_1, viscous_2
/// (the members are the table's, model_parameter_table.h).
inline constexpr std::array<ParameterGroup, 3> kPerturbationGroups = {
    ParameterGroup::kMass, ParameterGroup::kInertia, ParameterGroup::kViscous};

/// Returns the names a group stands for, or {name} for a plain name.
std::vector<std::string> ExpandParameterGroup(std::string_view name);

/// The names a spec may perturb, in the order messages list them: every parameter except the
/// gravity g (index order), then the groups of kPerturbationGroups.
std::vector<std::string> PerturbableParameterNames();

}  // namespace adrc
