#include "optim/identification/covariance.h"

#include <cmath>
#include <cstddef>

namespace adrc {

ParameterCovariance ScaleCovariance(const Eigen::MatrixXd& unscaled, double sigma2,
                                    const std::vector<double>& scale) {
  const Eigen::Index p = unscaled.rows();
  ParameterCovariance out;
  out.unscaled = unscaled;
  out.covariance = Eigen::MatrixXd(p, p);
  for (Eigen::Index a = 0; a < p; ++a) {
    for (Eigen::Index b = 0; b < p; ++b) {
      out.covariance(a, b) = sigma2 * unscaled(a, b) * scale[static_cast<std::size_t>(a)] *
                             scale[static_cast<std::size_t>(b)];
    }
  }
  out.correlation = CorrelationMatrix(out.covariance);
  return out;
}

Eigen::MatrixXd CorrelationMatrix(const Eigen::MatrixXd& covariance) {
  const Eigen::Index p = covariance.rows();
  Eigen::MatrixXd correlation(p, p);
  for (Eigen::Index a = 0; a < p; ++a) {
    for (Eigen::Index b = 0; b < p; ++b) {
      const double d = std::sqrt(covariance(a, a) * covariance(b, b));
      correlation(a, b) = d > 0.0 ? covariance(a, b) / d : (a == b ? 1.0 : 0.0);
    }
  }
  return correlation;
}

}  // namespace adrc
