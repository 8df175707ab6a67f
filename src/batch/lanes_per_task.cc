#include "src/batch/lanes_per_task.h"

namespace adrc {

namespace {

// c_isa(K) for K = 1, 2, 4, 8, measured on the reference machine (AMD EPYC, AVX-512), one core:
//   taskset -c 1 ./build/adrc_bench --benchmark_filter='BM_ClosedLoopLanes/fuzzy_adrc/'
// 16 runs of 60 s: alone 639 ms; baseline 505 / 619 / 527 ms, AVX2 441 / 360 / 535 ms,
// AVX-512 459 / 331 / 258 ms at K = 2 / 4 / 8. Lanes beyond a set's natural count spill
// registers, hence the dear K = 4 and 8 on the baseline and K = 8 on AVX2.
constexpr double kBaseline[4] = {1.0, 1.58, 3.87, 6.60};
constexpr double kAvx2[4] = {1.0, 1.38, 2.25, 6.70};
constexpr double kAvx512[4] = {1.0, 1.44, 2.07, 3.23};

int LaneIndex(int lanes) { return lanes >= 8 ? 3 : lanes >= 4 ? 2 : lanes >= 2 ? 1 : 0; }

}  // namespace

double RelativeLaneStepCost(InstructionSet isa, int lanes) {
  const int i = LaneIndex(lanes);
  switch (isa) {
    case InstructionSet::kAvx512:
      return kAvx512[i];
    case InstructionSet::kAvx2:
      return kAvx2[i];
    case InstructionSet::kBaseline:
      break;
  }
  return kBaseline[i];
}

int LanesPerTask(InstructionSet isa, int max_lanes, std::size_t jobs, int tasks) {
  const std::size_t slots_per_lane = static_cast<std::size_t>(tasks > 0 ? tasks : 1);
  int best = max_lanes;
  double best_time = -1.0;
  for (int k = max_lanes; k >= 1; k /= 2) {
    const std::size_t slots = slots_per_lane * static_cast<std::size_t>(k);
    const std::size_t rounds = (jobs + slots - 1) / slots;
    const double time = static_cast<double>(rounds) * RelativeLaneStepCost(isa, k);
    if (best_time < 0.0 || time <= best_time) {
      best = k;
      best_time = time;
    }
  }
  return best;
}

}  // namespace adrc
