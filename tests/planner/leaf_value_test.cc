// Leaf values (planner/heuristics/value.h): the belief-anchored rollout against the plain one
// on the small maze, with slips off so every rollout is one path.
#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <vector>

#include "planner/agent/keepout.h"
#include "planner/heuristics/distance_field.h"
#include "planner/heuristics/value.h"
#include "planner/scenarios/navigation_model.h"
#include "scene_builder.h"

namespace ropras3::planner::heuristics {
namespace {

Scene small_maze(bool landmark = true) {
  Scene s = testing::small_maze();
  s.params.slip_prob = 0;
  if (!landmark)
    std::erase_if(s.regions, [](const Region& r) { return r.kind == RegionKind::Landmark; });
  return s;
}

struct SmallMaze {
  explicit SmallMaze(bool landmark = true) : scene(small_maze(landmark)) {}
  Scene scene;
  pomdp::FreeSpace free = testing::box_free_space(scene);
  scenarios::NavigationModel model{scene, free};
  // As the kit builds it: danger zones and the band beside them kept out, the band filled in.
  DistanceField field{scene,
                      {3, 3, 0.5},
                      agent::keepout_free_space(scene, free).step_valid,
                      agent::keepout_free_space(scene, free, 0.0).step_valid};
  MovesToGoal moves = [this](const Eigen::Vector3d& p) { return field.moves_to_goal(p); };
  std::shared_ptr<const ValueHeuristic> tail = std::make_shared<GoalDistanceValue>(model, moves);
};

TEST(BeliefRolloutValue, ASureHistoryIsThePlainRollout) {
  SmallMaze m;
  const RolloutValue plain(m.model, m.moves, m.tail, 60);
  const BeliefRolloutValue anchored(m.model, m.moves, m.tail, 60);
  const pomdp::State s = testing::at(3, 12, 0.5);
  const std::vector<pomdp::State> sure{s, s, s};
  Rng r1(1), r2(2);
  // No slips: both walk a shortest path to the goal, so both collect the same rewards.
  EXPECT_DOUBLE_EQ(anchored.value(s, sure, r1), plain.value(s, r2));
  EXPECT_GT(plain.value(s, r2), 0);
}

TEST(BeliefRolloutValue, AnUnsureHistoryPaysForTheMovesMeantForAnotherState) {
  SmallMaze m;
  const BeliefRolloutValue anchored(m.model, m.moves, m.tail, 60);
  // s is east of the wall, south of the danger zone (x 12-14, y 6-10); the history's other
  // particle is west of the wall, where the only way on is north along it. Sure, s goes round
  // the zone; unsure, it takes the other particle's moves north, into the zone.
  const pomdp::State s = testing::at(12, 2, 0.5);
  const std::vector<pomdp::State> sure{s};
  const std::vector<pomdp::State> lost{testing::at(9, 2, 0.5)};
  Rng r1(1), r2(1);
  const double v_sure = anchored.value(s, sure, r1);
  const double v_lost = anchored.value(s, lost, r2);
  EXPECT_GT(v_sure, 500);
  EXPECT_LT(v_lost, -700);  // the danger zone's -800, a few moves in
  // The state-only heuristic cannot tell the two histories apart.
  Rng r3(1), r4(1);
  EXPECT_DOUBLE_EQ(m.tail->value(s, sure, r3), m.tail->value(s, lost, r4));
}

TEST(BeliefRolloutValue, AReadingMovesTheAnchorOntoTheState) {
  // s starts inside the landmark at (8, 15), the history's other particle at the first spawn.
  // With the landmark, s's first step reads its position and its moves are its own from then
  // on; without it, s follows the far particle's way all along.
  const pomdp::State s = testing::at(8, 15, 0.5);
  const std::vector<pomdp::State> sure{s};
  const std::vector<pomdp::State> lost{testing::at(3, 3, 0.5)};
  SmallMaze lit(true), dark(false);
  const BeliefRolloutValue in_lit(lit.model, lit.moves, lit.tail, 60);
  const BeliefRolloutValue in_dark(dark.model, dark.moves, dark.tail, 60);
  Rng r1(1), r2(1), r3(1);
  const double v_sure = in_lit.value(s, sure, r1);
  const double v_lit = in_lit.value(s, lost, r2);
  const double v_dark = in_dark.value(s, lost, r3);
  EXPECT_GE(v_lit, v_sure - 10);  // at most one move spent on the far particle's way
  EXPECT_LT(v_dark, v_lit - 5);
}

TEST(LandmarkDetourValue, AnUnsureLeafIsWorthTheWayByALandmark) {
  SmallMaze m;
  const DistanceField via =
      DistanceField::through(m.scene, m.scene.regions_of(RegionKind::Landmark), m.field,
                             agent::keepout_free_space(m.scene, m.free).step_valid,
                             agent::keepout_free_space(m.scene, m.free, 0.0).step_valid);
  auto goal = std::make_shared<GoalDistanceValue>(m.model, m.moves);
  const LandmarkDetourValue detour(
      goal, [&via](const Eigen::Vector3d& p) { return via.moves_to_goal(p); });
  ASSERT_TRUE(detour.reads_uncertainty());
  // (16, 12): east of the wall, six moves below the goal, far from the landmark at (8, 15).
  const pomdp::State s = testing::at(16, 12, 0.5);
  const double d = m.field.moves_to_goal({16, 12, 0.5});
  const double dv = via.moves_to_goal({16, 12, 0.5});
  ASSERT_LT(d + 4, dv);
  const std::vector<pomdp::State> h{s};
  const int left = m.scene.params.max_steps - s.t;
  Rng rng(1);
  EXPECT_DOUBLE_EQ(detour.value(s, h, 0.0, rng), goal->value_at(d, left));
  EXPECT_DOUBLE_EQ(detour.value(s, h, 1.0, rng), goal->value_at(dv, left));
  EXPECT_DOUBLE_EQ(detour.value(s, h, 0.5, rng),
                   0.5 * goal->value_at(d, left) + 0.5 * goal->value_at(dv, left));
  EXPECT_LT(detour.value(s, h, 1.0, rng), detour.value(s, h, 0.0, rng) - 10);
  // The state-only call (no history) is the direct value; on the landmark unsure costs nothing.
  EXPECT_DOUBLE_EQ(detour.value(s, rng), goal->value_at(d, left));
  const pomdp::State at_landmark = testing::at(8, 15, 0.5);
  const std::vector<pomdp::State> h2{at_landmark};
  EXPECT_DOUBLE_EQ(detour.value(at_landmark, h2, 1.0, rng),
                   detour.value(at_landmark, h2, 0.0, rng));
  // Without a reachable landmark only the direct value counts.
  const LandmarkDetourValue none(
      goal, [](const Eigen::Vector3d&) { return std::numeric_limits<double>::infinity(); });
  EXPECT_DOUBLE_EQ(none.value(s, h, 1.0, rng), goal->value_at(d, left));
}

}  // namespace
}  // namespace ropras3::planner::heuristics
