// StepOverlay turns the episode's step records into overlays: particles from the belief
// sample, the rest of the macro action as a polyline, the last reading, the status line.
#include <gtest/gtest.h>

#include "sim/experiment/step_overlay.h"

namespace ropras3::sim::experiment {
namespace {

using nlohmann::json;

TEST(StepOverlay, FollowsTheStepRecords) {
  StepOverlay s("rop", 1.0, 0.5, false);
  json step0 = {{"t", 0},
                {"plan", {{"macro", "EEN"}, {"robots", 1}}},
                {"belief", {{"mean", {2, 3, 0}}, {"particles", {{2, 3}, {2.5, 3}}}}}};
  const render::OverlayData& a = s.during(step0);
  ASSERT_EQ(a.particles.size(), 2u);
  EXPECT_DOUBLE_EQ(a.particles[1].x(), 2.5);
  EXPECT_DOUBLE_EQ(a.particles[1].z(), 0.5);  // 2-D worlds draw at the plane's height
  ASSERT_EQ(a.plan.size(), 4u);  // start + 3 moves, from the belief mean before any truth
  EXPECT_EQ(a.plan.back(), Eigen::Vector3d(4, 4, 0));

  step0["true"] = {{"robots", {{3, 3}}}};
  step0["reward"] = -0.1;
  step0["obs"] = {{"reading", true}, {"v", {3.05, 2.95}}};
  const render::OverlayData& b = s.after(step0);
  EXPECT_EQ(b.step, 1);
  EXPECT_NEAR(b.reward, -0.1, 1e-12);
  ASSERT_EQ(b.readings.size(), 1u);
  EXPECT_DOUBLE_EQ(b.readings[0].value.x(), 3.05);
  ASSERT_TRUE(b.readings[0].sensor);
  EXPECT_EQ(*b.readings[0].sensor, Eigen::Vector3d(3, 3, 0.5));

  // The next step of the same macro action: one move done, three points left.
  const render::OverlayData& c =
      s.during(json{{"t", 1}, {"belief", {{"particles", json::array()}}}});
  EXPECT_EQ(c.plan.size(), 3u);
  EXPECT_EQ(s.finished("goal").outcome, "goal");
  EXPECT_EQ(status_line(s.current()), "step 1   reward -0.1   rop   goal");
}

TEST(StepOverlay, DroneTagShowsTheTargetBelief) {
  StepOverlay s("rop", 0.5, 0, true);
  const render::OverlayData& o =
      s.during(json{{"t", 0}, {"belief", {{"mean", {10, 12, 2}}, {"spread", {3, 4, 1}}}}});
  ASSERT_TRUE(o.target_belief);
  EXPECT_EQ(*o.target_belief, Eigen::Vector3d(10, 12, 2));
  EXPECT_DOUBLE_EQ(o.target_spread, 5);
}

}  // namespace
}  // namespace ropras3::sim::experiment
