#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "planner/pomdp/rules.h"
#include "planner/scenarios/dronetag_rules.h"
#include "planner/scenarios/lightdark_rules.h"
#include "tests/planner/scene_builder.h"

namespace ropras3::planner::pomdp {
namespace {
namespace rules = planner::scenarios::rules;

TEST(Rules, SlipIn2DGoesOrthogonalOnly) {
  Rng rng(1);
  std::array<int, 4> counts{};
  const int n = 40000;
  for (int i = 0; i < n; ++i) ++counts[rules::draw_slip(Move(0), 2, 0.2, rng)];
  EXPECT_NEAR(counts[0] / double(n), 0.8, 0.01);
  EXPECT_EQ(counts[1], 0);  // never the opposite move
  EXPECT_NEAR(counts[2] / double(n), 0.1, 0.01);
  EXPECT_NEAR(counts[3] / double(n), 0.1, 0.01);
  EXPECT_DOUBLE_EQ(rules::slip_probability(Move(1), Move(0), 2, 0.2), 0.0);
  EXPECT_DOUBLE_EQ(rules::slip_probability(Move(3), Move(0), 2, 0.2), 0.1);
}

TEST(Rules, SlipIn3DSpreadsOverTheOtherFive) {
  Rng rng(2);
  std::array<int, 6> counts{};
  const int n = 60000;
  for (int i = 0; i < n; ++i) ++counts[rules::draw_slip(Move(4), 3, 0.2, rng)];
  for (int m = 0; m < 6; ++m)
    EXPECT_NEAR(counts[m] / double(n), rules::slip_probability(Move(m), Move(4), 3, 0.2), 0.01)
        << "move " << m;
}

TEST(Rules, LightDarkEpisodeKeepsItsDistances) {
  Rng rng(3);
  Bounds b;
  b.hi = {8, 8, 1};
  for (int i = 0; i < 200; ++i) {
    const auto e = rules::draw_lightdark_episode(b, rng);
    EXPECT_GE((e.start_mean - e.goal).norm(), 4);
    EXPECT_GE(std::abs(e.start_mean.x() - e.light_x), 4);
    EXPECT_GE(std::abs(e.goal.x() - e.light_x), 4);
    EXPECT_TRUE((e.goal.array() >= 0).all() && (e.goal.array() <= 8).all());
  }
}

TEST(Rules, LightDarkEpisodeRoundTripsThroughTheScene) {
  const Scene s = testing::lightdark(11);
  const auto e = rules::lightdark_episode_of(s);
  ASSERT_EQ(s.regions_of(RegionKind::Light).size(), 1u);
  const Region& light = *s.regions_of(RegionKind::Light).front();
  EXPECT_TRUE(light.contains({e.light_x + 0.29, 3, 0.5}));
  EXPECT_FALSE(light.contains({e.light_x + 0.31, 3, 0.5}));
  const Region& goal = *s.regions_of(RegionKind::Goal).front();
  EXPECT_TRUE(goal.contains({e.goal.x() + 0.49, e.goal.y(), 0.5}));
  Scene empty = s;
  empty.params.extra.erase("light_x");
  EXPECT_THROW(rules::lightdark_episode_of(empty), std::invalid_argument);
}

TEST(Rules, TargetFleesTheClosestDrone) {
  rules::DroneTagRules r;
  r.bounds.hi = {30, 30, 4};
  Rng rng(4);
  const std::array<Eigen::Vector3d, 2> drones{Eigen::Vector3d(10, 10, 2),
                                              Eigen::Vector3d(20, 20, 2)};
  const Eigen::Vector3d next = rules::target_step(r, {13, 10, 2}, drones, rng);
  EXPECT_TRUE(next.isApprox(Eigen::Vector3d(13.5, 10, 2)));
}

TEST(Rules, TargetTeleportsAcrossTheBoundary) {
  rules::DroneTagRules r;
  r.bounds.hi = {30, 30, 4};
  Rng rng(5);
  const std::array<Eigen::Vector3d, 1> drones{Eigen::Vector3d(27, 15, 2)};
  // Fleeing east from x = 29.8 leaves the box: it reappears at the west side.
  const Eigen::Vector3d next = rules::target_step(r, {29.8, 15, 2}, drones, rng);
  EXPECT_NEAR(next.x(), 0.3, 1e-9);
  EXPECT_NEAR(next.y(), 15, 1e-9);
}

// worlds/dronetag.xml: `bounds` is the box a drone's body stays in, its walls' inner faces. A
// target 0.2 m from the north face (as far as a drone's centre gets) flees a drone south-east
// of it: the step ends 0.04 m from the face, inside the body box, where the free-space check
// (a drone's body) refuses it. Wrapping at the body box kept it there for good; the rules wrap
// at the box a drone's centre can occupy, so it comes out at the south side.
TEST(Rules, TargetAtTheEdgeWrapsInsteadOfStandingStill) {
  Scene scene;
  scene.bounds.lo = {-0.5, -0.5, 0};
  scene.bounds.hi = {30.5, 30.5, 4.5};
  scene.robot.half = {0.2, 0.2, 0.06};
  scene.params.step_size = 0.5;
  const auto body_fits = [&](const Eigen::Vector3d& p) {
    return ((p - scene.bounds.lo).array() >= scene.robot.half.array()).all() &&
           ((scene.bounds.hi - p).array() >= scene.robot.half.array()).all();
  };
  const Eigen::Vector3d target(23.63, 30.3, 3.0);
  const std::array<Eigen::Vector3d, 1> drones{Eigen::Vector3d(25.25, 29.75, 3.75)};
  Rng rng(7);
  rules::DroneTagRules r = rules::DroneTagRules::from_scene(scene);
  EXPECT_NEAR(r.bounds.hi.y(), 30.3, 1e-12);
  const Eigen::Vector3d next = rules::target_step(r, target, drones, rng, body_fits);
  EXPECT_LT(next.y(), 0.5);  // out at the south side
  EXPECT_TRUE(body_fits(next));
  r.bounds = scene.bounds;  // the body box, as before: the target stays where it is
  EXPECT_EQ(rules::target_step(r, target, drones, rng, body_fits), target);
}

TEST(Rules, TargetWandersByCardinalStepsWhenAlone) {
  rules::DroneTagRules r;
  r.bounds.hi = {30, 30, 4};
  Rng rng(6);
  const std::array<Eigen::Vector3d, 1> drones{Eigen::Vector3d(2, 2, 2)};
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d next = rules::target_step(r, {15, 15, 2}, drones, rng);
    EXPECT_NEAR((next - Eigen::Vector3d(15, 15, 2)).norm(), 0.5, 1e-9);
  }
  EXPECT_TRUE(rules::target_sensed(r, drones, {5, 5, 2}));
  EXPECT_FALSE(rules::target_sensed(r, drones, {6, 6, 2}));
  EXPECT_TRUE(rules::target_captured(r, drones, {3, 3, 2}));
}

TEST(Rules, NavigationOutcomePrefersDangerAndEndsAtTheHorizon) {
  const Scene s = testing::small_maze();
  const auto goals = s.regions_of(RegionKind::Goal), dangers = s.regions_of(RegionKind::Danger);
  auto out = rules::navigation_outcome(goals, dangers, {18, 18, 0}, true, s.params, 5, 0);
  EXPECT_TRUE(out.goal && out.terminal);
  EXPECT_DOUBLE_EQ(out.reward, s.params.step_reward + s.params.goal_reward);
  out = rules::navigation_outcome(goals, dangers, {13, 8, 0.5}, true, s.params, 5, 0);
  EXPECT_TRUE(out.danger && out.terminal);
  out = rules::navigation_outcome(goals, dangers, {1, 1, 0.5}, true, s.params, 200, -100);
  EXPECT_TRUE(out.terminal && !out.goal && !out.danger);
  EXPECT_DOUBLE_EQ(out.reward, s.params.step_reward - 100);
}

}  // namespace
}  // namespace ropras3::planner::pomdp

namespace ropras3::planner::pomdp {
namespace {
namespace rules = planner::scenarios::rules;

TEST(LightDarkRules, ReadTheWorldsEntriesAndRefuseBadOnesByName) {
  TaskParams p;
  const rules::LightDarkRules d = rules::LightDarkRules::from_params(p);
  EXPECT_DOUBLE_EQ(d.light_half_width, 0.3);
  EXPECT_DOUBLE_EQ(d.timeout_reward, -100);
  p.extra["light_half_width"] = 0.6;
  p.extra["goal_radius"] = 0.25;
  p.extra["timeout_reward"] = -7;
  p.extra["min_start_goal"] = 1;
  const rules::LightDarkRules r = rules::LightDarkRules::from_params(p);
  EXPECT_DOUBLE_EQ(r.light_half_width, 0.6);
  EXPECT_DOUBLE_EQ(r.goal_radius, 0.25);
  EXPECT_DOUBLE_EQ(r.timeout_reward, -7);
  EXPECT_DOUBLE_EQ(r.min_start_goal, 1);
  p.extra["goal_radius"] = -1;
  try {
    (void)rules::LightDarkRules::from_params(p);
    FAIL() << "a negative goal radius was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("goal_radius"), std::string::npos) << e.what();
  }
}

TEST(LightDarkRules, TheEpisodeLayoutUsesThem) {
  Scene s;
  s.bounds.lo = {0, 0, 0};
  s.bounds.hi = {8, 8, 1};
  s.robot.fixed_z = 0.5;
  s.params.extra["light_half_width"] = 0.7;
  s.params.extra["goal_radius"] = 0.2;
  s.params.extra["min_start_goal"] = 6;
  Rng rng(5);
  const auto rules = rules::LightDarkRules::from_params(s.params);
  for (int k = 0; k < 50; ++k) {
    const auto e = rules::draw_lightdark_episode(s.bounds, rng, rules);
    EXPECT_GE((e.start_mean - e.goal).norm(), 6);
  }
  rules::apply_lightdark_episode(s, rules::draw_lightdark_episode(s.bounds, rng, rules));
  for (const Region& r : s.regions) {
    if (r.kind == RegionKind::Light) {
      EXPECT_DOUBLE_EQ(r.half.x(), 0.7);
    }
    if (r.kind == RegionKind::Goal) {
      EXPECT_DOUBLE_EQ(r.half.x(), 0.2);
    }
  }
}

// MAGIC draws its episodes in an 8 x 8 box but lets the agent move freely: a world gives the
// draw box (draw_xlo .. draw_yhi) apart from the bounds that stop moves.
TEST(LightDarkRules, EpisodesAreDrawnInTheDrawBoxNotTheBounds) {
  Scene s;
  s.bounds.lo = {-8, -8, 0};
  s.bounds.hi = {16, 16, 1};
  s.robot.fixed_z = 0.5;
  s.params.extra["draw_xlo"] = 0;
  s.params.extra["draw_ylo"] = 0;
  s.params.extra["draw_xhi"] = 8;
  s.params.extra["draw_yhi"] = 8;
  const auto rules = rules::LightDarkRules::from_params(s.params);
  ASSERT_TRUE(rules.draw_box.has_value());
  Rng rng(9);
  auto in_box = [](const Eigen::Vector2d& p) {
    return (p.array() >= 0).all() && (p.array() <= 8).all();
  };
  for (int k = 0; k < 200; ++k) {
    const auto e = rules::draw_lightdark_episode(s.bounds, rng, rules);
    EXPECT_TRUE(in_box(e.start_mean)) << e.start_mean.transpose();
    EXPECT_TRUE(in_box(e.goal)) << e.goal.transpose();
    EXPECT_TRUE(e.light_x >= 0 && e.light_x <= 8) << e.light_x;
  }
  // Without the entries the bounds are the draw box (the layouts spread over all of them).
  Scene plain = s;
  for (const char* n : {"draw_xlo", "draw_ylo", "draw_xhi", "draw_yhi"})
    plain.params.extra.erase(n);
  const auto wide = rules::LightDarkRules::from_params(plain.params);
  EXPECT_FALSE(wide.draw_box.has_value());
  bool outside = false;
  for (int k = 0; k < 200 && !outside; ++k)
    outside = !in_box(rules::draw_lightdark_episode(plain.bounds, rng, wide).goal);
  EXPECT_TRUE(outside);
  // The lit stripe covers the bounds in y, as MAGIC's light is lit at every y.
  rules::apply_lightdark_episode(s, rules::draw_lightdark_episode(s.bounds, rng, rules));
  const Region& light = *s.regions_of(RegionKind::Light).front();
  const double lx = rules::lightdark_episode_of(s).light_x;
  EXPECT_TRUE(light.contains({lx, -7.5, 0.5}));
  EXPECT_TRUE(light.contains({lx, 15.5, 0.5}));
}

TEST(LightDarkRules, ADrawBoxNeedsAllFourEntriesInsideTheBounds) {
  TaskParams p;
  p.extra["draw_xlo"] = 0;
  p.extra["draw_ylo"] = 0;
  p.extra["draw_xhi"] = 8;
  try {
    (void)rules::LightDarkRules::from_params(p);
    FAIL() << "three of the four draw entries were accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("draw_yhi"), std::string::npos) << e.what();
  }
  p.extra["draw_yhi"] = -1;
  EXPECT_THROW((void)rules::LightDarkRules::from_params(p), std::invalid_argument);
  p.extra["draw_yhi"] = 8;
  Bounds small;
  small.hi = {6, 6, 1};
  Rng rng(1);
  try {
    (void)rules::draw_lightdark_episode(small, rng, rules::LightDarkRules::from_params(p));
    FAIL() << "a draw box reaching outside the bounds was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("draw_xlo"), std::string::npos) << e.what();
  }
}

TEST(DroneTagRules, FleeRadiusComesFromTheWorld) {
  Scene s;
  s.params.extra["flee_radius"] = 2.5;
  EXPECT_DOUBLE_EQ(rules::DroneTagRules::from_scene(s).flee_radius, 2.5);
}

}  // namespace
}  // namespace ropras3::planner::pomdp
