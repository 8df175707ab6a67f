#include "src/batch/identified_distribution.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "src/common/number_format.h"

namespace adrc {

namespace {

const ModelParameterInfo& InfoOf(const std::string& name) {
  return kModelParameters[static_cast<std::size_t>(ParameterIndex(name))].info;
}

std::string AllowedNames() {
  std::string out;
  for (const auto& field : kModelParameters) {
    if (field.info.uncertain) out += (out.empty() ? "" : ", ") + std::string(field.info.name);
  }
  return out;
}

// "parameters.<name>…" problems of one entry, or empty.
std::string CheckParameter(const IdentifiedPlantDistribution::Parameter& p,
                           const std::vector<std::string>& seen) {
  const std::string field = "parameters." + p.name;
  const int index = ParameterIndex(p.name);
  if (index < 0 || !kModelParameters[static_cast<std::size_t>(index)].info.uncertain) {
    return field + ": not a parameter of the scenario's plant model (the simulated plant has no " +
           (p.name.rfind("coulomb", 0) == 0 ? "Coulomb friction; identify without it"
                                            : "such parameter") +
           "); allowed: " + AllowedNames();
  }
  if (std::find(seen.begin(), seen.end(), p.name) != seen.end()) {
    return field + ": listed twice";
  }
  const ParameterRange range = InfoOf(p.name).range;
  const bool ok = range == ParameterRange::kPositive ? p.estimate > 0.0 : p.estimate >= 0.0;
  if (!std::isfinite(p.estimate) || !ok) {
    return field + ".estimate = " + FormatNumber(p.estimate) + ": must be " +
           std::string(ParameterRangeText(range));
  }
  return {};
}

std::string MatrixEntry(Eigen::Index a, Eigen::Index b) {
  return "covariance.matrix[" + std::to_string(a) + "][" + std::to_string(b) + "]";
}

// Square, finite, non-negative diagonal, symmetric.
std::string CheckCovarianceEntries(const Eigen::MatrixXd& c, std::size_t k) {
  if (c.rows() != static_cast<Eigen::Index>(k) || c.cols() != static_cast<Eigen::Index>(k)) {
    return "covariance.matrix: " + std::to_string(c.rows()) + " x " + std::to_string(c.cols()) +
           ": must be " + std::to_string(k) + " x " + std::to_string(k) +
           " (one row and column per entry of covariance.parameters)";
  }
  for (Eigen::Index a = 0; a < c.rows(); ++a) {
    for (Eigen::Index b = 0; b < c.cols(); ++b) {
      if (!std::isfinite(c(a, b))) {
        return MatrixEntry(a, b) + " = " + FormatNumber(c(a, b)) + ": must be a finite number";
      }
    }
    if (c(a, a) < 0.0) {
      return MatrixEntry(a, a) + " = " + FormatNumber(c(a, a)) + ": must be >= 0 (a variance)";
    }
  }
  for (Eigen::Index a = 0; a < c.rows(); ++a) {
    for (Eigen::Index b = 0; b < a; ++b) {
      const double tol = kSymmetryTolerance * std::sqrt(c(a, a) * c(b, b));
      if (std::abs(c(a, b) - c(b, a)) > tol) {
        return MatrixEntry(b, a) + " = " + FormatNumber(c(b, a)) + ": must equal " +
               MatrixEntry(a, b) + " = " + FormatNumber(c(a, b)) +
               " (a covariance is symmetric, to a relative " + FormatNumber(kSymmetryTolerance) +
               ")";
      }
    }
  }
  return {};
}

std::string CheckPositiveSemiDefinite(const Eigen::MatrixXd& c) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(c, Eigen::EigenvaluesOnly);
  const Eigen::VectorXd& lambda = eig.eigenvalues();  // ascending
  const double lo = lambda[0], hi = lambda[lambda.size() - 1];
  if (lo < -kPsdTolerance * std::max(hi, 0.0)) {
    return "covariance.matrix: smallest eigenvalue " + FormatNumber(lo) +
           ": must be positive semi-definite (eigenvalues >= -" + FormatNumber(kPsdTolerance) +
           " x the largest, " + FormatNumber(hi) + ")";
  }
  return {};
}

}  // namespace

std::vector<std::string> IdentifiedPlantDistribution::Names() const {
  std::vector<std::string> names;
  for (const Parameter& p : identified) names.push_back(p.name);
  for (const Parameter& p : fallback) names.push_back(p.name);
  return names;
}

std::string ValidateIdentifiedDistribution(const IdentifiedPlantDistribution& d) {
  if (d.identified.empty()) {
    return "covariance.parameters = []: no identifiable parameter, so there is no distribution "
           "to sample (allowed: at least one parameter the identification determined; "
           "otherwise use --perturb)";
  }
  std::vector<std::string> seen;
  for (const auto* list : {&d.identified, &d.fallback}) {
    for (const IdentifiedPlantDistribution::Parameter& p : *list) {
      if (std::string err = CheckParameter(p, seen); !err.empty()) return err;
      seen.push_back(p.name);
    }
  }
  if (std::string err = CheckCovarianceEntries(d.covariance, d.identified.size()); !err.empty()) {
    return err;
  }
  if (std::string err = CheckPositiveSemiDefinite(d.covariance); !err.empty()) return err;
  if (!(d.fallback_percent >= 0.0 && d.fallback_percent <= kMaxFallbackPercent)) {
    return "fallback_percent = " + FormatNumber(d.fallback_percent) + ": must be in [0, " +
           FormatNumber(kMaxFallbackPercent) + "]";
  }
  if (d.coupling.rows() != static_cast<Eigen::Index>(d.identified.size()) ||
      d.coupling.cols() != static_cast<Eigen::Index>(d.fallback.size()) ||
      !d.coupling.allFinite()) {
    return "identifiability.combinations: coupling must be finite, identified x not identifiable";
  }
  return {};
}

Eigen::MatrixXd CovarianceFactor(const Eigen::MatrixXd& covariance) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(covariance);
  const Eigen::VectorXd sqrt_lambda = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return eig.eigenvectors() * sqrt_lambda.asDiagonal();
}

std::vector<double> IdentifiedDraw(const IdentifiedPlantDistribution& d, const Eigen::MatrixXd& l,
                                   const std::vector<double>& z, const std::vector<double>& u) {
  const std::size_t k = d.identified.size(), m = d.fallback.size();
  std::vector<double> v(k + m);
  const double f = d.fallback_percent / 100.0;
  for (std::size_t j = 0; j < m; ++j) {
    v[k + j] = d.fallback[j].estimate * (1.0 + f * (2.0 * u[j] - 1.0));
  }
  for (std::size_t b = 0; b < k; ++b) {
    double x = d.identified[b].estimate;
    for (std::size_t c = 0; c < k; ++c) {
      x += l(static_cast<Eigen::Index>(b), static_cast<Eigen::Index>(c)) * z[c];
    }
    for (std::size_t j = 0; j < m; ++j) {
      x -= d.coupling(static_cast<Eigen::Index>(b), static_cast<Eigen::Index>(j)) *
           (v[k + j] - d.fallback[j].estimate);
    }
    v[b] = x;
  }
  return v;
}

bool AcceptIdentifiedDraw(const IdentifiedPlantDistribution& d, std::vector<double>* values) {
  const std::vector<std::string> names = d.Names();
  const std::vector<double> estimates = IdentifiedEstimates(d);
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (InfoOf(names[i]).range != ParameterRange::kPositive) continue;
    if (!((*values)[i] >= kMinFractionOfEstimate * estimates[i])) return false;
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (InfoOf(names[i]).range == ParameterRange::kNonNegative) {
      (*values)[i] = std::max((*values)[i], 0.0);
    }
  }
  return true;
}

std::vector<double> IdentifiedEstimates(const IdentifiedPlantDistribution& d) {
  std::vector<double> e;
  for (const auto* list : {&d.identified, &d.fallback}) {
    for (const IdentifiedPlantDistribution::Parameter& p : *list) e.push_back(p.estimate);
  }
  return e;
}

}  // namespace adrc
