// Scenes for bench_planner, built in code at the scenarios' sizes (../shared/SCENARIOS.md) so
// the planner benchmark needs no world files: Light-Dark in [0, 8]^2, a Maze2D-like 50 x 50
// maze (three staggered walls, two spawns, landmarks at the gaps, danger zones beside the
// corridors, over 100 moves to the goal), a Random3D #1-like 50 x 50 x 6 box (100 random boxes,
// 15 danger spheres, goal at least 40 moves from the centre spawn) and the 30 x 30 x 4 Drone Tag
// arena.
#pragma once

#include <cmath>

#include "planner/agent/free_space.h"
#include "planner/heuristics/distance_field.h"
#include "planner/pomdp/rules.h"
#include "planner/random.h"
#include "planner/scene.h"
#include "planner/scene_builder.h"

namespace ropras3::bench {

using namespace ropras3::planner;

inline Scene maze2d_scene() {
  Scene s;
  s.bounds.hi = {50, 50, 1};
  s.robot.dims = 2;
  s.robot.fixed_z = 0.5;
  s.params.scenario = "navigation";
  s.params.step_size = 1.0;
  s.params.slip_prob = 0.2;
  s.params.obs_noise = 0.1;
  s.params.goal_reward = 800;
  s.params.danger_reward = -800;
  s.params.max_steps = 800;
  // Walls: x = 12 open at the top, x = 25 open at the bottom, x = 38 open at the top.
  s.boxes.push_back(make_box({12, 19.5, 0.5}, {0.5, 19.5, 0.5}));
  s.boxes.push_back(make_box({25, 30.5, 0.5}, {0.5, 19.5, 0.5}));
  s.boxes.push_back(make_box({38, 19.5, 0.5}, {0.5, 19.5, 0.5}));
  for (Eigen::Vector3d c : {Eigen::Vector3d(6, 44, 0.5), Eigen::Vector3d(19, 6, 0.5),
                            Eigen::Vector3d(31, 44, 0.5), Eigen::Vector3d(44, 25, 0.5)})
    s.regions.push_back(make_region(RegionKind::Landmark, c, {2.1, 2.1, 0.5}));
  for (Eigen::Vector3d c :
       {Eigen::Vector3d(18, 25, 0.5), Eigen::Vector3d(31, 22, 0.5), Eigen::Vector3d(44, 12, 0.5)})
    s.regions.push_back(make_region(RegionKind::Danger, c, {2.1, 3.1, 0.5}));
  s.regions.push_back(make_region(RegionKind::Goal, {46, 46, 0.5}, {2.1, 2.1, 0.5}));
  Region a = make_region(RegionKind::Spawn, {5, 5, 0.5}, {0.6, 0.6, 0.5});
  Region b = make_region(RegionKind::Spawn, {5, 30, 0.5}, {0.6, 0.6, 0.5});
  a.name = "spawn0";
  b.name = "spawn1";
  s.regions.push_back(a);
  s.regions.push_back(b);
  return s;
}

// Random3D-like: redrawn until the goal is reachable and at least 40 moves from the spawn.
inline Scene random3d_scene(std::uint64_t seed, int obstacles = 100, int dangers = 15) {
  Rng rng(seed);
  for (;;) {
    Scene s;
    s.bounds.hi = {50, 50, 6};
    s.robot.dims = 3;
    s.params.scenario = "navigation";
    s.params.step_size = 1.0;
    s.params.slip_prob = 0.2;
    s.params.obs_noise = 0.1;
    s.params.goal_reward = 800;
    s.params.danger_reward = -800;
    s.params.max_steps = 800;
    const Eigen::Vector3d spawn(25, 25, 3);
    auto far_from = [](const Eigen::Vector3d& p, const Eigen::Vector3d& q, double d) {
      return (p - q).head<2>().norm() > d;
    };
    const Eigen::Vector3d goal(rng.bernoulli(0.5) ? 4 : 46, rng.bernoulli(0.5) ? 4 : 46, 3);
    while (int(s.boxes.size()) < obstacles) {
      const Eigen::Vector3d c(rng.uniform(0, 50), rng.uniform(0, 50), rng.uniform(0, 6));
      const Eigen::Vector3d h(rng.uniform(0.5, 2), rng.uniform(0.5, 2), rng.uniform(0.5, 3));
      if (far_from(c, spawn, 4) && far_from(c, goal, 4)) s.boxes.push_back(make_box(c, h));
    }
    for (int i = 0; i < dangers;) {
      const Eigen::Vector3d c(rng.uniform(0, 50), rng.uniform(0, 50), rng.uniform(1, 5));
      if (!far_from(c, spawn, 5) || !far_from(c, goal, 5)) continue;
      s.regions.push_back(make_region(RegionKind::Danger, c, {1.5, 0, 0}, RegionShape::Sphere));
      ++i;
    }
    for (int i = 0; i < 10; ++i) {
      const Eigen::Vector3d c(rng.uniform(0, 50), rng.uniform(0, 50), rng.uniform(1, 5));
      s.regions.push_back(make_region(RegionKind::Landmark, c, {2, 2, 1}));
    }
    s.regions.push_back(make_region(RegionKind::Goal, goal, {1.6, 1.6, 1.6}));
    s.regions.push_back(make_region(RegionKind::Spawn, spawn, {0.1, 0.1, 0.1}));
    const pomdp::FreeSpace free = agent::simd_free_space(s);
    if (!free.valid(spawn)) continue;
    const heuristics::DistanceField field(s, spawn, free.step_valid);
    const double d = field.moves_to_goal(spawn);
    if (std::isfinite(d) && d >= 40) return s;
  }
}

inline Scene drone_scene() {
  Scene s;
  s.bounds.hi = {30, 30, 4};
  s.robot.dims = 3;
  s.robot.count = 4;
  s.robot.shape = RobotShape::Sphere;
  s.robot.radius = 0.2;
  s.params.scenario = "dronetag";
  s.params.step_size = 0.5;
  s.params.slip_prob = 0;
  s.params.obs_noise = 0.5;
  s.params.goal_reward = 500;
  s.params.max_steps = 400;
  return s;
}

}  // namespace ropras3::bench
