// The one place tests build scenes in code (the planner's tests need no MuJoCo; the
// simulator's tests and the benchmarks load the committed worlds): the pieces (a region, a
// box), small versions of the scenarios with a box-obstacle FreeSpace for the POMDP and solver
// tests, the motion core's seeded planning problems and the checker tests' mixed scenes. Scenes
// that stand for a committed world take its task values and say which.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "planner/pomdp/model.h"
#include "planner/random.h"
#include "planner/scene.h"

namespace ropras3::planner::testing {

// A state whose first position is (x, y, z) and everything else default: the tests' one way to
// write a particle or a true state by hand.
inline pomdp::State at(double x, double y, double z = 0) {
  pomdp::State s;
  s.x[0] = x;
  s.x[1] = y;
  s.x[2] = z;
  return s;
}

// ---- Pieces ----------------------------------------------------------------------------------

// A region named after its kind ("landmark", "danger", …); rename it when names matter.
Region make_region(RegionKind kind, const Eigen::Vector3d& center, const Eigen::Vector3d& half,
                   RegionShape shape = RegionShape::Box);
// An axis-aligned box obstacle.
Box make_box(const Eigen::Vector3d& center, const Eigen::Vector3d& half);

// Valid: inside the bounds and outside every box grown by margin; a step checks its two ends
// and its midpoint (boxes in these scenes are at least a step thick).
pomdp::FreeSpace box_free_space(const Scene& scene, double margin = 0.2);

// ---- Small scenarios (POMDP and solver tests) ------------------------------------------------

// 20 x 20 maze, unit steps: a wall at x = 10 for y < 14 (a gap above), landmark near the gap,
// danger below the gap on the goal side, goal at the top right, two spawns on the left.
Scene small_maze();
// 12 x 12 x 4 box with two pillars, a landmark and a goal; 3-D unit moves.
Scene small_3d();
// Light-Dark in [0, 8]^2 (worlds/lightdark.xml's values: step 0.5, no slip, reading sigma 0.1,
// goal +100, 60 steps, a 0.1 m robot) with one episode's light, goal and start drawn from seed.
Scene lightdark(std::uint64_t seed = 7);
// Drone Tag arena 30 x 30 x 4, four drones, no pillars (worlds/dronetag.xml's step, noise and
// capture reward; a 200-step horizon).
Scene drone_arena();

// ---- Motion problems (motion core tests) -----------------------------------------------------

struct Problem {
  Scene scene;
  std::vector<double> start, goal;  // configurations of the scene's planner dimension
};

// A perfect maze of 10 x 10 cells of 5 m (walls 0.4 m thick, 1 m high) over [0, 50]^2; box
// robot of half-extents 0.25 at z = 0.5; from the cell at (2.5, 2.5) to the one at (47.5, 47.5).
Problem maze_problem(std::uint64_t seed);
// Walls in maze_problem's goal cell (the cell around (47.5, 47.5)): no path reaches it.
void wall_in_goal_cell(Scene& scene);
// [0, 50]^2 x [0, 6] with `boxes` random axis-aligned boxes (half-extents 0.3 to 1.5 m);
// a 3-D box robot of half-extents 0.25 from the centre (25, 25, 3) to a valid goal at least
// 20 m away. Solvable in practice, but not by construction.
Problem random3d_problem(int boxes, std::uint64_t seed);
// [0, 30]^2 x [0, 4] with 16 full-height pillars (cylinders of radius 0.5 to 1 m); four sphere
// drones of radius 0.2 starting around the centre, each to its own random valid goal.
Problem drones_problem(std::uint64_t seed);

// ---- Checker scenes (collision-check tests) --------------------------------------------------

// A 20 x 20 x 6 world with `n` obstacles of every kind (axis-aligned and rotated boxes,
// spheres, capsules, aligned and tilted cylinders) for the given robot.
Scene mixed_scene(Rng& rng, RobotShape shape, int dims, int count, int n = 40);

}  // namespace ropras3::planner::testing
