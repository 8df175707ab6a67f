#pragma once
// Logs for the identification tests: a perturbed "true" robot tracking an exciting trajectory
// in simulation (optim/identification/excitation.h), with optional measurement noise added to
// the logged q, v, τ and F afterwards (the controller sees the true state).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "optim/identification/excitation.h"
#include "optim/identification/identifier.h"
#include "src/io/inputs/identification_log.h"
#include "src/sim/counter_random.h"
#include "src/sim/scenario.h"

namespace adrc::testing_util {

/// The paper's robot with masses and inertias off by up to ±15 % and viscous friction.
inline ModelParams PerturbedTruth() {
  ModelParams p;
  p.m0 *= 1.15;
  p.m1 *= 0.90;
  p.m2 *= 1.12;
  p.J0 *= 0.85;
  p.J1 *= 1.10;
  p.J2 *= 0.88;
  p.viscous = {0.05, 0.06, 0.03, 0.04};
  return p;
}

/// The paper scenario with the true plant `truth`, nominal = the paper's values.
inline Scenario TestScenario(const ModelParams& truth, bool disturbance = true) {
  Scenario s = PaperScenario();
  s.plant = truth;
  s.nominal = ModelParams{};
  s.disturbance.enabled = disturbance;
  return s;
}

/// A fixed exciting trajectory (the design with a small budget, computed once per channel set).
inline ExcitationTrajectory TestTrajectory(double duration,
                                           std::array<bool, 4> enabled = {true, true, true, true}) {
  ExcitationDesignOptions o;
  o.period = 5.0;
  o.harmonics = 4;
  o.duration = duration;
  o.ramp = 0.5;
  o.budget = 300;
  o.starts = 1;
  o.points = 100;
  o.seed = 3;
  o.enabled = enabled;
  ExcitationDesign d = DesignExcitation(ModelParams{}, ExcitationLimits{}, o);
  return d.trajectory;
}

struct NoiseLevels {
  double q = 0.0;      ///< [m, rad] on every q component
  double v = 0.0;      ///< [rad/s]
  double tau = 0.0;    ///< [N·m]
  double force = 0.0;  ///< [N]
};

/// Adds independent Gaussian noise (counter-based, reproducible) to a copy of the rows.
inline std::vector<LogSample> AddNoise(std::vector<LogSample> rows, const NoiseLevels& n,
                                       std::uint64_t seed) {
  const std::uint64_t key = Mix64(seed ^ 0x746573746e6f6973ULL);
  std::uint64_t m = 0;
  for (LogSample& r : rows) {
    for (int i = 0; i < 5; ++i) r.q[i] += n.q * CounterNormal(key, m++);
    for (int i = 0; i < 4; ++i) r.v[i] += n.v * CounterNormal(key, m++);
    for (int i = 0; i < 4; ++i) r.tau[i] += n.tau * CounterNormal(key, m++);
    for (int i = 0; i < 2; ++i) r.force[i] += n.force * CounterNormal(key, m++);
  }
  return rows;
}

/// A log object from rows (one segment), as ParseIdentificationLog would give.
inline IdentificationLog MakeLog(const std::vector<LogSample>& rows, bool has_force = true) {
  IdentificationLog log;
  log.source = "test-log";
  log.samples = rows;
  log.has_force = has_force;
  log.data_rows = rows.size();
  log.segment_starts = {0};
  for (std::size_t i = 0; i < rows.size(); ++i) log.lines.push_back(i + 2);
  std::vector<double> steps;
  for (std::size_t i = 1; i < rows.size(); ++i) steps.push_back(rows[i].t - rows[i - 1].t);
  std::sort(steps.begin(), steps.end());
  log.median_step = steps[steps.size() / 2];
  log.min_step = steps.front();
  log.max_step = steps.back();
  if (!has_force) {
    for (LogSample& s : log.samples) s.force.setZero();
  }
  return log;
}

/// The true value of what the estimate of parameter `index` stands for: itself, or for a base
/// parameter with dependent ones the combination with the dependents at their prior values.
inline double TrueValueOf(const IdentificationResult& r, int index, const ModelParams& truth) {
  IdentifiedParameters<double> t;
  t.model = truth;
  double value = IdentificationParameterValue(t, index);
  for (const IdentifiedCombination& c : r.combinations) {
    if (c.terms.front().index != index) continue;
    for (std::size_t k = 1; k < c.terms.size(); ++k) {
      const int j = c.terms[k].index;
      value += c.terms[k].coefficient *
               (IdentificationParameterValue(t, j) - IdentificationParameterValue(r.prior, j));
    }
  }
  return value;
}

}  // namespace adrc::testing_util
