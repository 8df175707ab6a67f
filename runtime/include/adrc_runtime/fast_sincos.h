#pragma once
// sin and cos of one angle together, for the controller's and the simulator's hot path (about
// 3x cheaper than two libm calls). Accurate to about 1 ulp on the angles the model meets:
//   reduction  k = round(x * 2/pi),  r = (x - k*P1) - k*P1t   (Cody-Waite, P1 with 33 bits),
//              round = to nearest, ties to even, by adding and subtracting 1.5 * 2^52 (exact for
//              |x * 2/pi| < 2^51; the sign copied back so that it equals std::nearbyint, -0
//              included, without a libm call: baseline x86-64 has no inline roundsd),
//   kernels    fdlibm's __kernel_sin / __kernel_cos minimax polynomials on |r| <= pi/4,
//   quadrant   k mod 4 picks +-sin r / +-cos r.
// Pure double arithmetic (compile without FMA contraction), so the results do not depend on the
// platform's libm and are the same on every x86-64 machine. Beyond |x| = 1e5 rad it falls back
// to std::sin / std::cos. The workbench uses this very function (src/model/fast_sincos.h), so
// the runtime and the workbench agree to the bit.

#include <cmath>

namespace adrc_runtime {

inline void FastSinCos(double x, double* s, double* c) {
  if (!(std::abs(x) < 1e5)) {
    *s = std::sin(x);
    *c = std::cos(x);
    return;
  }
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kP1 = 1.57079632673412561417e+00;   // first 33 bits of π/2
  constexpr double kP1t = 6.07710050650619224932e-11;  // π/2 − kP1
  constexpr double kShift = 6755399441055744.0;        // 1.5 * 2^52
  const double y = x * kTwoOverPi;
  const double kd = std::copysign((y + kShift) - kShift, y);
  const double r = (x - kd * kP1) - kd * kP1t;
  const double z = r * r;
  // __kernel_sin(r, 0, 0)
  constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                   S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                   S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  const double sr = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
  const double sin_r = r + z * r * (S1 + z * sr);
  // __kernel_cos(r, 0)
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                   C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                   C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  const double cr = z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
  const double hz = 0.5 * z;
  const double w = 1.0 - hz;
  const double cos_r = w + (((1.0 - w) - hz) + z * cr);
  switch (static_cast<long>(kd) & 3) {
    case 0:
      *s = sin_r;
      *c = cos_r;
      break;
    case 1:
      *s = cos_r;
      *c = -sin_r;
      break;
    case 2:
      *s = -sin_r;
      *c = -cos_r;
      break;
    default:
      *s = -cos_r;
      *c = sin_r;
      break;
  }
}

}  // namespace adrc_runtime
