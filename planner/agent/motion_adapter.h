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
// solved is false when RRT-Connect failed, or fashioned no move while short of the goal; a
// start already at the goal is solved with no moves. The PlanFn's deadline (the planning call's
// budget) stops RRT-Connect (MotionPlanner::Workspace::budget): stopped, not solved.
solvers::PlanFn rrt_plan_fn(std::shared_ptr<const motion::MotionPlanner> planner);

// A PlanFn that also plans from starts inside the keep-out band: the reference planner plans
// on keepout_scene, where a particle beside a danger zone is in collision, so RRT-Connect
// would refuse it and the reference policy fall back to a random move just where a careful
// one matters most. Such a start first takes the shortest lattice walk (at most 6 moves, each
// valid in `model_space` and never entering a danger zone) to a point the reference planner
// accepts, then plans from there; the walk's moves come first in the macro action.
solvers::PlanFn band_escape_plan_fn(std::shared_ptr<const motion::MotionPlanner> reference,
                                    std::shared_ptr<const motion::MotionPlanner> model_space,
                                    const Scene& scene);

// Both of the above for a scene, the SBMP planning on keepout_scene(scene) and escaping its
// band (band_escape_plan_fn).
struct MotionWiring {
  std::shared_ptr<const motion::MotionPlanner> model_space;
  std::shared_ptr<const motion::MotionPlanner> reference;
  pomdp::FreeSpace free;
  solvers::PlanFn sbmp;
};
MotionWiring wire_motion(const Scene& scene, const motion::RrtSettings& settings = {});

}  // namespace ropras3::planner::agent
