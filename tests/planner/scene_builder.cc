#include "tests/planner/scene_builder.h"

#include "planner/pomdp/rules.h"
#include "planner/random.h"

namespace ropras3::planner {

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

Scene lightdark_scene(std::uint64_t seed) {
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
  pomdp::rules::apply_lightdark_episode(s, pomdp::rules::draw_lightdark_episode(s.bounds, rng));
  return s;
}

}  // namespace ropras3::planner
