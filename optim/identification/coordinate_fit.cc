#include "optim/identification/coordinate_fit.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace adrc {

CoordinateFit SummarizeResiduals(const std::string& name, const std::string& unit,
                                 const std::vector<double>& residuals,
                                 const std::vector<double>& measured, double whitening_std) {
  const std::vector<double>& r = residuals;
  const std::vector<double>& m = measured;
  CoordinateFit f;
  f.name = name;
  f.unit = unit;
  f.count = r.size();
  double mean_m = 0.0, sum = 0.0, ss = 0.0, lag = 0.0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    mean_m += m[k];
    sum += r[k];
    ss += r[k] * r[k];
    f.max_abs = std::max(f.max_abs, std::abs(r[k]));
  }
  const double count = static_cast<double>(std::max<std::size_t>(1, r.size()));
  mean_m /= count;
  f.mean = sum / count;
  f.rms = std::sqrt(ss / count);
  double tot = 0.0, var = 0.0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    tot += (m[k] - mean_m) * (m[k] - mean_m);
    var += (r[k] - f.mean) * (r[k] - f.mean);
    if (k > 0) lag += (r[k] - f.mean) * (r[k - 1] - f.mean);
  }
  f.r2 = tot > 0.0 ? 1.0 - ss / tot : std::numeric_limits<double>::quiet_NaN();
  f.lag1_autocorrelation = var > 0.0 ? lag / var : 0.0;
  f.whitening_std = whitening_std;
  return f;
}

}  // namespace adrc
