#include "optim/identification/identifier.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "optim/identification/equation_error.h"
#include "optim/identification/motion_excitation.h"
#include "optim/identification/output_error.h"
#include "src/common/input_error.h"
#include "src/common/number_format.h"

namespace adrc {

std::vector<int> DefaultIdentificationParameters() {
  return ParseIdentificationParameterList("default");
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string FormatCoefficient(double c) {
  std::ostringstream os;
  os.precision(4);
  os << c;
  return os.str();
}

std::string CombinationExpression(const std::vector<CombinationTerm>& terms) {
  std::string out;
  for (std::size_t k = 0; k < terms.size(); ++k) {
    const double c = terms[k].coefficient;
    const std::string name(kIdentificationParameterNames[static_cast<std::size_t>(terms[k].index)]);
    const bool unit = std::abs(std::abs(c) - 1.0) < 1e-3;
    if (k == 0) {
      out += unit ? (c < 0 ? "-" : "") + name : FormatCoefficient(c) + " " + name;
    } else {
      out += c < 0 ? " - " : " + ";
      out += unit ? name : FormatCoefficient(std::abs(c)) + " " + name;
    }
  }
  return out;
}

std::string Percent(double x) {
  if (!std::isfinite(x)) return "unbounded";
  std::ostringstream os;
  os.precision(3);
  os << 100.0 * x << " %";
  return os.str();
}

// The requested parameter indices (the default set when none are given), checked.
std::vector<int> RequestedParameters(const IdentificationOptions& options) {
  const std::vector<int> requested =
      options.parameters.empty() ? DefaultIdentificationParameters() : options.parameters;
  for (int idx : requested) {
    if (idx < 0 || idx >= kNumIdentificationParameters || idx == kGravityIndex) {
      throw InputError("parameter index " + std::to_string(idx) + " cannot be identified");
    }
  }
  return requested;
}

// Step 1: the equations, at least max(10, ⌈5p / m⌉) of them; warns when windows overlap.
EquationSampleSet BuildEquations(const IdentificationLog& log, const IdentificationOptions& options,
                                 int p, int m, std::vector<std::string>* warnings) {
  EquationSampleSet set =
      BuildEquationSamples(log, options.differentiator, options.coulomb_velocity);
  const std::size_t count = set.data.equations.size();
  const int window = 2 * set.half_width + 1;
  const std::size_t needed =
      std::max<std::size_t>(10, static_cast<std::size_t>((5 * p + m - 1) / m));
  if (count < needed) {
    throw InputError(log.source + ": too few samples: " + std::to_string(log.size()) +
                     " rows give " + std::to_string(count) + " equations (one every " +
                     std::to_string(set.stride) + " samples, window " + std::to_string(window) +
                     " samples); identifying " + std::to_string(p) + " parameters needs at least " +
                     std::to_string(needed) +
                     " (supply a longer log, or a smaller --stride or --window)");
  }
  if (set.stride < window) {
    warnings->push_back(
        "--stride " + std::to_string(set.stride) + " is shorter than the window (" +
        std::to_string(window) +
        " samples): neighbouring equations share data, their errors are correlated and the "
        "reported standard deviations are optimistic (by up to sqrt(window/stride))");
  }
  return set;
}

// Every requested parameter at its prior value (std NaN), in request order.
std::vector<ParameterEstimate> PriorEstimates(const IdentifiedParameters<double>& prior,
                                              const ParameterScaling& scaling) {
  std::vector<ParameterEstimate> out;
  for (std::size_t j = 0; j < scaling.indices.size(); ++j) {
    ParameterEstimate e;
    e.index = scaling.indices[j];
    e.name = std::string(kIdentificationParameterNames[static_cast<std::size_t>(e.index)]);
    e.prior = IdentificationParameterValue(prior, e.index);
    e.scale = scaling.scale[j];
    e.estimate = e.prior;
    e.std = kNaN;
    out.push_back(e);
  }
  return out;
}

// InputError when the base set is empty, with the RMS velocity of every motion.
void RequireIdentifiableParameter(const std::string& source, const IdentificationResult& result) {
  if (!result.identifiability.base.empty()) return;
  std::ostringstream os;
  os << source << ": no requested parameter is identifiable from this log (";
  for (const MotionExcitation& e : result.excitation) {
    os << e.name << ": rms " << FormatNumber(e.rms_velocity) << " " << e.unit << "; ";
  }
  os << "does the robot move?)";
  throw InputError(os.str());
}

// Why dependent parameter k (of ia.dependent) is held at its prior value.
std::string DependenceReason(const IdentifiabilityAnalysis& ia, std::size_t k,
                             const std::vector<ParameterEstimate>& parameters,
                             const IdentifiabilityOptions& options) {
  const ParameterEstimate& e = parameters[static_cast<std::size_t>(ia.dependent[k])];
  std::ostringstream os;
  switch (ia.dependence[k]) {
    case DependenceKind::kNotExcited:
      os << "has no effect on the residuals of this log (not excited)";
      break;
    case DependenceKind::kLinearlyDependent: {
      std::vector<std::string> partners;
      for (std::size_t b = 0; b < ia.base.size(); ++b) {
        if (std::abs(ia.beta(static_cast<Eigen::Index>(b), static_cast<Eigen::Index>(k))) > 1e-3) {
          partners.push_back(parameters[static_cast<std::size_t>(ia.base[b])].name);
        }
      }
      if (partners.empty()) {
        os << "is linearly dependent on the other parameters in this log";
      } else {
        os << "cannot be separated from ";
        for (std::size_t i = 0; i < partners.size(); ++i) os << (i ? ", " : "") << partners[i];
        os << " (only their combination acts on this log)";
      }
      break;
    }
    case DependenceKind::kNoiseDominated:
      os << "is not excited above the measurement noise: "
         << Percent(ia.noise_fraction[static_cast<std::size_t>(ia.dependent[k])])
         << " of its regressor is noise (errors in variables would shrink its estimate "
            "towards 0; the limit is "
         << Percent(options.max_noise_fraction) << ")";
      break;
    case DependenceKind::kPoorlyExcited:
      os << "is poorly excited: identified together with the others its standard deviation "
            "would be "
         << Percent(ia.dependent_scaled_std[k]) << " of its scale " << FormatNumber(e.scale)
         << " (the limit is " << Percent(options.max_scaled_std) << ")";
      break;
  }
  os << "; held at the prior value " << FormatNumber(e.prior);
  return os.str();
}

// Marks the dependent parameters not identifiable, with their reasons, and warns about them
// and about every motion the log does not excite.
void MarkDependentParameters(const IdentifiabilityOptions& options, IdentificationResult* result) {
  const IdentifiabilityAnalysis& ia = result->identifiability;
  for (std::size_t k = 0; k < ia.dependent.size(); ++k) {
    ParameterEstimate& e = result->parameters[static_cast<std::size_t>(ia.dependent[k])];
    e.status = EstimateStatus::kNotIdentifiable;
    e.reason = DependenceReason(ia, k, result->parameters, options);
    result->warnings.push_back(e.name + " is not identifiable from this log: " + e.reason);
  }
  for (const MotionExcitation& e : result->excitation) {
    if (!e.moving) {
      result->warnings.push_back(
          "the log does not excite the " + e.name + " (rms " + FormatNumber(e.rms_velocity) + " " +
          e.unit + ", rms acceleration " + FormatNumber(e.rms_acceleration) + " " + e.unit + "/s)");
    }
  }
}

// --strict: InputError naming what the log failed to excite. Not counted: m1 next to m0, which
// no log can separate (both masses act only at C; the model sees m0 + m1), so --strict works
// with the default parameter list.
void CheckStrict(const std::string& source, const IdentificationResult& result) {
  const IdentifiabilityAnalysis& ia = result.identifiability;
  bool has_m0 = false;
  for (const ParameterEstimate& e : result.parameters) has_m0 = has_m0 || e.name == "m0";
  std::ostringstream os;
  int failures = 0;
  for (std::size_t k = 0; k < ia.dependent.size(); ++k) {
    const ParameterEstimate& e = result.parameters[static_cast<std::size_t>(ia.dependent[k])];
    if (e.name == "m1" && has_m0 && ia.dependence[k] == DependenceKind::kLinearlyDependent) {
      continue;
    }
    os << (failures++ ? "; " : "") << e.name << " " << e.reason;
  }
  if (failures > 0) throw InputError(source + ": --strict: " + os.str());
}

// The pass-2 estimates and standard deviations of the base parameters; warns about estimates
// on their lower bound and about regressors with a noticeable noise part.
void RecordBaseEstimates(const EquationErrorPass2& pass2, IdentificationResult* result) {
  const IdentifiabilityAnalysis& ia = result->identifiability;
  for (std::size_t b = 0; b < ia.base.size(); ++b) {
    ParameterEstimate& e = result->parameters[static_cast<std::size_t>(ia.base[b])];
    e.estimate = IdentificationParameterValue(result->estimate, e.index);
    const Eigen::Index i = static_cast<Eigen::Index>(b);
    e.std = std::sqrt(std::max(0.0, result->covariance(i, i)));
    e.at_bound = pass2.x[b] <= pass2.lower[b] * (1.0 + 1e-9) + 1e-15;
    if (e.at_bound) {
      result->warnings.push_back(
          e.name + " = " + FormatNumber(e.estimate) +
          " sits on its lower bound (the unconstrained fit would go below it: the true "
          "value is at or near the bound, or the model is wrong); its std is not meaningful");
    }
  }
  for (int b : ia.base) {
    const double f = ia.noise_fraction[static_cast<std::size_t>(b)];
    if (f > 0.005) {
      result->warnings.push_back(
          result->parameters[static_cast<std::size_t>(b)].name + ": about " + Percent(f) +
          " of its regressor is measurement noise; the estimate may be biased towards 0 by about "
          "as much (errors in variables); a longer --window reduces it");
    }
  }
}

// The combinations the base estimates stand for (identifiability.h, step 4), dependent
// parameters at their prior values.
std::vector<IdentifiedCombination> IdentifiedCombinations(
    const std::vector<ParameterEstimate>& parameters, const IdentifiabilityAnalysis& ia) {
  std::vector<IdentifiedCombination> out;
  for (std::size_t b = 0; b < ia.base.size(); ++b) {
    IdentifiedCombination c;
    const ParameterEstimate& eb = parameters[static_cast<std::size_t>(ia.base[b])];
    c.terms.push_back({eb.index, 1.0});
    c.value = eb.estimate;
    for (std::size_t k = 0; k < ia.dependent.size(); ++k) {
      const double beta = ia.beta(static_cast<Eigen::Index>(b), static_cast<Eigen::Index>(k));
      if (!(std::abs(beta) > 1e-3)) continue;
      const ParameterEstimate& ed = parameters[static_cast<std::size_t>(ia.dependent[k])];
      const double coef = beta * eb.scale / ed.scale;
      c.terms.push_back({ed.index, coef});
      c.value += coef * ed.prior;
    }
    if (c.terms.size() < 2) continue;
    c.expression = CombinationExpression(c.terms);
    c.std = eb.std;
    out.push_back(c);
  }
  return out;
}

// Warnings from the equation fit (correlated errors) and from unusable Ceres solves.
void WarnAboutFitAndSolves(IdentificationResult* result) {
  for (const CoordinateFit& f : result->fit) {
    // (Not for residuals at the round-off level of noise-free data.)
    if (std::abs(f.lag1_autocorrelation) > 0.5 && std::isfinite(f.r2) && 1.0 - f.r2 > 1e-10) {
      result->warnings.push_back(
          "the equation errors of " + f.name + " are correlated (lag-1 autocorrelation " +
          FormatNumber(std::round(f.lag1_autocorrelation * 1000) / 1000) +
          "): model error or unmodelled dynamics; the standard deviations may be optimistic");
    }
  }
  for (const CeresRunSummary& s : result->ceres) {
    if (!s.usable) result->warnings.push_back("Ceres (" + s.stage + "): " + s.message);
  }
}

// Pass 2's estimate, σ̂² and covariance into the result.
void TakePass2(const EquationErrorPass2& pass2, IdentificationResult* result) {
  result->ceres.push_back(pass2.summary);
  result->estimate = pass2.estimate;
  result->num_downweighted = pass2.num_downweighted;
  result->residual_variance_factor = pass2.residual_variance_factor;
  if (!pass2.covariance_computed) {
    result->warnings.push_back("ceres::Covariance failed; standard deviations are unavailable");
  }
  result->covariance = pass2.covariance.covariance;
  result->correlation = pass2.covariance.correlation;
}

}  // namespace

IdentificationResult Identify(const IdentificationLog& log,
                              const IdentifiedParameters<double>& prior,
                              const IdentificationOptions& options) {
  const auto wall0 = std::chrono::steady_clock::now();
  IdentificationResult result;
  result.prior = prior;
  result.estimate = prior;
  result.method = options.method;
  const std::vector<int> requested = RequestedParameters(options);
  for (int idx : requested) result.kinematics = result.kinematics || IsKinematicParameter(idx);
  const int p = static_cast<int>(requested.size());
  result.equations = BuildEquations(log, options, p, result.kinematics ? 7 : 4, &result.warnings);
  const EquationData& data = result.equations.data;
  result.num_equations = data.equations.size();
  result.excitation = MeasureMotionExcitation(result.equations, prior.model);

  const ParameterScaling scaling = ScaleParameters(data, prior, requested);
  const EquationErrorPass1 pass1 =
      SolveEquationErrorPass1(data, prior, scaling, result.kinematics, options);
  result.affine_regressor = pass1.regressor.affine;
  result.ceres.push_back(pass1.summary);
  const Eigen::MatrixXd noise = NoiseJacobian(log, result.equations, pass1, scaling, options);
  result.identifiability =
      AnalyzeIdentifiability(pass1.jacobian, pass1.sigma2, options.identifiability,
                             noise.rows() == pass1.jacobian.rows() ? &noise : nullptr);
  result.parameters = PriorEstimates(prior, scaling);
  result.identified = result.identifiability.base;
  RequireIdentifiableParameter(log.source, result);
  MarkDependentParameters(options.identifiability, &result);
  if (options.strict) CheckStrict(log.source, result);

  const EquationErrorPass2 pass2 =
      SolveEquationErrorPass2(data, prior, scaling, pass1, result.identified, options);
  TakePass2(pass2, &result);
  RecordBaseEstimates(pass2, &result);
  result.combinations = IdentifiedCombinations(result.parameters, result.identifiability);
  result.fit =
      EquationFit(data, result.estimate, result.kinematics, pass1.sigma, &result.predicted_torque);
  WarnAboutFitAndSolves(&result);

  if (options.method == IdentificationMethod::kOutputError) {
    RefineByOutputError(log, options, &result);
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return result;
}

}  // namespace adrc
