#include "optim/identification/identifiability.h"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace adrc {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::MatrixXd Columns(const Eigen::MatrixXd& J, const std::vector<int>& cols) {
  Eigen::MatrixXd out(J.rows(), static_cast<Eigen::Index>(cols.size()));
  for (std::size_t i = 0; i < cols.size(); ++i)
    out.col(static_cast<Eigen::Index>(i)) = J.col(cols[i]);
  return out;
}

// Upper-triangular R of a thin QR of J (same singular values as J).
Eigen::MatrixXd TriangularFactor(const Eigen::MatrixXd& J) {
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(J);
  const Eigen::Index p = J.cols();
  const Eigen::Index rows = std::min(J.rows(), p);
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(p, p);
  R.topRows(rows) = qr.matrixQR().topRows(rows).triangularView<Eigen::Upper>();
  return R;
}

// Scaled standard deviations σ √diag((JᵀJ)⁻¹) of a full-rank J.
Eigen::VectorXd ScaledStd(const Eigen::MatrixXd& J, double sigma2) {
  const Eigen::MatrixXd R = TriangularFactor(J);
  const Eigen::Index p = R.cols();
  const Eigen::MatrixXd Rinv =
      R.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(p, p));
  Eigen::VectorXd out(p);
  for (Eigen::Index i = 0; i < p; ++i) {
    out[i] = std::sqrt(sigma2 * Rinv.row(i).squaredNorm());
    if (!std::isfinite(out[i])) out[i] = kInf;
  }
  return out;
}

}  // namespace

double EquilibratedConditionNumber(const Eigen::MatrixXd& jacobian,
                                   std::vector<double>* singular_values) {
  const Eigen::Index p = jacobian.cols();
  if (singular_values != nullptr) singular_values->clear();
  if (p == 0) return 1.0;
  Eigen::MatrixXd Je = jacobian;
  bool zero_column = false;
  for (Eigen::Index j = 0; j < p; ++j) {
    const double n = Je.col(j).norm();
    if (n > 0.0) {
      Je.col(j) /= n;
    } else {
      zero_column = true;
    }
  }
  const Eigen::MatrixXd R = TriangularFactor(Je);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(R);
  const Eigen::VectorXd s = svd.singularValues();
  if (singular_values != nullptr) singular_values->assign(s.data(), s.data() + s.size());
  if (zero_column) return kInf;
  const double smin = s[s.size() - 1];
  if (!(smin > s[0] * 1e-15)) return kInf;
  return s[0] / smin;
}

namespace {

using DependentColumns = std::vector<std::pair<int, DependenceKind>>;

// λ(e_j) = ‖N_j‖² / ‖J_j‖² per column (0 without a noise Jacobian or for a zero column).
std::vector<double> NoiseFractions(const Eigen::MatrixXd& J, const Eigen::MatrixXd* noise) {
  const int p = static_cast<int>(J.cols());
  std::vector<double> out(static_cast<std::size_t>(p), 0.0);
  if (noise == nullptr) return out;
  for (int j = 0; j < p; ++j) {
    const double jj = J.col(j).squaredNorm();
    out[static_cast<std::size_t>(j)] = jj > 0.0 ? noise->col(j).squaredNorm() / jj : 0.0;
  }
  return out;
}

// 1. Columns without effect (‖J_j‖ ≤ ε_zero max ‖J‖) and, with a noise Jacobian, columns
// dominated by noise go to D; returns the others (the candidates of the base set).
std::vector<int> ScreenColumns(const Eigen::MatrixXd& J, const std::vector<double>& noise_fraction,
                               const IdentifiabilityOptions& options, DependentColumns* dependent) {
  const int p = static_cast<int>(J.cols());
  std::vector<double> norms(static_cast<std::size_t>(p));
  double max_norm = 0.0;
  for (int j = 0; j < p; ++j) {
    norms[static_cast<std::size_t>(j)] = J.col(j).norm();
    max_norm = std::max(max_norm, norms[static_cast<std::size_t>(j)]);
  }
  std::vector<int> candidates;
  for (int j = 0; j < p; ++j) {
    if (!(norms[static_cast<std::size_t>(j)] > options.zero_column_tolerance * max_norm)) {
      dependent->emplace_back(j, DependenceKind::kNotExcited);
    } else if (noise_fraction[static_cast<std::size_t>(j)] > options.max_noise_fraction) {
      dependent->emplace_back(j, DependenceKind::kNoiseDominated);
    } else {
      candidates.push_back(j);
    }
  }
  return candidates;
}

// 2. Rank-revealing QR of the candidate columns: the first `rank` pivots are the base set (in
// pivot order), the others go to D as linearly dependent.
std::vector<int> RankRevealingBase(const Eigen::MatrixXd& J, const std::vector<int>& candidates,
                                   double rank_tolerance, int* rank, DependentColumns* dependent) {
  std::vector<int> base;
  if (candidates.empty()) return base;
  const Eigen::MatrixXd Jc = Columns(J, candidates);
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Jc);
  qr.setThreshold(rank_tolerance);
  *rank = static_cast<int>(qr.rank());
  const auto& perm = qr.colsPermutation().indices();
  for (int i = 0; i < static_cast<int>(candidates.size()); ++i) {
    const int col = candidates[static_cast<std::size_t>(perm[i])];
    if (i < *rank) {
      base.push_back(col);
    } else {
      dependent->emplace_back(col, DependenceKind::kLinearlyDependent);
    }
  }
  return base;
}

// 3b. The largest generalized eigenvalue of (N_BᵀN_B, J_BᵀJ_B), via R (J_B = QR):
// C = R⁻ᵀ N_BᵀN_B R⁻¹. When it exceeds the limit, returns the position in B of the parameter
// that contributes most (‖J_j‖ |x_j|) to its direction x = R⁻¹ u; otherwise −1.
Eigen::Index NoiseDominatedCulprit(const Eigen::MatrixXd& JB, const Eigen::MatrixXd& NB,
                                   double max_noise_fraction) {
  const Eigen::MatrixXd R = TriangularFactor(JB);
  const Eigen::MatrixXd NR =
      R.transpose().triangularView<Eigen::Lower>().solve((NB.transpose() * NB).eval());
  const Eigen::MatrixXd C = R.transpose().triangularView<Eigen::Lower>().solve(NR.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (C + C.transpose()));
  const Eigen::Index last = eig.eigenvalues().size() - 1;
  if (!(eig.eigenvalues()[last] > max_noise_fraction)) return -1;
  const Eigen::VectorXd x = R.triangularView<Eigen::Upper>().solve(eig.eigenvectors().col(last));
  Eigen::Index culprit = 0;
  double largest = -1.0;
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    const double c = std::abs(x[j]) * JB.col(j).norm();
    if (c > largest) {
      largest = c;
      culprit = j;
    }
  }
  return culprit;
}

// 3. Drops the worst-determined parameter while any exceeds the threshold; 3b. then the
// parameter that contributes most to a noise-dominated direction. Returns B sorted.
std::vector<int> PruneBase(const Eigen::MatrixXd& J, double sigma2,
                           const IdentifiabilityOptions& options, const Eigen::MatrixXd* noise,
                           std::vector<int> base, DependentColumns* dependent) {
  while (!base.empty()) {
    std::sort(base.begin(), base.end());
    const Eigen::MatrixXd JB = Columns(J, base);
    const Eigen::VectorXd std = ScaledStd(JB, sigma2);
    Eigen::Index worst = 0;
    const double max_std = std.maxCoeff(&worst);
    if (max_std > options.max_scaled_std) {
      dependent->emplace_back(base[static_cast<std::size_t>(worst)],
                              DependenceKind::kPoorlyExcited);
      base.erase(base.begin() + worst);
      continue;
    }
    if (noise == nullptr) break;
    const Eigen::Index culprit =
        NoiseDominatedCulprit(JB, Columns(*noise, base), options.max_noise_fraction);
    if (culprit < 0) break;
    dependent->emplace_back(base[static_cast<std::size_t>(culprit)],
                            DependenceKind::kNoiseDominated);
    base.erase(base.begin() + culprit);
  }
  std::sort(base.begin(), base.end());
  return base;
}

// 4. β (J_D ≈ J_B β, least squares) and the standard deviation each dependent parameter would
// have in B: σ / |R_kk| of the QR of [J_B, J_k] (∞ when not excited).
void ExpressDependent(const Eigen::MatrixXd& J, double sigma2, IdentifiabilityAnalysis* out) {
  const Eigen::MatrixXd JB = Columns(J, out->base);
  if (!out->base.empty() && !out->dependent.empty()) {
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(JB);
    out->beta = qr.solve(Columns(J, out->dependent));
  } else {
    out->beta = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(out->base.size()),
                                      static_cast<Eigen::Index>(out->dependent.size()));
  }
  for (std::size_t k = 0; k < out->dependent.size(); ++k) {
    if (out->dependence[k] == DependenceKind::kNotExcited) {
      out->dependent_scaled_std.push_back(kInf);
      continue;
    }
    std::vector<int> cols = out->base;
    cols.push_back(out->dependent[k]);
    const Eigen::MatrixXd R = TriangularFactor(Columns(J, cols));
    const double rkk = std::abs(R(R.rows() - 1, R.cols() - 1));
    const double s = rkk > 0.0 ? std::sqrt(sigma2) / rkk : kInf;
    out->dependent_scaled_std.push_back(std::isfinite(s) ? s : kInf);
  }
}

}  // namespace

IdentifiabilityAnalysis AnalyzeIdentifiability(const Eigen::MatrixXd& J, double sigma2,
                                               const IdentifiabilityOptions& options,
                                               const Eigen::MatrixXd* noise) {
  IdentifiabilityAnalysis out;
  out.condition_all = EquilibratedConditionNumber(J, &out.singular_values);
  out.noise_fraction = NoiseFractions(J, noise);
  DependentColumns dependent;
  const std::vector<int> candidates = ScreenColumns(J, out.noise_fraction, options, &dependent);
  std::vector<int> base =
      RankRevealingBase(J, candidates, options.rank_tolerance, &out.numerical_rank, &dependent);
  out.base = PruneBase(J, sigma2, options, noise, std::move(base), &dependent);
  std::sort(dependent.begin(), dependent.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [col, kind] : dependent) {
    out.dependent.push_back(col);
    out.dependence.push_back(kind);
  }
  ExpressDependent(J, sigma2, &out);
  // 5. Conditioning of what is identified.
  out.condition_base = EquilibratedConditionNumber(Columns(J, out.base));
  return out;
}

}  // namespace adrc
