// The simulator's scenario objects: one per planner scenario, by the same name; each frames
// its worlds with its camera and gives its planning time, which a world file may override.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/scenarios/scenario.h"
#include "world_test_util.h"

namespace ropras3::sim::scenarios {
namespace {
using render::CameraPreset;
using ::testing::HasSubstr;

TEST(SimScenarios, EveryPlannerScenarioHasItsSimulatorHalf) {
  for (const std::string& name : planner::scenarios::names()) {
    EXPECT_EQ(find(name).name(), name);
    EXPECT_EQ(find(name).planning().name(), name);
  }
  EXPECT_THROW(find("soccer"), std::invalid_argument);
}

TEST(SimScenarios, AutoCameraFollowsTheWorldsScenario) {
  const std::pair<const char*, CameraPreset> expected[] = {{"lightdark", CameraPreset::TopDown},
                                                           {"maze2d", CameraPreset::Follow},
                                                           {"random3d_1", CameraPreset::Follow},
                                                           {"dronetag", CameraPreset::Wide}};
  for (const auto& [name, preset] : expected) {
    const world::World w = world::World::load(testing::world_path(name));
    EXPECT_EQ(camera_for(w.scene(), CameraPreset::Auto), preset) << name;
    EXPECT_EQ(camera_for(w.scene(), CameraPreset::Free), CameraPreset::Free) << name;
  }
}

TEST(SimScenarios, PlanningTimeIsTheScenariosUnlessTheWorldSaysOtherwise) {
  EXPECT_DOUBLE_EQ(plan_seconds(world::World::load(testing::world_path("lightdark"))), 0.1);
  EXPECT_DOUBLE_EQ(plan_seconds(world::World::load(testing::world_path("maze2d"))), 1.0);
  const std::string tuned = testing::write_temp_world(
      testing::mini_world("", R"(<numeric name="plan_seconds" data="0.25"/>)"));
  EXPECT_DOUBLE_EQ(plan_seconds(world::World::load(tuned)), 0.25);
  const std::string bad = testing::write_temp_world(
      testing::mini_world("", R"(<numeric name="plan_seconds" data="-1"/>)"), "-bad");
  try {
    plan_seconds(world::World::load(bad));
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr(bad));
    EXPECT_THAT(e.what(), HasSubstr("plan_seconds"));
  }
}

}  // namespace
}  // namespace ropras3::sim::scenarios
