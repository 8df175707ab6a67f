// The metrics' bookkeeping (src/sim/run_bookkeeping.h): on K lanes (run_bookkeeping_lanes.h)
// every lane's sums and stop codes have the bits of the same steps added to that run alone,
// with lanes skipped at some steps, for K = 2, 4, 8 on every instruction set this CPU has; the
// stop codes in their order; and the finished metrics against sums worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "src/model/lane_parameters.h"
#include "src/sim/run_bookkeeping_lanes.h"
#include "tests/model/lane_test_util.h"

namespace adrc {
namespace {

using lane_test::SameBits;

RunConstantsOf<double> RandomConstants(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RunConstantsOf<double> c;
  c.control_period = 1e-3 * (1.0 + u(rng));
  c.plant_step = c.control_period / 2.0;
  c.window_start = 0.02 * u(rng);
  c.divergence_bound = 2.0 + u(rng);
  c.tracking_error = 1.0 + u(rng);
  c.saturation_time = 0.005 + 0.01 * u(rng);
  c.heading_change = 0.5 + u(rng);
  return c;
}

// One control step's inputs of one run.
struct StepInput {
  double time;
  PlantStateOf<double> x;
  Eigen::Vector4d reference, torque, applied;
  double sigma_min;
  std::array<bool, 4> saturated;
};

StepInput RandomStep(std::mt19937_64& rng, double time) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  StepInput s;
  s.time = time;
  s.x.q << u(rng), u(rng), 2.0 * u(rng), 3.0 * u(rng), 1.4 * u(rng);
  s.x.v << 4.0 * u(rng), 4.0 * u(rng), u(rng), u(rng);
  s.reference = s.x.q.head<4>() + Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng));
  s.torque << 30.0 * u(rng), 30.0 * u(rng), 30.0 * u(rng), 30.0 * u(rng);
  s.applied = 0.9 * s.torque;
  s.sigma_min = 1.0 + u(rng);
  for (bool& b : s.saturated) b = u(rng) > 0.3;
  return s;
}

// What ClosedLoopRun adds for the step, on double.
double AddStepAlone(const ModelParams& p, const RunConstantsOf<double>& c, const StepInput& in,
                    RunSumsOf<double>* s) {
  const Eigen::Vector4d error = in.reference - TaskPosition(p, in.x.q);
  AddTracking(c, in.time, error, in.torque, in.sigma_min, s);
  AddDeploymentControl(in.time, in.torque, in.saturated, in.x.q[kPhi], PlatformTwist(p, in.x.v)[1],
                       s);
  const double code = StopCode(c, error, *s);
  AddAppliedTorque(c, in.applied, s);
  return code;
}

template <typename P>
class RunBookkeepingLanesTest : public ::testing::Test {};
TYPED_TEST_SUITE(RunBookkeepingLanesTest, lane_test::LaneCounts);

TYPED_TEST(RunBookkeepingLanesTest, EveryLaneHasTheSumsAndStopCodesOfItsRunAlone) {
  constexpr int K = TypeParam::value;
  using L = Lanes<K>;
  for (InstructionSet isa : lane_test::SupportedInstructionSets()) {
    std::mt19937_64 rng(K);
    std::vector<ModelParams> params;
    std::vector<RunConstantsOf<double>> constants;
    std::vector<RunSumsOf<double>> alone(K);
    ModelParameters<L> lanes_p;
    RunBookkeepingLanes<K> lanes;
    for (int i = 0; i < K; ++i) {
      params.push_back(lane_test::RandomModelParameters(rng, 0.3, 0.0));
      constants.push_back(RandomConstants(rng));
      SetLaneParameters(params.back(), i, &lanes_p);
      lanes.SetLane(constants.back(), alone[static_cast<std::size_t>(i)], i);
    }
    for (int step = 0; step < 40; ++step) {
      std::vector<StepInput> in;
      PlantStateOf<L> x;
      Vec4<L> reference, torque, applied;
      L sigma_min, time, code;
      std::array<Mask<K>, 4> saturated{};
      ControlStepLanes<K> lane_in;
      Mask<K> active{};
      std::vector<double> code_alone(K);
      for (int i = 0; i < K; ++i) {
        const auto li = static_cast<std::size_t>(i);
        in.push_back(RandomStep(rng, constants[li].control_period * step));
        const StepInput& s = in.back();
        for (int r = 0; r < 5; ++r) x.q[r].Set(i, s.x.q[r]);
        for (int r = 0; r < 4; ++r) {
          x.v[r].Set(i, s.x.v[r]);
          reference[r].Set(i, s.reference[r]);
          torque[r].Set(i, s.torque[r]);
          applied[r].Set(i, s.applied[r]);
          saturated[static_cast<std::size_t>(r)].Set(i, s.saturated[static_cast<std::size_t>(r)]);
        }
        sigma_min.Set(i, s.sigma_min);
        time.Set(i, s.time);
        const bool on = (step + i) % 5 != 0;  // every lane is left out at some steps
        active.Set(i, on);
        if (on) code_alone[li] = AddStepAlone(params[li], constants[li], s, &alone[li]);
      }
      lane_in.time = &time;
      lane_in.saturated = &saturated;
      lane_in.state = &x;
      lane_in.reference = &reference;
      lane_in.torque = &torque;
      lane_in.sigma_min = &sigma_min;
      AddControlStepLanes<K>(isa, lanes_p, lane_in, active, &lanes, &code);
      AddAppliedTorqueLanes<K>(isa, applied, active, &lanes);
      for (int i = 0; i < K; ++i) {
        const auto li = static_cast<std::size_t>(i);
        if (active[i]) {
          EXPECT_TRUE(SameBits(code[i], code_alone[li])) << "lane " << i;
        }
        RunSumsOf<double> got;
        lanes.ExtractLane(i, &got);
        int field = 0;
        ForEachField(got, alone[li], [&](const double& g, const double& w) {
          EXPECT_TRUE(SameBits(g, w)) << "field " << field << ", lane " << i << ", step " << step
                                      << ", " << InstructionSetName(isa);
          ++field;
        });
      }
    }
  }
}

TEST(RunBookkeeping, StopCodesComeInTheOrderDivergedTrackingSaturationHeading) {
  RunConstantsOf<double> c;
  c.control_period = 0.01;
  c.divergence_bound = 5.0;
  c.tracking_error = 0.1;
  c.saturation_time = 0.025;
  c.heading_change = 0.2;
  RunSumsOf<double> s;
  const Eigen::Vector4d small(0.05, -0.05, 0.0, 0.0);
  EXPECT_EQ(StopCode(c, small, s), 0.0);
  s.heading_change = 0.3;
  EXPECT_EQ(StopCode(c, small, s), 4.0);
  s.saturated_steps = 3.0;  // 0.03 s > 0.025 s
  EXPECT_EQ(StopCode(c, small, s), 3.0);
  EXPECT_EQ(StopCode(c, Eigen::Vector4d(0.0, 0.0, -0.2, 0.0), s), 2.0);
  EXPECT_EQ(StopCode(c, Eigen::Vector4d(0.0, 6.0, 0.0, 0.0), s), 1.0);
  s = RunSumsOf<double>{};
  s.saturated_steps = 2.0;  // 0.02 s: not yet
  EXPECT_EQ(StopCode(c, small, s), 0.0);
}

TEST(RunBookkeeping, FinishedMetricsAreTheRectangleRuleSums) {
  RunConstantsOf<double> c;
  c.control_period = 0.01;
  c.plant_step = 0.01;
  c.window_start = 0.495;
  const int n = 100;  // t_k = 0 … 0.99 s
  const Eigen::Vector4d error(0.1, -0.2, 0.0, 0.05);
  RunSumsOf<double> s;
  for (int k = 0; k < n; ++k) {
    const double t = k * c.control_period;
    const Eigen::Vector4d torque(k % 2 == 0 ? 2.0 : -2.0, 1.0, 0.0, 0.0);
    const std::array<bool, 4> saturated = {k >= 90, false, false, false};
    AddTracking(c, t, error, torque, 1.0 - 0.001 * k, &s);
    AddDeploymentControl(t, torque, saturated, 0.01 * k, 0.5, &s);
    AddAppliedTorque(c, torque, &s);
  }
  const RunMetrics m = FinishRunMetrics(c, s);
  const double h = c.control_period, sum_t = h * (n - 1) * n / 2.0;  // Σ t_k
  EXPECT_NEAR(m.channel[1].itae, 0.2 * sum_t * h, 1e-12);
  EXPECT_NEAR(m.channel[1].iae, 0.2 * n * h, 1e-12);
  EXPECT_NEAR(m.channel[0].rms, 0.1, 1e-12);
  EXPECT_NEAR(m.sum.iae, 0.35 * n * h, 1e-12);
  EXPECT_EQ(m.sum.max_abs, 0.2);
  EXPECT_NEAR(m.window.iae, 0.35 * 50 * h, 1e-12);  // t_k ≥ 0.495 s: the last 50 steps
  EXPECT_NEAR(m.control_effort, 5.0 * n * h, 1e-12);
  EXPECT_EQ(m.peak_torque, 2.0);
  EXPECT_NEAR(m.jacobian_sigma_min, 1.0 - 0.001 * (n - 1), 1e-15);
  EXPECT_NEAR(m.deployment.actuator[0].saturation_fraction, 0.1, 1e-15);
  EXPECT_NEAR(m.deployment.longest_saturation, 10 * h, 1e-15);
  EXPECT_NEAR(m.deployment.actuator[0].total_variation, 4.0 * (n - 1), 1e-9);
  EXPECT_EQ(m.deployment.actuator[1].total_variation, 0.0);  // the switch-on does not count
  EXPECT_NEAR(m.deployment.actuator[0].rms_applied, 2.0, 1e-12);
  EXPECT_NEAR(m.deployment.heading_excursion, 0.01 * (n - 1), 1e-12);
  EXPECT_EQ(m.deployment.peak_heading_rate, 0.5);
}

}  // namespace
}  // namespace adrc
