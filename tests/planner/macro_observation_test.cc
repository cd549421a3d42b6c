// The macro observation (Model::step_macro): a macro action that receives several readings is
// labelled by the last one, whatever dark steps follow it; one with none by "no reading"; and
// the label says whether the run ended terminal, which also stops the run.
#include <gtest/gtest.h>

#include <array>

#include "planner/scenarios/dronetag_model.h"
#include "planner/scenarios/navigation_model.h"
#include "tests/planner/scene_builder.h"

namespace ropras3::planner::pomdp {
namespace {
using scenarios::DroneTagModel;
using scenarios::NavigationModel;
using testing::make_region;

using testing::at;

MacroAction repeat(Move m, int n) {
  return {1, std::vector<Move>(std::size_t(n), m)};
}

Observation labelled(Observation o, bool terminal) {
  o.terminal = terminal;
  return o;
}

// The small maze without slip; its landmark covers x 6.4 .. 9.6 at y = 15 and its unit-step
// lattice runs through whole numbers, so walking east along y = 15 from x = 5 reads at
// x = 7, 8 and 9 and nowhere else.
struct Maze {
  Scene scene = [] {
    Scene s = testing::small_maze();
    s.params.slip_prob = 0;
    return s;
  }();
  NavigationModel model{scene, testing::box_free_space(scene)};
};

TEST(MacroObservation, SeveralReadingsAreSummarisedByTheLastOne) {
  const Maze f;
  const NavigationModel& m = f.model;
  ASSERT_EQ(m.obs_resolution(), 1.0);  // max(step, 4 sigma) with sigma 0.1
  Rng rng(1);
  // Six moves east: readings at x = 7, 8, 9, then two dark steps to x = 11.
  const MacroStep six = m.step_macro(at(5, 15), repeat(0, 6), rng);
  EXPECT_EQ(six.steps, 6);
  EXPECT_DOUBLE_EQ(six.next.x[0], 11);
  ASSERT_TRUE(six.last_reading.reading);
  EXPECT_NEAR(six.last_reading.v[0], 9, 0.5) << "the last reading, not the first (x = 7)";
  EXPECT_NEAR(six.last_reading.v[1], 15, 0.5);
  EXPECT_EQ(six.key, m.key(labelled(six.last_reading, false)));
  // Stopping at the last reading's cell (four moves) gives the same label; stopping at the
  // first (two moves) does not.
  const MacroStep four = m.step_macro(at(5, 15), repeat(0, 4), rng);
  const MacroStep two = m.step_macro(at(5, 15), repeat(0, 2), rng);
  ASSERT_TRUE(two.last_reading.reading);
  EXPECT_NEAR(two.last_reading.v[0], 7, 0.5);
  EXPECT_EQ(six.key, four.key);
  EXPECT_NE(six.key, two.key);
  // Without any reading: the "no reading" label, the same for any dark run.
  const MacroStep dark = m.step_macro(at(3, 3), repeat(2, 3), rng);
  EXPECT_FALSE(dark.last_reading.reading);
  EXPECT_EQ(dark.key, m.key(Observation{}));
  EXPECT_EQ(dark.key, m.step_macro(at(12, 3), repeat(0, 5), rng).key);
  EXPECT_NE(dark.key, six.key);
}

TEST(MacroObservation, ATerminalRunStopsAndIsLabelledTerminal) {
  Maze f;
  Rng rng(2);
  // East from (15, 18): the goal (x >= 16.9) is entered on the second move; no reading there.
  const MacroStep goal = f.model.step_macro(at(15, 18), repeat(0, 5), rng);
  EXPECT_EQ(goal.steps, 2);
  EXPECT_TRUE(goal.next.terminal);
  EXPECT_FALSE(goal.last_reading.reading);
  EXPECT_EQ(goal.key, f.model.key(labelled(Observation{}, true)));
  EXPECT_NE(goal.key, f.model.key(Observation{}));
  // A danger zone ends a run the same way.
  const MacroStep danger = f.model.step_macro(at(16, 8), repeat(1, 5), rng);
  EXPECT_TRUE(danger.next.terminal);
  EXPECT_LT(danger.steps, 5);
  EXPECT_EQ(danger.key, goal.key);

  // With a landmark over the goal, the run ending there reads on its last steps: its label
  // is that reading and "terminal", not the reading alone.
  f.scene.regions.push_back(make_region(RegionKind::Landmark, {18, 18, 0.5}, {2, 2, 0.5}));
  const NavigationModel lit(f.scene, testing::box_free_space(f.scene));
  const MacroStep read_goal = lit.step_macro(at(14, 18), repeat(0, 6), rng);
  EXPECT_EQ(read_goal.steps, 3);
  EXPECT_TRUE(read_goal.next.terminal);
  ASSERT_TRUE(read_goal.last_reading.reading);
  EXPECT_NEAR(read_goal.last_reading.v[0], 17, 0.5);
  EXPECT_EQ(read_goal.key, lit.key(labelled(read_goal.last_reading, true)));
  EXPECT_NE(read_goal.key, lit.key(labelled(read_goal.last_reading, false)));
}

// Drone Tag labels by the target reading alone: the drones' own positions, which every
// observation carries, follow from the actions and do not split the tree.
TEST(MacroObservation, DroneTagLabelsByTheTargetReadingOnly) {
  const Scene scene = testing::drone_arena();
  const DroneTagModel m(scene, testing::box_free_space(scene, 0.1));
  Rng rng(3);
  State s = m.sample_initial(rng);
  m.set_target_position(s, {16, 16, 2});
  m.set_robot_position(s, 0, {14, 16, 2});  // senses the target; the others are far
  m.set_robot_position(s, 1, {4, 4, 2});
  m.set_robot_position(s, 2, {4, 26, 2});
  m.set_robot_position(s, 3, {26, 4, 2});
  const Observation near = m.arrive(s, rng).obs;
  ASSERT_TRUE(near.reading);
  ASSERT_FALSE(near.terminal);
  Observation moved = near;
  for (int i = 3; i < 12; ++i) moved.v[i] += 1.5;  // drones 1-3 elsewhere
  EXPECT_EQ(m.key(near), m.key(moved));
  Observation other = near;
  other.v[12] += 2 * m.obs_resolution();  // the target two cells east
  EXPECT_NE(m.key(near), m.key(other));
  Observation unsensed = near;
  unsensed.reading = false;
  unsensed.n = 12;
  EXPECT_EQ(m.key(unsensed), m.key(Observation{}));
}

}  // namespace
}  // namespace ropras3::planner::pomdp
