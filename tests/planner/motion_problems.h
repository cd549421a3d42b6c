// Seeded synthetic scenes of the benchmark problems, built in code so the motion
// tests and benchmark need no world files: a 50 x 50 maze of axis-aligned walls, 50 x 50 x 6
// with random boxes, and four drones in a 30 x 30 x 4 arena with pillars. Each comes with a
// start and goal that are valid (and, for the maze, far apart through the corridors).
#pragma once

#include <cstdint>
#include <vector>

#include "planner/scene.h"

namespace ropras3::planner::motion {

struct Problem {
  Scene scene;
  std::vector<double> start, goal;  // configurations of the scene's planner dimension
};

// A perfect maze of 10 x 10 cells of 5 m (walls 0.4 m thick, 1 m high) over [0, 50]^2; box
// robot of half-extents 0.25 at z = 0.5; from the cell at (2.5, 2.5) to the one at (47.5, 47.5).
Problem maze_problem(std::uint64_t seed);
// [0, 50]^2 x [0, 6] with `boxes` random axis-aligned boxes (half-extents 0.3 to 1.5 m);
// a 3-D box robot of half-extents 0.25 from the centre (25, 25, 3) to a valid goal at least
// 20 m away. Solvable in practice, but not by construction.
Problem random3d_problem(int boxes, std::uint64_t seed);
// [0, 30]^2 x [0, 4] with 16 full-height pillars (cylinders of radius 0.5 to 1 m); four sphere
// drones of radius 0.2 starting around the centre, each to its own random valid goal.
Problem drones_problem(std::uint64_t seed);

}  // namespace ropras3::planner::motion
