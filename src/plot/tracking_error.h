#pragma once
// Along-track and cross-track error, and the heading rate, derived from trace columns for the
// figures (motion_figures.h).
//
// The path frame of a tracked point at a sample: the unit tangent t̂ = Ẋ_d / |Ẋ_d| of the
// reference velocity (trace columns dXd_*) and the normal n̂ = (−t̂_y, t̂_x), to the left of the
// direction of travel. With the tracking error e = X_d − X (columns e_*, m):
//   e_along = e · t̂   > 0: the point lags behind the reference
//   e_cross = e · n̂   > 0: the reference is to the left of the point (the point is right of it)
// Where |Ẋ_d| ≤ min_speed (a stop, the start from rest) the last tangent is held; before the
// first sample with a tangent both are NaN (left blank in the figures).
//
// The heading rate φ̇ [rad/s] is the central difference of φ (column q_phi, unwrapped as the
// simulator integrates it) at interior samples and the one-sided difference at the two ends.

#include <vector>

namespace adrc {

struct PathFrameError {
  std::vector<double> along, cross;  ///< [m], one per sample
};

/// e_along, e_cross per sample from the error (ex, ey) and the reference velocity (vx, vy),
/// all of one length (throws std::invalid_argument otherwise). min_speed in m/s.
PathFrameError AlongCrossTrack(const std::vector<double>& ex, const std::vector<double>& ey,
                               const std::vector<double>& vx, const std::vector<double>& vy,
                               double min_speed = 1e-6);

/// dφ/dt per sample (see above); NaN for fewer than two samples or equal times.
std::vector<double> HeadingRate(const std::vector<double>& t, const std::vector<double>& phi);

}  // namespace adrc
