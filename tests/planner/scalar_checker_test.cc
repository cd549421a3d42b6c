// ScalarChecker: bounds, obstacles of each kind, teams and straight motions.
#include "planner/motion/scalar_checker.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace ropras3::planner::motion {
namespace {

Scene box_world() {
  Scene s;
  s.bounds = {{0, 0, 0}, {10, 10, 4}};
  s.robot.shape = RobotShape::Box;
  s.robot.half = {0.25, 0.25, 0.25};
  s.robot.dims = 2;
  s.robot.fixed_z = 0.5;
  Box wall;
  wall.center = {5, 5, 1};
  wall.half = {0.5, 3, 1};
  s.boxes.push_back(wall);
  return s;
}

TEST(ScalarChecker, BoundsAreInclusiveAndTwoDimensionalIgnoresZ) {
  Scene s = box_world();
  ScalarChecker c(s);
  EXPECT_TRUE(c.valid({0.25, 0.25, 0.5}));
  EXPECT_FALSE(c.valid({0.2499, 0.25, 0.5}));
  EXPECT_FALSE(c.valid({9.8, 1, 0.5}));
  EXPECT_TRUE(c.valid({1, 1, 100}));  // 2-D: z is the caller's fixed height
  s.robot.dims = 3;
  EXPECT_FALSE(ScalarChecker(s).valid({1, 1, 100}));
}

TEST(ScalarChecker, WallTouchingCountsAsCollision) {
  ScalarChecker c(box_world());
  EXPECT_FALSE(c.valid({4.25, 5, 0.5}));
  EXPECT_TRUE(c.valid({4.2499999, 5, 0.5}));
  EXPECT_FALSE(c.valid({5, 5, 0.5}));
}

TEST(ScalarChecker, MotionThroughWallIsInvalidAndResolutionMatters) {
  ScalarChecker c(box_world());
  EXPECT_FALSE(c.motion_valid({2, 5, 0.5}, {8, 5, 0.5}, 0.1));
  EXPECT_TRUE(c.motion_valid({2, 1, 0.5}, {8, 1, 0.5}, 0.1));
  // With samples 6 apart both ends are valid and the wall is jumped over.
  EXPECT_TRUE(c.motion_valid({2, 5, 0.5}, {8, 5, 0.5}, 6.0));
  EXPECT_THROW(c.motion_valid({2, 5, 0.5}, {8, 5, 0.5}, 0.0), std::invalid_argument);
}

TEST(ScalarChecker, SphereDronesAvoidEachOtherAndPillars) {
  Scene s;
  s.bounds = {{0, 0, 0}, {30, 30, 4}};
  s.robot.shape = RobotShape::Sphere;
  s.robot.radius = 0.2;
  s.robot.count = 4;
  s.robot.dims = 3;
  Cylinder pillar;
  pillar.center = {15, 15, 2};
  pillar.radius = 1;
  pillar.half_length = 2;
  s.cylinders.push_back(pillar);
  ScalarChecker c(s);
  EXPECT_FALSE(c.valid({16.2, 15, 1}));
  EXPECT_TRUE(c.valid({16.2000001, 15, 1}));
  std::vector<Eigen::Vector3d> team = {{1, 1, 1}, {2, 1, 1}, {3, 1, 1}, {4, 1, 1}};
  EXPECT_TRUE(c.valid_team(team));
  team[1] = {1.4, 1, 1};  // touching drone 0
  EXPECT_FALSE(c.valid_team(team));
  team.pop_back();
  EXPECT_THROW(c.valid_team(team), std::invalid_argument);
}

TEST(ScalarChecker, RejectsBadRobot) {
  Scene s = box_world();
  s.robot.half = {-1, 1, 1};
  EXPECT_THROW(ScalarChecker{s}, std::invalid_argument);
  s = box_world();
  s.robot.count = 0;
  EXPECT_THROW(ScalarChecker{s}, std::invalid_argument);
}

}  // namespace
}  // namespace ropras3::planner::motion
