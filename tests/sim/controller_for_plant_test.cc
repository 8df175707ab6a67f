// MakeControllerForPlant: a gain set meets the plant's hardware in one place. The controller
// knows the drives' torque limits exactly when they are known_to_controller, and every
// workbench law (but not the runtime adapter) offers the batched loop its prepared-point hooks.

#include "src/sim/controller_for_plant.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "src/control/prepared_point_law.h"
#include "src/control/runtime_controller_adapter.h"

namespace adrc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

PlantHardware DrivesLimitedTo(std::array<double, 4> limit, bool known) {
  PlantHardware h;
  h.actuators.torque_limit = limit;
  h.actuators.known_to_controller = known;
  return h;
}

TEST(ControllerForPlant, TheControllerKnowsTheLimitsOnlyWhenTheyAreKnownToIt) {
  ControllerConfig config;
  config.linearization.torque_limit = {1, 2, 3, 4};  // a gain set's own limits never count
  const std::array<double, 4> limit = {10, 11, 5, 15};
  EXPECT_EQ(ControllerForPlant(config, DrivesLimitedTo(limit, true)).linearization.torque_limit,
            limit);
  const auto unknown =
      ControllerForPlant(config, DrivesLimitedTo(limit, false)).linearization.torque_limit;
  for (double l : unknown) EXPECT_EQ(l, kInf);
}

// The controller the factory makes clips to the known limit and only then: a torque far above
// 1 N·m is asked for at the first step (a 1 m reference step on every channel).
TEST(ControllerForPlant, TheFactoryBuildsTheControllerForTheHardware) {
  ControllerConfig config;
  config.kind = ControllerKind::kCtcPd;
  const ModelParams nominal;
  ControllerInput in;
  in.q << 0.0, 0.0, 0.0, 0.3, 0.6;
  in.reference.position << 1.0, 1.0, 1.0, 1.0;
  for (bool known : {false, true}) {
    auto controller = MakeControllerForPlant(config, nominal, DrivesLimitedTo({1, 1, 1, 1}, known));
    ControllerOutput out;
    controller->Reset(in);
    controller->Compute(in, &out);
    EXPECT_EQ(out.saturated, known);
    EXPECT_EQ(out.torque.cwiseAbs().maxCoeff() <= 1.0, known) << out.torque.transpose();
  }
}

TEST(PreparedPointLaw, EveryWorkbenchLawHasItAndTheRuntimeAdapterDoesNot) {
  const ModelParams nominal;
  for (ControllerKind kind : {ControllerKind::kFuzzyAdrc, ControllerKind::kAdrc,
                              ControllerKind::kLadrc, ControllerKind::kCtcPd}) {
    ControllerConfig config;
    config.kind = kind;
    auto controller = MakeControllerForPlant(config, nominal, PlantHardware{});
    PreparedPointLaw* prepared = AsPreparedPointLaw(*controller);
    ASSERT_NE(prepared, nullptr) << ControllerName(kind);
    EXPECT_EQ(prepared->linearization_model().m0, nominal.m0);
    const bool adrc_family = kind == ControllerKind::kFuzzyAdrc || kind == ControllerKind::kAdrc;
    EXPECT_EQ(prepared->adrc_law() != nullptr, adrc_family) << ControllerName(kind);
    RuntimeControllerAdapter runtime(config, nominal);
    EXPECT_EQ(AsPreparedPointLaw(runtime), nullptr);
  }
}

}  // namespace
}  // namespace adrc
