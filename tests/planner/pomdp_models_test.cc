#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "planner/scenarios/dronetag_model.h"
#include "planner/scenarios/lightdark_model.h"
#include "planner/scenarios/navigation_model.h"
#include "planner/scenarios/scenario.h"
#include "tests/planner/scene_builder.h"

namespace ropras3::planner::pomdp {
namespace {
using namespace planner::scenarios;

using testing::at;

TEST(NavigationModel, MoveIntoWallStaysInPlace) {
  Scene scene = testing::small_maze();
  scene.params.slip_prob = 0;
  const NavigationModel m(scene, testing::box_free_space(scene));
  Rng rng(1);
  const Move east = 0;
  const Step st = m.step(at(9, 5), std::span<const Move>(&east, 1), rng);
  EXPECT_DOUBLE_EQ(st.next.x[0], 9);
  EXPECT_EQ(st.next.t, 1);
  EXPECT_DOUBLE_EQ(st.reward, scene.params.step_reward);
  const Move north = 2;
  EXPECT_DOUBLE_EQ(m.step(at(9, 5), std::span<const Move>(&north, 1), rng).next.x[1], 6);
}

TEST(NavigationModel, ReadingsOnlyInLandmarksAndLikelihoodAgrees) {
  const Scene scene = testing::small_maze();
  const NavigationModel m(scene, testing::box_free_space(scene));
  Rng rng(2);
  const Observation dark = m.observe(at(3, 3), rng);
  EXPECT_FALSE(dark.reading);
  const Observation lit = m.observe(at(8, 15), rng);
  ASSERT_TRUE(lit.reading);
  EXPECT_NEAR(lit.v[0], 8, 0.6);
  EXPECT_GT(m.log_likelihood(lit, at(8, 15)), m.log_likelihood(lit, at(9, 15)));
  EXPECT_EQ(m.log_likelihood(lit, at(3, 3)), Model::kImpossibleLogLikelihood);
  EXPECT_EQ(m.log_likelihood(dark, at(8, 15)), Model::kImpossibleLogLikelihood);
  EXPECT_EQ(m.log_likelihood(dark, at(3, 3)), 0.0);
}

TEST(NavigationModel, MacroRewardIsDiscountedAndStopsAtTheGoal) {
  Scene scene = testing::small_maze();
  scene.params.slip_prob = 0;
  const NavigationModel m(scene, testing::box_free_space(scene));
  Rng rng(3);
  MacroAction a;
  a.moves = {0, 0, 0, 0, 0};  // east from (15, 18): the goal (x >= 16.9) is entered at step 2
  const MacroStep ms = m.step_macro(at(15, 18), a, rng);
  EXPECT_EQ(ms.steps, 2);
  EXPECT_TRUE(ms.next.terminal);
  const double g = scene.params.discount;
  EXPECT_NEAR(ms.reward, scene.params.step_reward + g * (scene.params.step_reward + 800), 1e-9);
}

TEST(NavigationModel, InitialBeliefCoversBothSpawns) {
  const Scene scene = testing::small_maze();
  const NavigationModel m(scene, testing::box_free_space(scene));
  Rng rng(4);
  int low = 0;
  for (int i = 0; i < 400; ++i) {
    const State s = m.sample_initial(rng);
    low += s.x[1] < 8;
    EXPECT_TRUE(s.x[1] == 3 || s.x[1] == 12);
  }
  EXPECT_NEAR(low / 400.0, 0.5, 0.1);
}

TEST(NavigationModel, RefusesSceneWithoutGoal) {
  Scene scene = testing::small_maze();
  std::erase_if(scene.regions, [](const Region& r) { return r.kind == RegionKind::Goal; });
  EXPECT_THROW(NavigationModel(scene, testing::box_free_space(scene)), std::invalid_argument);
  scene.params.scenario = "bogus";
  EXPECT_THROW(make_model(scene, testing::box_free_space(scene)), std::invalid_argument);
}

TEST(NavigationModel, ThreeDimensionalMovesUseZ) {
  Scene scene = testing::small_3d();
  scene.params.slip_prob = 0;
  const NavigationModel m(scene, testing::box_free_space(scene));
  Rng rng(5);
  const Move up = 4;
  const Step st = m.step(at(2, 6, 2), std::span<const Move>(&up, 1), rng);
  EXPECT_DOUBLE_EQ(st.next.x[2], 3);
  EXPECT_EQ(m.state_dims(), 3);
}

TEST(LightDarkModel, LightGivesReadingsAndGoalEnds) {
  const Scene scene = testing::lightdark(21);
  const LightDarkModel m(scene);
  const auto& e = m.episode();
  Rng rng(6);
  const Move east = 0;
  // Step into the stripe from its left.
  const Step lit = m.step(at(e.light_x - 0.5, 4), std::span<const Move>(&east, 1), rng);
  EXPECT_TRUE(lit.obs.reading);
  const Step goal = m.step(at(e.goal.x() - 0.5, e.goal.y()), std::span<const Move>(&east, 1), rng);
  EXPECT_TRUE(goal.next.terminal);
  EXPECT_TRUE(goal.obs.terminal);
  EXPECT_NEAR(goal.reward, 100 - 0.1, 1e-12);
}

// Reaching max_steps (60 here) ends the episode with the timeout reward, in the dark and in the
// light alike; one step earlier it does not.
TEST(LightDarkModel, TheLastStepOfTheHorizonEndsWithTheTimeoutReward) {
  const Scene scene = testing::lightdark(21);
  const LightDarkModel m(scene);
  const auto& e = m.episode();
  ASSERT_EQ(scene.params.max_steps, 60);
  Rng rng(16);
  const Move north = 2;
  // The start mean is at least 4 from the light's x and from the goal (the episode's rules),
  // so a step north of it (or of a point 1 below it, to stay inside the 8 x 8 bounds) is dark
  // and short of the goal.
  const double y = e.start_mean.y() < 4 ? e.start_mean.y() : e.start_mean.y() - 1;
  State dark = at(e.start_mean.x(), y);
  dark.t = 59;
  const Step end = m.step(dark, std::span<const Move>(&north, 1), rng);
  ASSERT_FALSE(m.lit(m.robot_position(end.next, 0)));
  ASSERT_GT((m.robot_position(end.next, 0).head<2>() - e.goal).norm(), 1.0);
  EXPECT_EQ(end.next.t, 60);
  EXPECT_TRUE(end.next.terminal);
  EXPECT_TRUE(end.obs.terminal);
  EXPECT_NEAR(end.reward, -0.1 - 100, 1e-12);
  dark.t = 58;
  const Step before = m.step(dark, std::span<const Move>(&north, 1), rng);
  EXPECT_FALSE(before.next.terminal);
  EXPECT_NEAR(before.reward, -0.1, 1e-12);
  // In the light the timeout ends the episode too (and the last step still reads).
  State lit = at(e.light_x, y);
  lit.t = 59;
  const Step lit_end = m.step(lit, std::span<const Move>(&north, 1), rng);
  ASSERT_TRUE(m.lit(m.robot_position(lit_end.next, 0)));
  EXPECT_TRUE(lit_end.next.terminal);
  EXPECT_TRUE(lit_end.obs.reading);
  EXPECT_NEAR(lit_end.reward, -0.1 - 100, 1e-12);
}

TEST(DroneTagModel, CaptureEndsWithRewardAndObservationCarriesDrones) {
  const Scene scene = testing::drone_arena();
  const DroneTagModel m(scene, testing::box_free_space(scene, 0.1));
  Rng rng(7);
  State s = m.sample_initial(rng);
  // Put the target next to drone 0.
  const Eigen::Vector3d d0 = m.robot_position(s, 0);
  for (int a = 0; a < 3; ++a) s.x[12 + a] = d0[a] + (a == 0 ? 1.0 : 0.0);
  const std::array<Move, 4> joint{0, 1, 2, 3};
  const Step st = m.step(s, joint, rng);
  EXPECT_TRUE(st.next.terminal);
  EXPECT_NEAR(st.reward, 500 - 0.1, 1e-12);
  EXPECT_TRUE(st.obs.reading);
  EXPECT_EQ(st.obs.n, 15);
  EXPECT_DOUBLE_EQ(st.obs.v[0], st.next.x[0]);
  State other = st.next;
  other.x[0] += 3;
  m.condition(other, st.obs);
  EXPECT_DOUBLE_EQ(other.x[0], st.next.x[0]);
}

TEST(DroneTagModel, TargetStartsUniformAndDronesAtTheCentre) {
  const Scene scene = testing::drone_arena();
  const DroneTagModel m(scene, testing::box_free_space(scene, 0.1));
  Rng rng(8);
  double mean_x = 0;
  for (int i = 0; i < 1000; ++i) {
    const State s = m.sample_initial(rng);
    mean_x += m.target_position(s).x() / 1000;
    EXPECT_NEAR(m.robot_position(s, 2).x(), 14.25, 1e-12);
  }
  EXPECT_NEAR(mean_x, 15, 1.0);
}

}  // namespace
}  // namespace ropras3::planner::pomdp

namespace ropras3::planner::pomdp {
namespace {
using namespace planner::scenarios;

// arrive() on a state the environment read from MuJoCo judges it like the model's own step.
TEST(Model, ArriveJudgesAReachedStateLikeStep) {
  Scene scene = testing::small_maze();
  scene.params.slip_prob = 0;
  const NavigationModel m(scene, testing::box_free_space(scene));
  Rng a(9), b(9);
  State s;
  s.x[0] = 17;
  s.x[1] = 16;
  const Move north = 2;
  const Step stepped = m.step(s, std::span<const Move>(&north, 1), a);
  State reached = s;
  reached.x[1] = 17;
  reached.t = 1;
  const Step judged = m.arrive(reached, b);
  EXPECT_EQ(judged.next.terminal, stepped.next.terminal);
  EXPECT_TRUE(judged.next.terminal);
  EXPECT_DOUBLE_EQ(judged.reward, stepped.reward);
}

}  // namespace
}  // namespace ropras3::planner::pomdp
