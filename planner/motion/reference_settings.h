// The reference policy's RRT-Connect settings for a scene: the one policy episodes, benchmarks
// and `ropras3 world reference` plan with.
#pragma once

#include "planner/motion/rrt_settings.h"
#include "planner/scene.h"

namespace ropras3::planner::motion {

// No clock cap (an iteration cap instead, so a seed replans alike on a busy machine), tuned
// by the scene's optional <custom> entries rrt_max_iterations, rrt_range and rrt_extend.
// Throws std::invalid_argument naming the entry when one is out of range.
RrtSettings reference_rrt_settings(const Scene& scene);

}  // namespace ropras3::planner::motion
