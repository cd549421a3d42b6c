// The reference planner's settings derived from the scene: the free-space scale shrinks with
// clutter and repeats exactly, the default range is kRangeScale of it, and a world's rrt_*
// entries override the derived values (an entry out of range is refused by name).
#include "planner/motion/rrt_settings.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "tests/planner/scene_builder.h"

namespace ropras3::planner::motion {
namespace {
using planner::testing::maze_problem;

Scene open_box() {
  Scene s;
  s.bounds = {{0, 0, 0}, {20, 20, 1}};
  s.robot.dims = 2;
  s.robot.half = {0.25, 0.25, 0.25};
  s.robot.fixed_z = 0.5;
  return s;
}

TEST(RrtSettings, FreeSpaceScaleShrinksWithClutterAndRepeats) {
  const Scene open = open_box();
  const double a = free_space_scale(open, 0.125);
  EXPECT_EQ(a, free_space_scale(open, 0.125));  // seeded: one scene, one scale
  // Rays from inside a 19.5 m square to its walls: a mean free length of several metres.
  EXPECT_GT(a, 5);
  EXPECT_LT(a, 19.5 * 1.5);
  Scene walls = open;  // corridors 2 m apart
  for (int i = 1; i < 10; ++i) {
    Box b;
    b.center = {2.0 * i, 10, 0.5};
    b.half = {0.1, 9, 0.5};
    walls.boxes.push_back(b);
  }
  const double w = free_space_scale(walls, 0.125);
  EXPECT_LT(w, a / 2);
  EXPECT_GT(w, 0.5);
  const RrtSettings r = resolve_settings({}, walls, 2);
  EXPECT_DOUBLE_EQ(r.range, kRangeScale * w);
  EXPECT_THROW(free_space_scale(walls, 0), std::invalid_argument);
}

TEST(RrtSettings, ReferenceSettingsAreDerivedUnlessTheWorldSaysOtherwise) {
  Scene s = maze_problem(1).scene;
  RrtSettings r = reference_settings(s);
  EXPECT_EQ(r.max_seconds, 0);  // an iteration cap, never the clock
  EXPECT_EQ(r.max_iterations, kReferenceIterations);
  EXPECT_EQ(r.range, 0);  // derived when the planner resolves it
  EXPECT_TRUE(r.lattice_fallback);
  EXPECT_FALSE(r.extend_to_collision);
  EXPECT_TRUE(r.balance);
  s.params.extra["rrt_range"] = 4;
  s.params.extra["rrt_extend"] = 1;
  s.params.extra["rrt_balance"] = 0;
  s.params.extra["rrt_max_iterations"] = 30000;
  r = reference_settings(s);
  EXPECT_EQ(r.range, 4);
  EXPECT_TRUE(r.extend_to_collision);
  EXPECT_FALSE(r.balance);
  EXPECT_EQ(r.max_iterations, 30000);
  s.params.extra["rrt_max_iterations"] = 0.5;
  try {
    reference_settings(s);
    ADD_FAILURE() << "a fractional iteration cap was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rrt_max_iterations"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ropras3::planner::motion
