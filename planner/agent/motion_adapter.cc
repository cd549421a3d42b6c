#include "planner/agent/motion_adapter.h"

#include <stdexcept>

#include "planner/agent/keepout.h"

namespace ropras3::planner::agent {

pomdp::FreeSpace motion_free_space(std::shared_ptr<const motion::MotionPlanner> planner) {
  if (!planner || planner->robots() != 1)
    throw std::invalid_argument("motion_free_space: needs a single-robot MotionPlanner");
  pomdp::FreeSpace f;
  f.valid = [planner](const Eigen::Vector3d& q) { return planner->valid(q); };
  f.step_valid = [planner](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return planner->step_valid(a, b);
  };
  return f;
}

solvers::PlanFn rrt_plan_fn(std::shared_ptr<const motion::MotionPlanner> planner) {
  if (!planner || planner->robots() != 1)
    throw std::invalid_argument("rrt_plan_fn: needs a single-robot MotionPlanner");
  return [planner](const Eigen::Vector3d& start, const Eigen::Vector3d& goal, Rng& rng,
                   int max_steps) {
    motion::PlanResult r = planner->plan_point(start, goal, rng, max_steps);
    solvers::SbmpResult out;
    out.solved = r.solved && r.macro.steps() > 0;
    out.action = std::move(r.macro);
    out.action.robots = 1;
    return out;
  };
}

MotionWiring wire_motion(const Scene& scene, const motion::RrtSettings& settings) {
  MotionWiring w;
  w.model_space = motion::MotionPlanner::create_single(scene, settings);
  w.reference = motion::MotionPlanner::create_single(keepout_scene(scene), settings);
  w.free = motion_free_space(w.model_space);
  w.sbmp = rrt_plan_fn(w.reference);
  return w;
}

}  // namespace ropras3::planner::agent
