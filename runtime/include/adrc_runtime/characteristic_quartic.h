#pragma once
// The smallest root of the characteristic polynomial of a 4x4 symmetric positive semi-definite
// matrix G (for sigma_min(J) = sqrt(lambda_min(J^T J))), from its coefficients:
//   p(lambda) = lambda^4 - e1 lambda^3 + e2 lambda^2 - e3 lambda + e4,   all roots real, >= 0.
// Laguerre's method from lambda = 0 converges monotonically (and cubically) to the smallest root
// of a real-rooted polynomial; 2-4 iterations in practice. Returns 0 when e3 <= 0 or e4 <= 0
// (G singular). Shared by the runtime and the workbench (src/control/feedback_linearization.cc)
// so that both compute the same bits.

#include <algorithm>
#include <cmath>

namespace adrc_runtime {

inline double SmallestRootOfCharacteristicQuartic(double e1, double e2, double e3, double e4) {
  if (e4 <= 0.0 || e3 <= 0.0) return 0.0;
  double lambda = 0.0;
  for (int it = 0; it < 20; ++it) {
    const double f = (((lambda - e1) * lambda + e2) * lambda - e3) * lambda + e4;
    if (f <= 0.0) break;
    const double df = ((4.0 * lambda - 3.0 * e1) * lambda + 2.0 * e2) * lambda - e3;
    const double ddf = (12.0 * lambda - 6.0 * e1) * lambda + 2.0 * e2;
    const double g = df / f;
    const double h = g * g - ddf / f;
    const double root = std::sqrt(std::max(0.0, 3.0 * (4.0 * h - g * g)));
    // Step towards larger lambda: g < 0 left of the smallest root, so use g - root.
    const double step = -4.0 / (g - root);
    if (!(step > 0.0)) break;
    lambda += step;
    if (step <= 1e-15 * lambda) break;
  }
  return lambda;
}

}  // namespace adrc_runtime
