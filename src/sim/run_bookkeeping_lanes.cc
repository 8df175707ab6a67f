#include "src/sim/run_bookkeeping_lanes.h"

#include <cmath>

namespace adrc {

namespace {

// X(q) of every lane with libm's cos and sin lane by lane, as TaskPosition on double.
template <int K>
Vec4<Lanes<K>> TaskPositionLanes(const ModelParameters<Lanes<K>>& p, const Vec5<Lanes<K>>& q) {
  const Lanes<K> psi = q[kPhi] + q[kTheta1];
  Lanes<K> cos_theta2, c, s;
  for (int i = 0; i < K; ++i) {
    cos_theta2.v[i] = std::cos(q[kTheta2][i]);
    c.v[i] = std::cos(psi[i]);
    s.v[i] = std::sin(psi[i]);
  }
  const Lanes<K> reach = p.l2 * cos_theta2;
  return Vec4<Lanes<K>>(q[kXc] + reach * c, q[kYc] + reach * s, q[kXc], q[kYc]);
}

// 0 where every coordinate of the state and every torque is finite, NaN elsewhere (x − x is
// NaN for ±inf and NaN): arithmetic rather than an & of masks, which GCC 12 compiles lane by
// lane at K = 8 (simd_lanes.h).
template <int K>
Lanes<K> NonFiniteLanes(const PlantStateOf<Lanes<K>>& x, const Vec4<Lanes<K>>& torque) {
  Lanes<K> sum = x.q[4] - x.q[4];
  for (int r = 0; r < 4; ++r) {
    sum += (x.q[r] - x.q[r]) + (x.v[r] - x.v[r]) + (torque[r] - torque[r]);
  }
  return sum;
}

template <int K>
Lanes<K> AddControlStep(const ModelParameters<Lanes<K>>& plant, const ControlStepLanes<K>& in,
                        const RunConstantsOf<Lanes<K>>& c, RunSumsOf<Lanes<K>>* s) {
  const PlantStateOf<Lanes<K>>& x = *in.state;
  const Vec4<Lanes<K>> error = *in.reference - TaskPositionLanes(plant, x.q);
  const Lanes<K> t = *in.time;
  AddTracking(c, t, error, *in.torque, *in.sigma_min, s);
  AddDeploymentControl(t, *in.torque, *in.saturated, x.q[kPhi], PlatformTwist(plant, x.v)[1], s);
  return StopCode(c, error, *s);
}

// f(sums) on the lanes in `active`, the others' sums kept.
template <int K, typename F>
void OnActiveLanes(Mask<K> active, RunSumsOf<Lanes<K>>* sums, F f) {
  if (active.All()) return f(sums);
  RunSumsOf<Lanes<K>> next = *sums;
  f(&next);
  ForEachField(next, *sums,
               [active](const Lanes<K>& n, Lanes<K>& to) { to = Select(active, n, to); });
}

}  // namespace

template <int K>
void AddControlStepLanes(InstructionSet isa, const ModelParameters<Lanes<K>>& plant,
                         const ControlStepLanes<K>& in, Mask<K> active, RunBookkeepingLanes<K>* b,
                         Lanes<K>* stop_code) {
  RunForInstructionSet(isa, [&] {
    const Lanes<K> non_finite = NonFiniteLanes(*in.state, *in.torque), zero(0.0), one(1.0);
    const Lanes<K> on = Select(non_finite == zero, Select(active, one, zero), zero);
    Lanes<K> code;
    OnActiveLanes(on > zero, &b->sums, [&](RunSumsOf<Lanes<K>>* s) {
      code = AddControlStep(plant, in, b->constants, s);
    });
    *stop_code = Select(non_finite == zero, code, Lanes<K>(kNonFiniteStopCode));
  });
}

template <int K>
void AddAppliedTorqueLanes(InstructionSet isa, const Vec4<Lanes<K>>& applied, Mask<K> active,
                           RunBookkeepingLanes<K>* b) {
  RunForInstructionSet(isa, [&] {
    OnActiveLanes(active, &b->sums,
                  [&](RunSumsOf<Lanes<K>>* s) { AddAppliedTorque(b->constants, applied, s); });
  });
}

#define ADRC_DEFINE_RUN_BOOKKEEPING_LANES(K)                                             \
  template void AddControlStepLanes<K>(InstructionSet, const ModelParameters<Lanes<K>>&, \
                                       const ControlStepLanes<K>&, Mask<K>,              \
                                       RunBookkeepingLanes<K>*, Lanes<K>*);              \
  template void AddAppliedTorqueLanes<K>(InstructionSet, const Vec4<Lanes<K>>&, Mask<K>, \
                                         RunBookkeepingLanes<K>*);
ADRC_DEFINE_RUN_BOOKKEEPING_LANES(2)
ADRC_DEFINE_RUN_BOOKKEEPING_LANES(4)
ADRC_DEFINE_RUN_BOOKKEEPING_LANES(8)
#undef ADRC_DEFINE_RUN_BOOKKEEPING_LANES

}  // namespace adrc
