#include "planner/heuristics/distance_field.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ropras3::planner::heuristics {
namespace {

// A 10 x 10 room, unit steps, goal box around (9, 9); a wall at x in [4.5, 5.5] for y < 8.
Scene walled_room() {
  Scene s;
  s.bounds.lo = {0, 0, 0};
  s.bounds.hi = {9, 9, 1};
  s.robot.dims = 2;
  s.params.step_size = 1.0;
  Region goal;
  goal.kind = RegionKind::Goal;
  goal.center = {9, 9, 0.5};
  goal.half = {0.2, 0.2, 0.5};
  s.regions.push_back(goal);
  return s;
}

bool blocked_by_wall(const Eigen::Vector3d& p) {
  return std::abs(p.x() - 5) < 0.5 && p.y() < 7.5;
}

TEST(DistanceField, OpenRoomIsManhattanDistance) {
  const Scene s = walled_room();
  const DistanceField f(s, {0, 0, 0.5}, [](const auto&, const auto&) { return true; });
  EXPECT_EQ(f.shape(), Eigen::Vector3i(10, 10, 1));
  EXPECT_DOUBLE_EQ(f.moves_to_goal({9, 9, 0.5}), 0);
  EXPECT_DOUBLE_EQ(f.moves_to_goal({0, 0, 0.5}), 18);
  EXPECT_DOUBLE_EQ(f.moves_to_goal({3.2, 7.9, 0.5}), 7);  // nearest node (3, 8)
  EXPECT_EQ(f.reachable_nodes(), 100u);
}

TEST(DistanceField, WallForcesDetour) {
  const Scene s = walled_room();
  const DistanceField f(s, {0, 0, 0.5}, [](const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
    return !blocked_by_wall(from) && !blocked_by_wall(to);
  });
  // From (4, 0) the robot must go up to y = 8 to pass the wall: 8 up, 5 right, 1 up.
  EXPECT_DOUBLE_EQ(f.moves_to_goal({4, 0, 0.5}), 14);
  EXPECT_DOUBLE_EQ(f.moves_to_goal({6, 0, 0.5}), 12);
  // Wall cells are invalid states: no valid move leaves them.
  EXPECT_TRUE(std::isinf(f.moves_to_goal({5, 3, 0.5})));
}

TEST(DistanceField, UnreachableIsInfinite) {
  Scene s = walled_room();
  const DistanceField f(s, {0, 0, 0.5}, [](const Eigen::Vector3d&, const Eigen::Vector3d& to) {
    return to.x() < 4.5;  // the goal side is cut off
  });
  EXPECT_TRUE(std::isinf(f.moves_to_goal({0, 0, 0.5})));
  EXPECT_DOUBLE_EQ(f.moves_to_goal({9, 9, 0.5}), 0);
}

// Landmarks A at (0, 9) and B at (4, 0) in the open room of walled_room().
Scene room_with_landmarks() {
  Scene s = walled_room();
  for (const Eigen::Vector3d& c : {Eigen::Vector3d(0, 9, 0.5), Eigen::Vector3d(4, 0, 0.5)}) {
    Region l;
    l.kind = RegionKind::Landmark;
    l.center = c;
    l.half = {0.2, 0.2, 0.5};
    s.regions.push_back(l);
  }
  return s;
}

TEST(DistanceField, ThroughALandmarkIsTheShortestDetourByOne) {
  const Scene s = room_with_landmarks();
  const auto open = [](const auto&, const auto&) { return true; };
  const DistanceField goal(s, {0, 0, 0.5}, open);
  const DistanceField via =
      DistanceField::through(s, s.regions_of(RegionKind::Landmark), goal, open);
  // From (9, 0): by A 9 + 9 + 9 = 27, by B 5 + 14 = 19; the direct way is 9.
  EXPECT_DOUBLE_EQ(goal.moves_to_goal({9, 0, 0.5}), 9);
  EXPECT_DOUBLE_EQ(via.moves_to_goal({9, 0, 0.5}), 19);
  // From (0, 0) both landmarks lie on shortest ways: 18 either way, as direct.
  EXPECT_DOUBLE_EQ(via.moves_to_goal({0, 0, 0.5}), 18);
  // On a landmark the detour is nothing: the moves from there.
  EXPECT_DOUBLE_EQ(via.moves_to_goal({4, 0, 0.5}), goal.moves_to_goal({4, 0, 0.5}));
  // From (0, 8) A (1 move, then 9) beats B (8 + 4, then 14).
  EXPECT_DOUBLE_EQ(via.moves_to_goal({0, 8, 0.5}), 10);
  EXPECT_EQ(via.reachable_nodes(), 100u);
}

TEST(DistanceField, ThroughAnUnreachableLandmarkIsInfinite) {
  Scene s = room_with_landmarks();
  std::erase_if(s.regions, [](const Region& r) {
    return r.kind == RegionKind::Landmark && r.center.x() > 1;  // keep A only
  });
  // Nothing may enter column x = 0 where A lies: A is cut off, so no detour exists.
  const auto no_west_column = [](const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
    return from.x() > 0.5 && to.x() > 0.5;
  };
  const DistanceField goal(s, {0, 0, 0.5}, no_west_column);
  const DistanceField via =
      DistanceField::through(s, s.regions_of(RegionKind::Landmark), goal, no_west_column);
  EXPECT_DOUBLE_EQ(goal.moves_to_goal({5, 5, 0.5}), 8);
  EXPECT_TRUE(std::isinf(via.moves_to_goal({5, 5, 0.5})));
  EXPECT_EQ(via.reachable_nodes(), 0u);
}

TEST(DistanceField, ThreeDimensionalLatticeThroughOffsetAnchor) {
  Scene s;
  s.bounds.lo = {0, 0, 0};
  s.bounds.hi = {4, 4, 2};
  s.robot.dims = 3;
  s.params.step_size = 1.0;
  Region goal;
  goal.kind = RegionKind::Goal;
  goal.shape = RegionShape::Sphere;
  goal.center = {3.5, 3.5, 1.5};
  goal.half = {0.1, 0, 0};
  s.regions.push_back(goal);
  // Lattice through (0.5, 0.5, 0.5): nodes 0.5 .. 3.5 on x, y and 0.5 .. 1.5 on z.
  const DistanceField f(s, {0.5, 0.5, 0.5}, [](const auto&, const auto&) { return true; });
  EXPECT_EQ(f.shape(), Eigen::Vector3i(4, 4, 2));
  EXPECT_DOUBLE_EQ(f.moves_to_goal({0.5, 0.5, 0.5}), 7);
  EXPECT_DOUBLE_EQ(f.moves_to_goal({-5, -5, -5}), 7);  // clamped to the corner node
  EXPECT_TRUE(f.nearest_node({3.4, 3.6, 1.4}).isApprox(Eigen::Vector3d(3.5, 3.5, 1.5)));
}

TEST(DistanceField, RejectsBadInput) {
  Scene s = walled_room();
  auto ok = [](const auto&, const auto&) { return true; };
  EXPECT_THROW(DistanceField(s, {20, 0, 0.5}, ok), std::invalid_argument);
  s.params.step_size = 0;
  EXPECT_THROW(DistanceField(s, {0, 0, 0.5}, ok), std::invalid_argument);
}

}  // namespace
}  // namespace ropras3::planner::heuristics
