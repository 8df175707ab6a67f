#include "optim/identification/excitation.h"

#include <ceres/jet.h>

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <numbers>
#include <stdexcept>

#include "optim/identification/identifiability.h"
#include "optim/identification/identification_model.h"
#include "optim/identification/identifier.h"
#include "src/common/input_error.h"
#include "src/common/number_format.h"
#include "src/sim/closed_loop_simulator.h"
#include "src/sim/counter_random.h"
#include "src/sim/disturbance_force.h"
#include "src/sim/robot_plant.h"

namespace adrc {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Quintic smoothstep S(s) = 10s³ − 15s⁴ + 6s⁵ on [0, 1] and its first two derivatives in s.
void Smoothstep(double s, double* e, double* de, double* dde) {
  if (s <= 0.0) {
    *e = *de = *dde = 0.0;
    return;
  }
  if (s >= 1.0) {
    *e = 1.0;
    *de = *dde = 0.0;
    return;
  }
  const double s2 = s * s, s3 = s2 * s;
  *e = s3 * (10.0 - 15.0 * s + 6.0 * s2);
  *de = 30.0 * s2 * (1.0 - 2.0 * s + s2);
  *dde = 60.0 * s * (1.0 - 3.0 * s + 2.0 * s2);
}

// Envelope e(t) = S(t/T_r) S((T − t)/T_r) and its time derivatives.
void Envelope(const ExcitationTrajectory& tr, double t, double* e, double* de, double* dde) {
  if (tr.ramp <= 0.0) {
    *e = 1.0;
    *de = *dde = 0.0;
    return;
  }
  double a, da, dda, b, db, ddb;
  Smoothstep(t / tr.ramp, &a, &da, &dda);
  Smoothstep((tr.duration - t) / tr.ramp, &b, &db, &ddb);
  da /= tr.ramp;
  dda /= tr.ramp * tr.ramp;
  db = -db / tr.ramp;
  ddb /= tr.ramp * tr.ramp;
  *e = a * b;
  *de = da * b + a * db;
  *dde = dda * b + 2.0 * da * db + a * ddb;
}

}  // namespace

ExcitationReference EvaluateExcitation(const ExcitationTrajectory& tr, const ModelParams& nominal,
                                       double t, bool envelope) {
  double e = 1.0, de = 0.0, dde = 0.0;
  if (envelope) Envelope(tr, t, &e, &de, &dde);
  const double omega = kTwoPi / tr.period;
  double vel[2] = {0, 0}, acc[2] = {0, 0};                      // V, ω
  double pos[2] = {0, 0}, rate[2] = {0, 0}, accel[2] = {0, 0};  // θ1, θ2
  for (int c = 0; c < 4; ++c) {
    const FourierChannel& ch = tr.channel[static_cast<std::size_t>(c)];
    double f = 0.0, df = 0.0, g = 0.0, dg = 0.0, ddg = 0.0;
    for (int k = 1; k <= tr.harmonics && k <= static_cast<int>(ch.a.size()); ++k) {
      const double w = k * omega;
      const double s = std::sin(w * t), co = std::cos(w * t);
      const double a = ch.a[static_cast<std::size_t>(k - 1)],
                   b = ch.b[static_cast<std::size_t>(k - 1)];
      f += a * s + b * co;
      df += w * (a * co - b * s);
      g += (a * s - b * co) / w;
      dg += a * co + b * s;
      ddg += w * (-a * s + b * co);
    }
    if (c < 2) {
      vel[c] = e * f;
      acc[c] = de * f + e * df;
    } else {
      pos[c - 2] = ch.center + e * g;
      rate[c - 2] = de * g + e * dg;
      accel[c - 2] = dde * g + 2.0 * de * dg + e * ddg;
    }
  }
  ExcitationReference ref;
  ref.speed = vel[0];
  ref.yaw_rate = vel[1];
  const double r = nominal.r, b = nominal.b;
  ref.v << (vel[0] - b * vel[1]) / r, (vel[0] + b * vel[1]) / r, rate[0], rate[1];
  ref.vdot << (acc[0] - b * acc[1]) / r, (acc[0] + b * acc[1]) / r, accel[0], accel[1];
  ref.theta1 = pos[0];
  ref.theta2 = pos[1];
  return ref;
}

namespace {

// Whitened regressor rows (4 per point) in scaled parameter units, by forward-mode Jets.
template <int N>
Eigen::MatrixXd RegressorT(const std::vector<EquationSample>& points, const ModelParams& nominal,
                           const std::vector<int>& params, const std::array<double, 4>& row_scale) {
  using J = ceres::Jet<double, N>;
  IdentifiedParameters<double> base;
  base.model = nominal;
  IdentifiedParameters<J> p = base.Cast<J>();
  const int np = static_cast<int>(params.size());
  for (int i = 0; i < np; ++i) {
    const int idx = params[static_cast<std::size_t>(i)];
    double s = std::abs(IdentificationParameterValue(base, idx));
    if (!(s > 0.0)) s = 0.1;
    J theta(s);
    theta.v[i] = s;  // ∂θ/∂x = s (x = θ/s)
    IdentificationParameterByIndex(p, idx) = theta;
  }
  Eigen::MatrixXd W(4 * static_cast<Eigen::Index>(points.size()), np);
  for (std::size_t m = 0; m < points.size(); ++m) {
    const Vec4<J> r = PointDynamicsResidual(p, points[m].q, points[m].v, points[m].vdot,
                                            Vec4<double>::Zero(), Vec2<double>::Zero(), 0.01);
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < np; ++j) {
        W(static_cast<Eigen::Index>(4 * m) + i, j) =
            r[i].v[j] / row_scale[static_cast<std::size_t>(i)];
      }
    }
  }
  return W;
}

Eigen::MatrixXd Regressor(const std::vector<EquationSample>& points, const ModelParams& nominal,
                          const std::vector<int>& params, const std::array<double, 4>& row_scale) {
  const std::size_t n = params.size();
  if (n <= 4) return RegressorT<4>(points, nominal, params, row_scale);
  if (n <= 8) return RegressorT<8>(points, nominal, params, row_scale);
  if (n <= 12) return RegressorT<12>(points, nominal, params, row_scale);
  if (n <= 16) return RegressorT<16>(points, nominal, params, row_scale);
  return RegressorT<20>(points, nominal, params, row_scale);
}

struct DesignPoints {
  std::vector<EquationSample> samples;
  double penalty = 0.0;
  double max_violation = 0.0;
};

DesignPoints SamplePeriod(const ExcitationTrajectory& tr, const ModelParams& nominal,
                          const ExcitationLimits& limits, int points) {
  DesignPoints out;
  out.samples.reserve(static_cast<std::size_t>(points));
  double sum = 0.0;
  auto violation = [&](double value, double limit) {
    const double v = std::max(0.0, std::abs(value) / limit - 1.0);
    sum += v * v;
    out.max_violation = std::max(out.max_violation, v);
  };
  const double mid2 = 0.5 * (limits.theta2_min + limits.theta2_max);
  const double half2 = 0.5 * (limits.theta2_max - limits.theta2_min);
  for (int m = 0; m < points; ++m) {
    const double t = tr.period * m / points;
    const ExcitationReference ref = EvaluateExcitation(tr, nominal, t, false);
    EquationSample s;
    s.t = t;
    s.q << 0.0, 0.0, 0.0, ref.theta1, ref.theta2;
    s.v = ref.v;
    s.vdot = ref.vdot;
    const ReducedDynamics<double> dyn = ComputeReducedDynamics(nominal, s.q, s.v);
    const Eigen::Vector4d tau = dyn.mass * s.vdot + dyn.bias;
    violation(ref.speed, limits.max_speed);
    violation(ref.yaw_rate, limits.max_yaw_rate);
    violation(ref.v[2], limits.max_joint_rate);
    violation(ref.v[3], limits.max_joint_rate);
    violation(ref.theta1 - tr.channel[kExciteTheta1].center, limits.theta1_range);
    violation(ref.theta2 - mid2, half2);
    for (int i = 0; i < 4; ++i) violation(tau[i], limits.max_torque[static_cast<std::size_t>(i)]);
    out.samples.push_back(s);
  }
  out.penalty = 1e3 * sum / points;
  return out;
}

std::array<double, 4> RowScale(const ExcitationLimits& limits) { return limits.max_torque; }

// Packing of the design vector: channel-major, a then b.
void Unpack(const std::vector<double>& x, const std::array<bool, 4>& enabled,
            ExcitationTrajectory* tr) {
  std::size_t k = 0;
  for (int c = 0; c < 4; ++c) {
    FourierChannel& ch = tr->channel[static_cast<std::size_t>(c)];
    ch.a.assign(static_cast<std::size_t>(tr->harmonics), 0.0);
    ch.b.assign(static_cast<std::size_t>(tr->harmonics), 0.0);
    if (!enabled[static_cast<std::size_t>(c)]) continue;
    for (int h = 0; h < tr->harmonics; ++h) ch.a[static_cast<std::size_t>(h)] = x[k++];
    for (int h = 0; h < tr->harmonics; ++h) ch.b[static_cast<std::size_t>(h)] = x[k++];
  }
}

double ChannelLimit(const ExcitationLimits& l, int c) {
  switch (c) {
    case kExciteSpeed:
      return l.max_speed;
    case kExciteYawRate:
      return l.max_yaw_rate;
    default:
      return l.max_joint_rate;
  }
}

}  // namespace

ExcitationQuality EvaluateExcitationQuality(const ExcitationTrajectory& trajectory,
                                            const ModelParams& nominal,
                                            const ExcitationLimits& limits,
                                            const std::vector<int>& parameters, int points) {
  const DesignPoints dp = SamplePeriod(trajectory, nominal, limits, points);
  const Eigen::MatrixXd W = Regressor(dp.samples, nominal, parameters, RowScale(limits));
  ExcitationQuality q;
  q.condition_number = EquilibratedConditionNumber(W);
  q.max_violation = dp.max_violation;
  q.penalty = dp.penalty;
  return q;
}

std::string ExcitationDesignOptions::Validate() const {
  if (!(period > 0.0)) return "--period must be > 0";
  if (harmonics < 1 || harmonics > 20) return "--harmonics must be in 1 … 20";
  if (!(duration > 2.0 * ramp)) {
    return "--duration = " + FormatNumber(duration) + " s: must be > " + FormatNumber(2.0 * ramp) +
           " s (the motion fades in over the first " + FormatNumber(ramp) +
           " s and out over the last " + FormatNumber(ramp) + " s)";
  }
  if (!(duration <= kMaxExcitationDuration)) {
    return "--duration = " + FormatNumber(duration) +
           " s: must be <= " + FormatNumber(kMaxExcitationDuration) +
           " s (one hour of log; split longer experiments)";
  }
  if (budget < 1) return "--budget must be >= 1";
  if (starts < 1) return "--starts = " + std::to_string(starts) + ": must be >= 1";
  if (points < 10) return "the design needs at least 10 points per period";
  if (std::find(enabled.begin(), enabled.end(), true) == enabled.end()) {
    return "the excitation has no enabled channel";
  }
  return "";
}

namespace {

// The trajectory's timing and the angle channels' centres (the pitch range's middle).
ExcitationTrajectory InitialTrajectory(const ExcitationDesignOptions& o,
                                       const ExcitationLimits& limits) {
  ExcitationTrajectory tr;
  tr.period = o.period;
  tr.harmonics = o.harmonics;
  tr.ramp = o.ramp;
  tr.duration = o.duration;
  tr.channel[kExciteTheta1].center = 0.0;
  tr.channel[kExciteTheta2].center = 0.5 * (limits.theta2_min + limits.theta2_max);
  return tr;
}

// Bounds of the design vector: every coefficient of an enabled channel within ± its limit.
struct DesignBounds {
  std::vector<double> lo, hi;
  int size() const { return static_cast<int>(lo.size()); }
};

DesignBounds Bounds(const ExcitationDesignOptions& o, const ExcitationLimits& limits) {
  DesignBounds bounds;
  for (int c = 0; c < 4; ++c) {
    if (!o.enabled[static_cast<std::size_t>(c)]) continue;
    const double lim = ChannelLimit(limits, c);
    for (int h = 0; h < 2 * o.harmonics; ++h) {
      bounds.lo.push_back(-lim);
      bounds.hi.push_back(lim);
    }
  }
  return bounds;
}

// Random starts: coefficients uniform in ±0.6 lim / N (so that the sum stays near the limit),
// drawn from one counter-based stream of the seed.
class RandomStarts {
 public:
  RandomStarts(const ExcitationDesignOptions& o, const ExcitationLimits& limits, int n)
      : o_(o), limits_(limits), n_(n), key_(Mix64(o.seed ^ 0x6578636974652121ULL)) {}  // "excite!!"

  std::vector<double> Next() {
    std::vector<double> x(static_cast<std::size_t>(n_));
    std::size_t k = 0;
    for (int c = 0; c < 4; ++c) {
      if (!o_.enabled[static_cast<std::size_t>(c)]) continue;
      const double lim = ChannelLimit(limits_, c);
      for (int h = 0; h < 2 * o_.harmonics; ++h) {
        x[k++] = 0.6 * lim / o_.harmonics * (2.0 * CounterUniform(key_, counter_++) - 1.0);
      }
    }
    return x;
  }

 private:
  const ExcitationDesignOptions& o_;
  const ExcitationLimits& limits_;
  int n_;
  std::uint64_t key_;
  std::uint64_t counter_ = 0;
};

// The separable parameter set: the base columns of the regressor of one random design (the
// dependent ones, such as m1 next to m0, no trajectory can fix). Fills the design's names.
std::vector<int> SeparableParameters(const std::vector<double>& x, const ModelParams& nominal,
                                     const ExcitationLimits& limits,
                                     const ExcitationDesignOptions& o,
                                     const std::vector<int>& params, ExcitationTrajectory* tr,
                                     ExcitationDesign* design) {
  Unpack(x, o.enabled, tr);
  const DesignPoints dp = SamplePeriod(*tr, nominal, limits, o.points);
  const Eigen::MatrixXd W = Regressor(dp.samples, nominal, params, RowScale(limits));
  IdentifiabilityOptions io;
  io.max_scaled_std = std::numeric_limits<double>::infinity();
  const IdentifiabilityAnalysis ia = AnalyzeIdentifiability(W, 1.0, io);
  std::vector<int> design_params;
  for (int col : ia.base) design_params.push_back(params[static_cast<std::size_t>(col)]);
  for (int col : ia.dependent) {
    design->inseparable_parameters.emplace_back(
        kIdentificationParameterNames[static_cast<std::size_t>(
            params[static_cast<std::size_t>(col)])]);
  }
  for (int idx : design_params) {
    design->design_parameters.emplace_back(
        kIdentificationParameterNames[static_cast<std::size_t>(idx)]);
  }
  return design_params;
}

// f(a, b) = log10 κ(W̃) (20 when κ is not finite) + the limit penalty; counts its evaluations.
class DesignObjective {
 public:
  DesignObjective(const ModelParams& nominal, const ExcitationLimits& limits,
                  const ExcitationDesignOptions& o, const std::vector<int>& params,
                  ExcitationTrajectory* tr)
      : nominal_(nominal), limits_(limits), o_(o), params_(params), tr_(tr) {}

  double operator()(const std::vector<double>& x) {
    ++evaluations_;
    Unpack(x, o_.enabled, tr_);
    const DesignPoints dp = SamplePeriod(*tr_, nominal_, limits_, o_.points);
    const Eigen::MatrixXd W = Regressor(dp.samples, nominal_, params_, RowScale(limits_));
    const double kappa = EquilibratedConditionNumber(W);
    const double f = std::isfinite(kappa) ? std::log10(kappa) : 20.0;
    return f + dp.penalty;
  }
  int evaluations() const { return evaluations_; }

  static double Trampoline(const std::vector<double>& x, std::vector<double>&, void* self) {
    return (*static_cast<DesignObjective*>(self))(x);
  }

 private:
  const ModelParams& nominal_;
  const ExcitationLimits& limits_;
  const ExcitationDesignOptions& o_;
  const std::vector<int>& params_;
  ExcitationTrajectory* tr_;
  int evaluations_ = 0;
};

// One BOBYQA run from x (improved in place) with `max_evaluations`; returns the final f and
// sets the result's name (or "stopped: …" when NLopt throws).
double MinimizeFrom(DesignObjective* objective, const DesignBounds& bounds, int max_evaluations,
                    double f0, std::vector<double>* x, std::string* nlopt_result) {
  const int n = bounds.size();
  nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(n));
  opt.set_lower_bounds(bounds.lo);
  opt.set_upper_bounds(bounds.hi);
  opt.set_min_objective(&DesignObjective::Trampoline, objective);
  opt.set_maxeval(max_evaluations);
  opt.set_xtol_rel(1e-6);
  std::vector<double> step(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    step[static_cast<std::size_t>(i)] = 0.1 * bounds.hi[static_cast<std::size_t>(i)];
  opt.set_initial_step(step);
  double f = f0;
  try {
    const nlopt::result res = opt.optimize(*x, f);
    *nlopt_result = res == nlopt::MAXEVAL_REACHED ? "MAXEVAL_REACHED"
                    : res == nlopt::XTOL_REACHED  ? "XTOL_REACHED"
                    : res == nlopt::FTOL_REACHED  ? "FTOL_REACHED"
                                                  : "SUCCESS";
  } catch (const std::exception& e) {
    *nlopt_result = std::string("stopped: ") + e.what();
  }
  return f;
}

}  // namespace

ExcitationDesign DesignExcitation(const ModelParams& nominal, const ExcitationLimits& limits,
                                  const ExcitationDesignOptions& o) {
  if (const std::string err = o.Validate(); !err.empty()) throw InputError(err);
  const std::vector<int> params =
      o.parameters.empty() ? DefaultIdentificationParameters() : o.parameters;
  ExcitationDesign design;
  ExcitationTrajectory tr = InitialTrajectory(o, limits);
  const DesignBounds bounds = Bounds(o, limits);
  const int n = bounds.size();
  RandomStarts random_starts(o, limits, n);
  const std::vector<int> design_params =
      SeparableParameters(random_starts.Next(), nominal, limits, o, params, &tr, &design);
  if (design_params.empty()) throw InputError("no parameter can be excited with these channels");

  DesignObjective objective(nominal, limits, o, design_params, &tr);
  const int starts = std::max(1, o.starts);
  const int per_start = std::max(2 * n + 2, o.budget / starts);
  double best_f = std::numeric_limits<double>::infinity();
  std::vector<double> best_x;
  double best_initial = std::numeric_limits<double>::infinity();
  for (int s = 0; s < starts; ++s) {
    std::vector<double> x = random_starts.Next();
    const double f0 = objective(x);
    best_initial = std::min(best_initial, f0);
    const double f = MinimizeFrom(&objective, bounds, per_start, f0, &x, &design.nlopt_result);
    if (f < best_f) {
      best_f = f;
      best_x = x;
    }
  }
  design.evaluations = objective.evaluations();
  Unpack(best_x, o.enabled, &tr);
  design.trajectory = tr;
  const ExcitationQuality q =
      EvaluateExcitationQuality(tr, nominal, limits, design_params, o.points);
  design.condition_number = q.condition_number;
  design.max_violation = q.max_violation;
  design.initial_condition_number = std::pow(10.0, std::min(best_initial, 300.0));
  return design;
}

namespace {

// Joint-space computed torque on the nominal model, τ = M̂r (v̇_r + K_d e_v + K_p e_p) + ĥ,
// clipped to ± tau_max; accumulates the peak torque, the squared velocity errors and the
// saturated steps.
Eigen::Vector4d TrackingTorque(const ModelParams& nominal, const ExcitationReference& ref,
                               const LogSample& s, const Eigen::Vector2d& wheel_error, double kp,
                               double kd, const std::array<double, 4>& tau_max,
                               ExcitationRunStats* st, double* sq) {
  const Eigen::Vector4d ev = ref.v - s.v;
  Eigen::Vector4d ep;
  ep << wheel_error[0], wheel_error[1], ref.theta1 - s.q[kTheta1], ref.theta2 - s.q[kTheta2];
  const Eigen::Vector4d a = ref.vdot + kd * ev + kp * ep;
  const ReducedDynamics<double> dyn = ComputeReducedDynamics(nominal, s.q, s.v);
  Eigen::Vector4d tau = dyn.mass * a + dyn.bias;
  bool saturated = false;
  for (int i = 0; i < 4; ++i) {
    const double lim = tau_max[static_cast<std::size_t>(i)];
    if (std::abs(tau[i]) > lim) {
      tau[i] = std::copysign(lim, tau[i]);
      saturated = true;
    }
    st->peak_torque[i] = std::max(st->peak_torque[i], std::abs(tau[i]));
    sq[i] += ev[i] * ev[i];
  }
  if (saturated) ++st->saturated_steps;
  return tau;
}

}  // namespace

std::vector<LogSample> SimulateExcitation(const Scenario& scenario,
                                          const ExcitationTrajectory& trajectory,
                                          const ExcitationLimits& limits, std::uint64_t seed,
                                          ExcitationRunStats* stats, double natural_frequency) {
  const double hp = scenario.simulation.plant_step;
  const double hc = scenario.controller.sample_time;
  const long substeps = std::max(1L, std::lround(hc / hp));
  const long steps = std::lround(trajectory.duration / hc) + 1;
  const DisturbanceForce force(scenario.disturbance, hp, seed);
  const double kp = natural_frequency * natural_frequency, kd = 2.0 * natural_frequency;
  std::array<double, 4> tau_max;
  for (int i = 0; i < 4; ++i)
    tau_max[static_cast<std::size_t>(i)] = 1.5 * limits.max_torque[static_cast<std::size_t>(i)];

  PlantState start;
  start.q << 0.0, 0.0, 0.0, trajectory.channel[kExciteTheta1].center,
      trajectory.channel[kExciteTheta2].center;
  start.v.setZero();
  RobotPlant robot(scenario, seed, start);
  const PlantState& x = robot.x;
  Eigen::Vector2d wheel_error = Eigen::Vector2d::Zero();  // ∫ (v_r − v) for the wheels
  std::vector<LogSample> log;
  log.reserve(static_cast<std::size_t>(steps));
  ExcitationRunStats local;
  ExcitationRunStats& st = stats != nullptr ? *stats : local;
  st = ExcitationRunStats{};
  double sq[4] = {0, 0, 0, 0};
  for (long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * hc;
    LogSample s;
    s.t = t;
    const SensorReading& reading = robot.Measure(k);
    s.q = reading.q;
    s.v = reading.v;
    const ExcitationReference ref = EvaluateExcitation(trajectory, scenario.nominal, t);
    const Eigen::Vector4d tau =
        TrackingTorque(scenario.nominal, ref, s, wheel_error, kp, kd, tau_max, &st, sq);
    robot.drives.Command(tau);
    s.force = force.At(k * substeps);
    wheel_error += hc * (ref.v - s.v).head<2>();
    Eigen::Vector4d applied_sum = Eigen::Vector4d::Zero();
    for (long j = 0; j < substeps; ++j) {
      const Eigen::Vector4d& applied = robot.drives.Step();
      applied_sum += applied;
      robot.Advance(scenario.plant, hp, applied, force.At(k * substeps + j));
    }
    // The torque the drives applied, averaged over the period (what a current sensor logs).
    s.tau = robot.drives.ideal() ? tau : (applied_sum / static_cast<double>(substeps)).eval();
    log.push_back(s);
    if (!x.q.allFinite() || !x.v.allFinite()) {
      throw std::runtime_error("the excitation simulation diverged at t = " + FormatNumber(t) +
                               " s (lower the limits or the disturbance)");
    }
  }
  for (int i = 0; i < 4; ++i)
    st.rms_tracking_error[i] = std::sqrt(sq[i] / static_cast<double>(steps));
  return log;
}

}  // namespace adrc
