#pragma once
// adrc_runtime::SmallestRootOfCharacteristicQuartic on K lanes: Laguerre's method from λ = 0,
// each lane iterating until its own stopping rule (the scalar function's breaks become masks
// that freeze the lane's λ), so every lane gets the scalar function's bits. The loop runs
// while any lane is active (at most 20 iterations, as the scalar one).

#include "src/model/simd_lanes.h"

namespace adrc {

template <int K>
Lanes<K> SmallestRootOfCharacteristicQuartic(Lanes<K> e1, Lanes<K> e2, Lanes<K> e3, Lanes<K> e4) {
  using L = Lanes<K>;
  const L zero(0.0);
  Mask<K> active = !((e4 <= zero) | (e3 <= zero));  // else the root is 0 (G singular)
  L lambda = zero;
  for (int it = 0; it < 20 && active.Any(); ++it) {
    const L f = (((lambda - e1) * lambda + e2) * lambda - e3) * lambda + e4;
    active = active & !(f <= zero);
    const L df = ((L(4.0) * lambda - L(3.0) * e1) * lambda + L(2.0) * e2) * lambda - e3;
    const L ddf = (L(12.0) * lambda - L(6.0) * e1) * lambda + L(2.0) * e2;
    const L g = df / f;
    const L h = g * g - ddf / f;
    const L root = sqrt(max(zero, L(3.0) * (L(4.0) * h - g * g)));
    const L step = L(-4.0) / (g - root);
    active = active & (step > zero);
    lambda = Select(active, lambda + step, lambda);
    active = active & !(step <= L(1e-15) * lambda);
  }
  return lambda;
}

}  // namespace adrc
