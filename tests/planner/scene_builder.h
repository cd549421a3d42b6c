// Scenes built in code rather than read from a world file: the pieces (a region, a box) and
// the Light-Dark scene at the paper's values, for tests, benchmarks and users who script
// scenes. sim::extract_scene builds the same structures from MJCF.
#pragma once

#include <cstdint>

#include "planner/scene.h"

namespace ropras3::planner {

// A region named after its kind ("landmark", "danger", …); rename it when names matter.
Region make_region(RegionKind kind, const Eigen::Vector3d& center, const Eigen::Vector3d& half,
                   RegionShape shape = RegionShape::Box);
// An axis-aligned box obstacle.
Box make_box(const Eigen::Vector3d& center, const Eigen::Vector3d& half);
// Light-Dark in [0, 8]^2 (worlds/lightdark.xml's values: step 0.5, no slip, reading sigma 0.1,
// goal +100, 60 steps, a 0.1 m robot) with one episode's light, goal and start drawn from seed.
Scene lightdark_scene(std::uint64_t seed);

}  // namespace ropras3::planner
