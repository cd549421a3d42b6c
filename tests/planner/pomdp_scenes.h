// Hand-made scenes for the POMDP and solver tests: small versions of the four scenarios with
// a box-obstacle FreeSpace (the robot a point inflated by `margin`), so the tests need neither
// MuJoCo nor the motion core.
#pragma once

#include <Eigen/Core>

#include "planner/pomdp/model.h"
#include "planner/pomdp/rules.h"
#include "planner/scene.h"
#include "planner/scene_builder.h"

namespace ropras3::planner::testing {

// Valid: inside the bounds and outside every box grown by margin; a step checks its two ends
// and its midpoint (boxes in these scenes are at least a step thick).
inline pomdp::FreeSpace box_free_space(const Scene& scene, double margin = 0.2) {
  pomdp::FreeSpace f;
  const bool planar = scene.robot.dims == 2;
  f.valid = [scene, margin, planar](const Eigen::Vector3d& p) {
    for (int a = 0; a < (planar ? 2 : 3); ++a)
      if (p[a] < scene.bounds.lo[a] || p[a] > scene.bounds.hi[a]) return false;
    for (const Box& b : scene.boxes) {
      Eigen::Vector3d d = (p - b.center).cwiseAbs() - b.half;
      if (planar) d.z() = -1;
      if ((d.array() < margin).all()) return false;
    }
    return true;
  };
  auto valid = f.valid;
  f.step_valid = [valid](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return valid(a) && valid(b) && valid(0.5 * (a + b));
  };
  return f;
}

// 20 x 20 maze, unit steps: a wall at x = 10 for y < 14 (a gap above), landmark near the gap,
// danger below the gap on the goal side, goal at the top right, two spawns on the left.
inline Scene small_maze() {
  Scene s;
  s.bounds.lo = {0, 0, 0};
  s.bounds.hi = {20, 20, 1};
  s.robot.dims = 2;
  s.robot.fixed_z = 0.5;
  s.params.scenario = "navigation";
  s.params.step_size = 1.0;
  s.params.max_steps = 200;
  // A fifth of a real maze's size, so a fifth of navigation's default radius (ten steps).
  s.params.extra["localisation_radius"] = 2;
  s.boxes.push_back(make_box({10, 6.5, 0.5}, {0.5, 7, 0.5}));
  s.regions.push_back(make_region(RegionKind::Landmark, {8, 15, 0.5}, {1.6, 1.6, 0.5}));
  s.regions.push_back(make_region(RegionKind::Danger, {13, 8, 0.5}, {1.6, 2.6, 0.5}));
  s.regions.push_back(make_region(RegionKind::Goal, {18, 18, 0.5}, {1.1, 1.1, 0.5}));
  Region sp1 = make_region(RegionKind::Spawn, {3, 3, 0.5}, {0.6, 0.6, 0.5});
  sp1.name = "spawn0";
  Region sp2 = make_region(RegionKind::Spawn, {3, 12, 0.5}, {0.6, 0.6, 0.5});
  sp2.name = "spawn1";
  s.regions.push_back(sp1);
  s.regions.push_back(sp2);
  return s;
}

// 12 x 12 x 4 box with two pillars, a landmark and a goal; 3-D unit moves.
inline Scene small_3d() {
  Scene s;
  s.bounds.lo = {0, 0, 0};
  s.bounds.hi = {12, 12, 4};
  s.robot.dims = 3;
  s.params.scenario = "navigation";
  s.params.step_size = 1.0;
  s.params.max_steps = 200;
  s.boxes.push_back(make_box({6, 4, 2}, {0.5, 3, 2}));
  s.boxes.push_back(make_box({4, 9, 2}, {2, 0.5, 2}));
  s.regions.push_back(make_region(RegionKind::Landmark, {3, 3, 1}, {1.1, 1.1, 1.1}));
  s.regions.push_back(make_region(RegionKind::Danger, {9, 9, 2}, {1.1, 1.1, 2.1}));
  s.regions.push_back(make_region(RegionKind::Goal, {11, 2, 2}, {1.1, 1.1, 1.1}));
  s.regions.push_back(make_region(RegionKind::Spawn, {2, 6, 2}, {0.1, 0.1, 0.1}));
  return s;
}

// Light-Dark in [0, 8]^2 with an episode drawn from `seed`.
inline Scene lightdark(std::uint64_t seed = 7) {
  return lightdark_scene(seed);
}

// Drone Tag arena 30 x 30 x 4, four drones, no pillars.
inline Scene drone_arena() {
  Scene s;
  s.bounds.lo = {0, 0, 0};
  s.bounds.hi = {30, 30, 4};
  s.robot.dims = 3;
  s.robot.count = 4;
  s.params.scenario = "dronetag";
  s.params.step_size = 0.5;
  s.params.slip_prob = 0;
  s.params.obs_noise = 0.5;
  s.params.goal_reward = 500;
  s.params.max_steps = 200;
  return s;
}

}  // namespace ropras3::planner::testing
