// The POMDP models' FreeSpace from the motion core's SIMD checker: validity of one robot of
// the scene's shape, and a primitive move checked as a straight motion at a resolution of a
// quarter of the robot's smallest width (at most half a step). The checker is immutable and
// shared: the returned FreeSpace may be copied into models used by many threads.
#pragma once

#include <memory>

#include "planner/motion/simd_checker.h"
#include "planner/pomdp/model.h"
#include "planner/scene.h"

namespace ropras3::planner::agent {

// The motion-check resolution used for primitive moves in `scene`.
double step_check_resolution(const Scene& scene);
pomdp::FreeSpace simd_free_space(std::shared_ptr<const motion::SimdChecker> checker,
                                 double resolution);
// Builds the checker for the scene and wraps it.
pomdp::FreeSpace simd_free_space(const Scene& scene);

}  // namespace ropras3::planner::agent
