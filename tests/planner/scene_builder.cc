#include "tests/planner/scene_builder.h"

#include "planner/random.h"
#include "planner/scenarios/lightdark_rules.h"

namespace ropras3::planner::testing {

Region make_region(RegionKind kind, const Eigen::Vector3d& center, const Eigen::Vector3d& half,
                   RegionShape shape) {
  Region r;
  r.kind = kind;
  r.shape = shape;
  r.center = center;
  r.half = half;
  r.name = to_string(kind);
  return r;
}

Box make_box(const Eigen::Vector3d& center, const Eigen::Vector3d& half) {
  Box b;
  b.center = center;
  b.half = half;
  return b;
}

Scene lightdark(std::uint64_t seed) {
  Scene s;
  s.bounds.lo = {0, 0, 0};
  s.bounds.hi = {8, 8, 1};
  s.robot.dims = 2;
  s.robot.fixed_z = 0.5;
  s.robot.half = {0.1, 0.1, 0.1};
  s.params.scenario = "lightdark";
  s.params.step_size = 0.5;
  s.params.slip_prob = 0;
  s.params.obs_noise = 0.1;
  s.params.goal_reward = 100;
  s.params.max_steps = 60;
  Rng rng(seed);
  scenarios::rules::apply_lightdark_episode(
      s, scenarios::rules::draw_lightdark_episode(s.bounds, rng));
  return s;
}

pomdp::FreeSpace box_free_space(const Scene& scene, double margin) {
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

Scene small_maze() {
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

Scene small_3d() {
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

Scene drone_arena() {
  Scene s;
  // As in worlds/dronetag.xml, `bounds` is the box the drones' bodies stay in, so the drones'
  // centres (and the target, which shares their state space) stay in [0, 30]^2 x [0, 4].
  s.robot.half = {0.2, 0.2, 0.06};
  s.bounds.lo = -s.robot.half;
  s.bounds.hi = Eigen::Vector3d(30, 30, 4) + s.robot.half;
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
