#pragma once
// Per-lane model parameters for the lane kernels: lane i of a ModelParameters<Lanes<K>> holds
// run i's parameters (Lanes<K>, simd_lanes.h), and the products the dynamics need of them.

#include "src/model/mobile_manipulator.h"
#include "src/model/model_parameters.h"
#include "src/model/simd_lanes.h"

namespace adrc {

/// Sets lane `lane` of every parameter of `lanes` to the value in `p`.
template <int K>
void SetLaneParameters(const ModelParams& p, int lane, ModelParameters<Lanes<K>>* lanes) {
  for (int f = 0; f < kNumModelParameters; ++f) {
    const auto k = static_cast<std::size_t>(f);
    kModelParameterTable<ModelParameters<Lanes<K>>>[k].Of(*lanes).Set(
        lane, kModelParameterTable<ModelParams>[k].Of(p));
  }
}

/// A model per lane with its parameter products (ReducedDynamicsConstants), as the lane
/// kernels take them: the plant's parameters of each lane's run, or its controller's nominal
/// model.
template <int K>
struct LaneModel {
  ModelParameters<Lanes<K>> model;
  ReducedDynamicsConstants<Lanes<K>> constants{ModelParameters<Lanes<K>>()};

  /// Lane `lane` takes the parameters p (and the products are recomputed).
  void SetLane(const ModelParams& p, int lane) {
    SetLaneParameters(p, lane, &model);
    constants = ReducedDynamicsConstants<Lanes<K>>(model);
  }
};

}  // namespace adrc
