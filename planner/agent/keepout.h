// Danger zones as keep-out space for the reference policy. The generative model lets a robot
// enter a danger zone (and pays danger_reward); the SBMP, the distance field and the sampling
// heuristic should not send it there. keepout_scene adds every danger region to the scene's
// obstacles (2-D worlds: extruded over the whole height, spheres becoming upright cylinders),
// so any motion planner built on it avoids them; keepout_free_space does the same for a
// FreeSpace. Both grow each zone by `margin` (default: one step), because a path grazing a
// danger zone under slip noise enters it with probability slip_prob / 2 per step beside it.
#pragma once

#include "planner/pomdp/model.h"
#include "planner/scene.h"

namespace ropras3::planner::agent {

// margin < 0: scene.params.step_size.
Scene keepout_scene(const Scene& scene, double margin = -1);
pomdp::FreeSpace keepout_free_space(const Scene& scene, pomdp::FreeSpace free, double margin = -1);

}  // namespace ropras3::planner::agent
