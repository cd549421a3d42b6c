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
  ASSERT_EQ(a.plan.size(), 4u);  // start + 3 moves, from the belief mean before any truth
  EXPECT_EQ(a.plan.back(), Eigen::Vector3d(4, 4, 0));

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
  EXPECT_EQ(c.plan.size(), 3u);
  EXPECT_EQ(c.plan.front(), Eigen::Vector3d(3, 3, 0));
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
  EXPECT_DOUBLE_EQ(o.target_spread, 5);
  EXPECT_EQ(o.particles.size(), 1u);
}

}  // namespace
}  // namespace ropras3::sim::experiment
