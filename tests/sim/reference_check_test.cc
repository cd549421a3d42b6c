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

// Random3D #2 has landmarks buried in its obstacles or inside a danger's keep-out band. The
// sampling heuristic never aims at them (TargetSampler drops a region with no free point), so
// the check must not query them either: it did, and reported 8 % "invalid goal" failures that
// no episode ever meets. It names them instead, and queries each goal and kept region.
TEST(ReferenceCheck, QueriesOnlyTheRegionsTheHeuristicAimsAt) {
  const world::World w = world::World::load(testing::world_path("random3d_2"));
  const ReferenceCheck r = check_reference_policy(w, 20, 7);
  EXPECT_FALSE(r.unaimed.empty());
  EXPECT_TRUE(r.goals_without_free_point.empty());
  const auto& scene = w.scene();
  const std::size_t regions = scene.regions_of(planner::RegionKind::Goal).size() +
                              scene.regions_of(planner::RegionKind::Landmark).size() +
                              scene.regions_of(planner::RegionKind::Light).size();
  EXPECT_EQ(r.targets + r.unaimed.size(), regions);
  for (const ReferenceRun& run : r.runs) {
    EXPECT_EQ(run.calls, long(r.starts * r.targets));
    EXPECT_EQ(run.failure_reasons.count("invalid goal"), 0u) << run.label;
  }
}

}  // namespace
}  // namespace ropras3::sim::experiment
