// StepOverlay turns the episode's step records into overlays: particles from the belief
// sample, the rest of the macro action as a polyline, the last reading, the status line.
#include <gtest/gtest.h>

#include "sim/experiment/step_overlay.h"

namespace ropras3::sim::experiment {
namespace {

// Move letters as the planner's moves: E, W, N, S, U, D.
std::vector<planner::Move> moves(const std::string& letters) {
  std::vector<planner::Move> out;
  for (char c : letters) out.push_back(planner::Move(std::string("EWNSUD").find(c)));
  return out;
}

TEST(StepOverlay, FollowsTheStepRecords) {
  StepOverlay s("rop", 1.0, 0.5);
  StepRecord step0;
  step0.t = 0;
  step0.plan = PlanRecord{{1, moves("EEN")}, {}};
  step0.belief.mean = {2, 3, 0};
  step0.belief.particles = {{2, 3, 0.5}, {2.5, 3, 0.5}};
  const render::OverlayData& a = s.during(step0);
  ASSERT_EQ(a.particles.size(), 2u);
  EXPECT_DOUBLE_EQ(a.particles[1].x(), 2.5);
  EXPECT_DOUBLE_EQ(a.particles[1].z(), 0.5);
  EXPECT_FALSE(a.target_belief);
  ASSERT_EQ(a.plans.size(), 1u);
  ASSERT_EQ(a.plans[0].size(), 4u);  // start + 3 moves, from the belief mean without a start
  EXPECT_EQ(a.plans[0].back(), Eigen::Vector3d(4, 4, 0));

  step0.truth.dims = 2;
  step0.truth.robots = {{3, 3, 0.5}};
  step0.reward = -0.1;
  step0.obs.reading = true;
  step0.obs.n = 2;
  step0.obs.v[0] = 3.05;
  step0.obs.v[1] = 2.95;
  const render::OverlayData& b = s.after(step0);
  EXPECT_EQ(b.step, 1);
  EXPECT_NEAR(b.reward, -0.1, 1e-12);
  ASSERT_EQ(b.readings.size(), 1u);
  EXPECT_DOUBLE_EQ(b.readings[0].value.x(), 3.05);
  EXPECT_DOUBLE_EQ(b.readings[0].value.z(), 0.5);  // 2-D worlds draw at the plane's height
  ASSERT_TRUE(b.readings[0].sensor);
  EXPECT_EQ(*b.readings[0].sensor, Eigen::Vector3d(3, 3, 0.5));

  // The next step of the same macro action: one move done, three points left.
  StepRecord step1;
  step1.t = 1;
  const render::OverlayData& c = s.during(step1);
  ASSERT_EQ(c.plans.size(), 1u);
  EXPECT_EQ(c.plans[0].size(), 3u);
  EXPECT_EQ(c.plans[0].front(), Eigen::Vector3d(3, 3, 0.5));  // from the true position
  EXPECT_EQ(s.finished("goal").outcome, "goal");
  EXPECT_EQ(status_line(s.current()), "step 1   reward -0.1   rop   goal");
}

TEST(StepOverlay, AChasedTargetShowsItsBelief) {
  StepOverlay s("rop", 0.5, 0);
  StepRecord step;
  step.belief.of_target = true;
  step.belief.mean = {10, 12, 2};
  step.belief.spread = {3, 4, 1};
  step.belief.particles = {{10, 12, 2}};
  const render::OverlayData& o = s.during(step);
  ASSERT_TRUE(o.target_belief);
  EXPECT_EQ(*o.target_belief, Eigen::Vector3d(10, 12, 2));
  EXPECT_EQ(o.target_spread, Eigen::Vector3d(3, 4, 1));
  EXPECT_EQ(o.particles.size(), 1u);
}

// The first plan starts at the robot's true start (Maze2D: not the belief mean between two
// spawns), and the recorded weights colour the particles.
TEST(StepOverlay, TheFirstPlanStartsAtTheTrueStart) {
  Positions start;
  start.dims = 2;
  start.robots = {{1, 7, 0}};
  StepOverlay s("rop", 1.0, 0.5, start);
  StepRecord step;
  step.plan = PlanRecord{{1, moves("NE")}, {}};
  step.belief.mean = {5, 5, 0};
  step.belief.particles = {{1, 7, 0.5}, {9, 3, 0.5}};
  step.belief.weights = {1.0, 0.25};
  const render::OverlayData& o = s.during(step);
  ASSERT_EQ(o.plans.size(), 1u);
  ASSERT_EQ(o.plans[0].size(), 3u);
  EXPECT_EQ(o.plans[0][0], Eigen::Vector3d(1, 7, 0.5));
  EXPECT_EQ(o.plans[0][2], Eigen::Vector3d(2, 8, 0.5));
  EXPECT_EQ(o.weights, (std::vector<double>{1.0, 0.25}));
}

// Drone Tag: every drone's plan from that drone's true position; the target reading drawn at
// the reading, with its line from the drone that sensed it (the one nearest the target).
TEST(StepOverlay, DroneTagDrawsEveryDronesPlanAndTheSensingDrone) {
  Positions start;
  start.dims = 3;
  start.robots = {{0, 0, 1}, {10, 0, 1}, {0, 10, 1}, {10, 10, 1}};
  StepOverlay s("rop", 0.5, 0, start);
  StepRecord step;
  step.belief.of_target = true;
  step.belief.mean = {5, 5, 1};
  step.plan = PlanRecord{{4, moves("EWNS"
                                   "EWNS")},
                         {}};  // two joint steps of four drones
  const render::OverlayData& a = s.during(step);
  ASSERT_EQ(a.plans.size(), 4u);
  for (int d = 0; d < 4; ++d) {
    ASSERT_EQ(a.plans[d].size(), 3u) << "drone " << d;
    EXPECT_EQ(a.plans[d][0], start.robots[d]) << "drone " << d << " starts where it is";
  }
  EXPECT_EQ(a.plans[0][2], Eigen::Vector3d(1, 0, 1));   // E, E
  EXPECT_EQ(a.plans[1][2], Eigen::Vector3d(9, 0, 1));   // W, W
  EXPECT_EQ(a.plans[2][2], Eigen::Vector3d(0, 11, 1));  // N, N
  EXPECT_EQ(a.plans[3][2], Eigen::Vector3d(10, 9, 1));  // S, S

  step.truth.dims = 3;
  step.truth.robots = {{0.5, 0, 1}, {9.5, 0, 1}, {0, 10.5, 1}, {10, 9.5, 1}};
  step.truth.target = Eigen::Vector3d(9, 8, 1.5);  // nearest drone 3
  step.obs.reading = true;
  step.obs.n = 15;
  for (int i = 0; i < 12; ++i) step.obs.v[i] = step.truth.robots[i / 3][i % 3];
  step.obs.v[12] = 9.1;
  step.obs.v[13] = 7.9;
  step.obs.v[14] = 1.4;
  const render::OverlayData& b = s.after(step);
  ASSERT_EQ(b.readings.size(), 1u);
  EXPECT_EQ(b.readings[0].value, Eigen::Vector3d(9.1, 7.9, 1.4));
  ASSERT_TRUE(b.readings[0].sensor);
  EXPECT_EQ(*b.readings[0].sensor, step.truth.robots[3]);
  // The next step: one joint move done, each drone's rest from where it now is.
  StepRecord next;
  next.t = 1;
  next.belief.of_target = true;
  const render::OverlayData& c = s.during(next);
  ASSERT_EQ(c.plans.size(), 4u);
  EXPECT_EQ(c.plans[3].front(), Eigen::Vector3d(10, 9.5, 1));
}

}  // namespace
}  // namespace ropras3::sim::experiment
