// The motion core's MotionPlanner as the POMDP side needs it: a FreeSpace for the generative
// models (valid, step_valid: a move that fails leaves the robot in place; the one way a
// FreeSpace is made from the motion core) and a solvers::PlanFn for the reference policy
// (RRT-Connect paths fashioned into cardinal moves). Both hold a shared_ptr, so they stay valid
// wherever they are copied; the planner is thread-safe (motion_planner.h).
//
// Typical wiring for one scene:
//   auto model_space = MotionPlanner::create_single(scene);                 // the true scene
//   auto reference = MotionPlanner::create_single(keepout_scene(scene));    // avoids dangers
//   PlannerKit kit(scene, motion_free_space(model_space), rrt_plan_fn(reference));
#pragma once

#include <memory>

#include "planner/motion/motion_planner.h"
#include "planner/pomdp/model.h"
#include "planner/solvers/solver.h"

namespace ropras3::planner::agent {

// The planner must be a single-robot one (create_single, or create for one robot).
pomdp::FreeSpace motion_free_space(std::shared_ptr<const motion::MotionPlanner> planner);
// solved is false when RRT-Connect failed or fashioned no move.
solvers::PlanFn rrt_plan_fn(std::shared_ptr<const motion::MotionPlanner> planner);

// Both of the above for a scene, the SBMP planning on keepout_scene(scene).
struct MotionWiring {
  std::shared_ptr<const motion::MotionPlanner> model_space;
  std::shared_ptr<const motion::MotionPlanner> reference;
  pomdp::FreeSpace free;
  solvers::PlanFn sbmp;
};
MotionWiring wire_motion(const Scene& scene, const motion::RrtSettings& settings = {});

}  // namespace ropras3::planner::agent
