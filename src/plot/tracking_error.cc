#include "src/plot/tracking_error.h"

#include <cmath>
#include <stdexcept>

namespace adrc {

PathFrameError AlongCrossTrack(const std::vector<double>& ex, const std::vector<double>& ey,
                               const std::vector<double>& vx, const std::vector<double>& vy,
                               double min_speed) {
  const std::size_t n = ex.size();
  if (ey.size() != n || vx.size() != n || vy.size() != n) {
    throw std::invalid_argument("AlongCrossTrack: the error and velocity columns differ in length");
  }
  PathFrameError out{std::vector<double>(n, NAN), std::vector<double>(n, NAN)};
  double tx = NAN, ty = NAN;
  for (std::size_t i = 0; i < n; ++i) {
    const double speed = std::hypot(vx[i], vy[i]);
    if (speed > min_speed) {
      tx = vx[i] / speed;
      ty = vy[i] / speed;
    }
    if (std::isnan(tx)) continue;
    out.along[i] = ex[i] * tx + ey[i] * ty;
    out.cross[i] = -ex[i] * ty + ey[i] * tx;
  }
  return out;
}

std::vector<double> HeadingRate(const std::vector<double>& t, const std::vector<double>& phi) {
  const std::size_t n = t.size();
  std::vector<double> rate(n, NAN);
  if (n < 2 || phi.size() != n) return rate;
  auto slope = [&](std::size_t a, std::size_t b) {
    return t[b] != t[a] ? (phi[b] - phi[a]) / (t[b] - t[a]) : NAN;
  };
  rate[0] = slope(0, 1);
  for (std::size_t i = 1; i + 1 < n; ++i) rate[i] = slope(i - 1, i + 1);
  rate[n - 1] = slope(n - 2, n - 1);
  return rate;
}

}  // namespace adrc
