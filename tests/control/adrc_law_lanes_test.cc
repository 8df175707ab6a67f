// StepAdrcLawLanes<K> (src/control/adrc_law_lanes.h) gives lane i the bits FuzzyAdrcController
// gives run i alone (torque, u, b1, b2, saturated, the observer states), for K = 2, 4, 8 on
// every instruction set this CPU has, over consecutive periods. Each lane has its own nominal
// model, gains (fal's θ and δ, b'1, b'2, the fuzzy scales and shapes), torque limits, fuzzy-adrc
// or adrc, feed-forward or not, and its own q, v and reference: lanes inside and outside fal's
// δ, saturated and not, damped (near the singularity) and not, fuzzy gains clipped at 0, a lane
// gone NaN or infinite, beside each other. A lane left out of a period keeps its state.
#include "src/control/adrc_law_lanes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "src/control/fuzzy_adrc_controller.h"
#include "src/control/linearization_lanes.h"
#include "tests/model/lane_test_util.h"

namespace adrc {
namespace {

using lane_test::SameBits;

ControllerConfig RandomConfig(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto between = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  ControllerConfig config;
  const bool fuzzy = unit(rng) < 0.7;
  config.kind = fuzzy ? ControllerKind::kFuzzyAdrc : ControllerKind::kAdrc;
  config.feedforward = unit(rng) < 0.3;
  for (int i = 0; i < 4; ++i) {
    const auto k = static_cast<std::size_t>(i);
    NonlinearFeedbackGains& f = config.adrc.feedback[k];
    f.b1 = between(20.0, 400.0);
    f.b2 = between(5.0, 80.0);
    f.theta1 = between(0.3, 0.95);
    f.theta2 = between(0.3, 0.95);
    f.delta1 = std::pow(10.0, between(-4.0, -1.0));
    f.delta2 = std::pow(10.0, between(-3.0, 0.0));
    FuzzyChannelParams& z = config.adrc.fuzzy[k];
    z.ke = between(10.0, 3000.0);
    z.kec = between(1.0, 300.0);
    z.kb1 = between(0.0, 1.5) * f.b1;  // up to 150 %: b1 + Δb1 < 0 is clamped at 0
    z.kb2 = between(0.0, 1.5) * f.b2;
    z.input_shape = between(0.5, 2.5);
    z.output_shape = between(0.5, 2.5);
    EsoGains& g = config.adrc.eso[k];
    const double scale = between(0.5, 1.5);
    g.gamma1 *= scale;
    g.gamma2 *= scale;
    g.gamma3 *= scale * scale;
    config.linearization.torque_limit[k] = unit(rng) < 0.3 ? std::numeric_limits<double>::infinity()
                                                           : std::pow(10.0, between(0.0, 4.0));
  }
  config.linearization.dls_threshold = between(0.005, 0.05);
  config.linearization.dls_max_damping = between(0.002, 0.05);
  config.sample_time = unit(rng) < 0.5 ? 1e-3 : between(2e-4, 4e-3);  // the ESO's h and gains
  return config;
}

// A random start; θ2 near 90° (J near singular) in a quarter of the runs.
Vec5<double> RandomConfiguration(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Vec5<double> q(4 * unit(rng) - 2, 4 * unit(rng) - 2, 6 * unit(rng) - 3, 6 * unit(rng) - 3,
                 3 * unit(rng) - 1.5);
  if (unit(rng) < 0.25) q[kTheta2] = 1.5707963267948966 + 1e-3 * (unit(rng) - 0.5);
  return q;
}

struct LaneRun {
  ModelParams nominal;
  ControllerConfig config;
  std::unique_ptr<FuzzyAdrcController> controller;
  ControllerInput in;  // q, v moving smoothly from one period to the next
};

template <typename P>
class AdrcLawLanes : public ::testing::Test {};
TYPED_TEST_SUITE(AdrcLawLanes, lane_test::LaneCounts);

TYPED_TEST(AdrcLawLanes, EveryLaneHasTheBitsOfItsControllerAlone) {
  constexpr int K = TypeParam::value;
  using L = Lanes<K>;
  std::mt19937_64 rng(100 + K);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (InstructionSet isa : lane_test::SupportedInstructionSets()) {
    int outside_delta = 0, outside_delta2 = 0, gain_clipped = 0, saturated = 0, damped = 0,
        skipped = 0, non_finite = 0, steps = 0;
    for (int trial = 0; trial < 48 / K; ++trial) {
      std::vector<LaneRun> runs(K);
      NominalLaneParameters<K> nominal;
      AdrcLawOf<L> law;
      AdrcLawStateOf<L> state;
      for (int i = 0; i < K; ++i) {
        LaneRun& run = runs[static_cast<std::size_t>(i)];
        run.nominal = lane_test::RandomModelParameters(rng, 0.2, 0.5);
        run.config = RandomConfig(rng);
        run.controller = std::make_unique<FuzzyAdrcController>(
            run.config, run.nominal, run.config.kind == ControllerKind::kFuzzyAdrc);
        nominal.SetLane(run.nominal, i);
        SetAdrcLawLane<K>(*run.controller->adrc_law(), i, &law);
        run.in.q = RandomConfiguration(rng);
        for (int r = 0; r < 4; ++r) run.in.v[r] = 0.4 * unit(rng) - 0.2;
      }
      for (int period = 0; period < 40; ++period) {
        std::vector<ControllerInput> in(K);
        Vec5<L> q;
        Vec4<L> v, position, velocity, acceleration;
        Mask<K> active{};
        for (int i = 0; i < K; ++i) {
          ControllerInput& x = in[static_cast<std::size_t>(i)];
          ControllerInput& moving = runs[static_cast<std::size_t>(i)].in;
          for (int r = 0; r < 4; ++r) moving.v[r] += 0.01 * (2 * unit(rng) - 1);
          for (int r = 0; r < 5; ++r) moving.q[r] += 1e-3 * moving.v[std::min(r, 3)];
          x = moving;
          for (int r = 0; r < 5; ++r) q[r].Set(i, x.q[r]);
          for (int r = 0; r < 4; ++r) v[r].Set(i, x.v[r]);
          active.Set(i, period == 0 || unit(rng) < 0.8);
          skipped += !active[i];
        }
        LinearizationPointOf<L> points;
        PrepareLinearizationLanes<K>(isa, nominal, q, v, &points);
        for (int i = 0; i < K; ++i) {
          ControllerInput& x = in[static_cast<std::size_t>(i)];
          // The reference near the task position: errors inside and outside δ.
          const double size = std::pow(10.0, -4.0 + 2.5 * unit(rng));
          // Now and then a lane's reference goes NaN or infinite (its run diverges) beside the
          // others; its bits must still be those of the run alone.
          const double poison = trial == 1 && i == K - 1 && period >= 30
                                    ? (period % 2 ? std::numeric_limits<double>::quiet_NaN()
                                                  : std::numeric_limits<double>::infinity())
                                    : 0.0;
          for (int r = 0; r < 4; ++r) {
            x.reference.position[r] =
                points.task_position[r][i] + size * (2 * unit(rng) - 1) + poison;
            x.reference.velocity[r] = points.task_velocity[r][i] + size * (2 * unit(rng) - 1);
            x.reference.acceleration[r] = 2 * unit(rng) - 1;
            position[r].Set(i, x.reference.position[r]);
            velocity[r].Set(i, x.reference.velocity[r]);
            acceleration[r].Set(i, x.reference.acceleration[r]);
          }
          if (period == 0) {
            runs[static_cast<std::size_t>(i)].controller->Reset(x);
            ResetAdrcLawLane(points, i, &state);
          }
        }
        AdrcLawOutputOf<L> out;
        StepAdrcLawLanes<K>(isa, law, points, position, velocity, acceleration, active, &state,
                            &out);
        for (int i = 0; i < K; ++i) {
          if (!active[i]) continue;
          LinearizationPoint point;
          ExtractLane<K>(points, i, &point);
          ControllerOutput want;
          runs[static_cast<std::size_t>(i)].controller->ComputeAt(in[static_cast<std::size_t>(i)],
                                                                  point, &want);
          Eigen::Vector4d torque, u, b1, b2;
          Eigen::Matrix<double, 4, 3> z;
          for (int r = 0; r < 4; ++r) {
            torque[r] = out.torque[r][i];
            u[r] = out.u[r][i];
            b1[r] = out.b1[r][i];
            b2[r] = out.b2[r][i];
            for (int j = 0; j < 3; ++j) z(r, j) = state.z[r][j][i];
            const NonlinearFeedbackGains& f =
                runs[static_cast<std::size_t>(i)].config.adrc.feedback[static_cast<std::size_t>(r)];
            const ControllerInput& xi = in[static_cast<std::size_t>(i)];
            outside_delta += std::abs(xi.reference.position[r] - want.eso_state(r, 0)) > f.delta1;
            outside_delta2 += std::abs(xi.reference.velocity[r] - want.eso_state(r, 1)) > f.delta2;
            gain_clipped += want.b1[r] == 0.0 || want.b2[r] == 0.0;
            non_finite += !std::isfinite(want.torque[r]);
          }
          const std::string where = std::string(InstructionSetName(isa)) + ", trial " +
                                    std::to_string(trial) + ", period " + std::to_string(period) +
                                    ", lane " + std::to_string(i);
          EXPECT_TRUE(SameBits(torque, want.torque)) << where;
          EXPECT_TRUE(SameBits(u, want.u)) << where;
          EXPECT_TRUE(SameBits(b1, want.b1)) << where;
          EXPECT_TRUE(SameBits(b2, want.b2)) << where;
          EXPECT_TRUE(SameBits(z, want.eso_state)) << where;
          EXPECT_EQ(out.saturated[i], want.saturated) << where;
          saturated += want.saturated;
          damped += point.sigma_min <
                    runs[static_cast<std::size_t>(i)].config.linearization.dls_threshold;
          ++steps;
        }
        if (::testing::Test::HasFailure()) return;
      }
    }
    // Every branch was taken in some lanes, beside lanes that did not take it.
    EXPECT_GT(outside_delta, steps / 4) << InstructionSetName(isa);
    EXPECT_GT(saturated, steps / 10) << InstructionSetName(isa);
    EXPECT_LT(saturated, steps - steps / 10) << InstructionSetName(isa);
    EXPECT_GT(damped, steps / 20) << InstructionSetName(isa);
    EXPECT_LT(damped, steps - steps / 10) << InstructionSetName(isa);
    EXPECT_GT(skipped, 20) << InstructionSetName(isa);
    EXPECT_GT(outside_delta2, steps / 4) << InstructionSetName(isa);
    EXPECT_GT(gain_clipped, 0) << InstructionSetName(isa);  // max(0, b' + Δb) at 0
    EXPECT_GT(non_finite, 0) << InstructionSetName(isa);
  }
}

}  // namespace
}  // namespace adrc
