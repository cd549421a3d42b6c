// `ropras3 world reference`'s measurement: every start against every target, once with the
// world's rrt_* settings and once with the defaults.
#include "sim/experiment/reference_check.h"

#include <gtest/gtest.h>

#include "world_test_util.h"

namespace ropras3::sim::experiment {
namespace {

TEST(ReferenceCheck, MeasuresTheWorldsSettingsAgainstTheDefaults) {
  const world::World maze = world::World::load(testing::world_path("maze2d_corridors"));
  const ReferenceCheck r = check_reference_policy(maze, 6, 7);
  EXPECT_EQ(r.starts, 6u);
  EXPECT_GT(r.targets, 1u);
  ASSERT_EQ(r.runs.size(), 2u);
  for (const ReferenceRun& run : r.runs) EXPECT_EQ(run.calls, long(r.starts * r.targets));
  EXPECT_EQ(r.runs[0].settings.max_iterations, int(maze.params().extra.at("rrt_max_iterations")));
  EXPECT_FALSE(r.free_targets);
  EXPECT_GT(r.free_space_scale, 0);
}

// Drone Tag has no target regions: its drones plan one at a time to free points of the map.
TEST(ReferenceCheck, DroneTagPlansOneDroneToFreePoints) {
  const ReferenceCheck r =
      check_reference_policy(world::World::load(testing::world_path("dronetag")), 3, 1);
  EXPECT_EQ(r.starts, 3u);
  EXPECT_TRUE(r.free_targets);
  EXPECT_EQ(r.targets, 4u);
  for (const ReferenceRun& run : r.runs) EXPECT_EQ(run.calls, 12);
}

}  // namespace
}  // namespace ropras3::sim::experiment
