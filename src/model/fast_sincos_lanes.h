#pragma once
// FastSinCos (runtime/include/adrc_runtime/fast_sincos.h) on K lanes: the same reduction, the
// same kernels and the same operations in the same order, the quadrant chosen by selects
// instead of a switch, so every lane gets the scalar function's bits. A lane with |x| ≥ 1e5
// (or NaN) takes the scalar fallback (std::sin, std::cos) as the scalar function does.

#include "src/model/fast_sincos.h"
#include "src/model/simd_lanes.h"

namespace adrc {

template <int K>
void FastSinCos(Lanes<K> x, Lanes<K>* s, Lanes<K>* c) {
  using L = Lanes<K>;
  using Bits = typename Mask<K>::Bits;
  const L y = x * L(6.36619772367581382433e-01);
  const L kShift(6755399441055744.0);
  const L kd = copysign((y + kShift) - kShift, y);
  const L r = (x - kd * L(1.57079632673412561417e+00)) - kd * L(6.07710050650619224932e-11);
  const L z = r * r;
  const L sr = L(8.33333333332248946124e-03) +
               z * (L(-1.98412698298579493134e-04) +
                    z * (L(2.75573137070700676789e-06) +
                         z * (L(-2.50507602534068634195e-08) + z * L(1.58969099521155010221e-10))));
  const L sin_r = r + z * r * (L(-1.66666666666666324348e-01) + z * sr);
  const L cr =
      z *
      (L(4.16666666666666019037e-02) +
       z * (L(-1.38888888888741095749e-03) +
            z * (L(2.48015872894767294178e-05) +
                 z * (L(-2.75573143513906633035e-07) +
                      z * (L(2.08757232129817482790e-09) + z * L(-1.13596475577881948265e-11))))));
  const L hz = L(0.5) * z;
  const L w = L(1.0) - hz;
  const L cos_r = w + (((L(1.0) - w) - hz) + z * cr);
  // Quadrant k mod 4 (k exact in an int64 for |x| < 1e5).
  const Bits quadrant = __builtin_convertvector(kd.v, Bits) & (Bits{} + 3);
  const Mask<K> odd{(quadrant & (Bits{} + 1)) != 0};
  const Mask<K> sin_negative{quadrant >= 2};                      // quadrants 2, 3
  const Mask<K> cos_negative{(quadrant == 1) | (quadrant == 2)};  // quadrants 1, 2
  const L sin_mag = Select(odd, cos_r, sin_r);
  const L cos_mag = Select(odd, sin_r, cos_r);
  *s = Select(sin_negative, -sin_mag, sin_mag);
  *c = Select(cos_negative, -cos_mag, cos_mag);
  const Mask<K> slow = !(abs(x) < L(1e5));
  if (slow.Any()) {
    for (int i = 0; i < K; ++i) {
      if (!slow[i]) continue;
      double si, ci;
      FastSinCos(x[i], &si, &ci);
      s->Set(i, si);
      c->Set(i, ci);
    }
  }
}

}  // namespace adrc
