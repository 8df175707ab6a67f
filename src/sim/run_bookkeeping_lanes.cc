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

// Whether every coordinate of the state and every torque is finite.
template <int K>
Mask<K> FiniteLanes(const PlantStateOf<Lanes<K>>& x, const Vec4<Lanes<K>>& torque) {
  Mask<K> finite = IsFinite(x.q[4]);
  for (int r = 0; r < 4; ++r) {
    finite = finite & IsFinite(x.q[r]) & IsFinite(x.v[r]) & IsFinite(torque[r]);
  }
  return finite;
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
    const Mask<K> finite = FiniteLanes(*in.state, *in.torque);
    Lanes<K> code;
    OnActiveLanes(active & finite, &b->sums, [&](RunSumsOf<Lanes<K>>* s) {
      code = AddControlStep(plant, in, b->constants, s);
    });
    *stop_code = Select(finite, code, Lanes<K>(kNonFiniteStopCode));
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
