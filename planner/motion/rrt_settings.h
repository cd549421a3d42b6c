// RrtSettings: the knobs of the RRT-Connect reference planner, with defaults per scene.
#pragma once

#include "planner/scene.h"

namespace ropras3::planner::motion {

// Derived defaults (measured with `ropras3 world reference` on every committed world; see
// bench/README.md): the range is kRangeScale free-space scales, the reference policy stops
// RRT-Connect after kReferenceIterations iterations (about a millisecond) and takes the move
// lattice's path instead.
inline constexpr double kRangeScale = 1.5;
inline constexpr int kReferenceIterations = 4000;
inline constexpr int kScaleRays = 256;

struct RrtSettings {
  double range = 0;  // longest tree edge; 0: kRangeScale x free_space_scale (x sqrt(team size))
  double resolution = 0;   // spacing of collision checks along motions; 0: a quarter of the
                           // robot's smallest width (and at most step_size / 2)
  double margin = 0;       // the planner's own edges are checked with the robot grown by this much;
                           // resolution / 2 makes every edge collision-free continuously (0: exact)
  int max_iterations = 0;  // 0: 20000
  double max_seconds = 0.25;   // wall-clock cap, read every 32 iterations; <= 0: none
  double goal_bias = 0.05;     // probability a sample is the other tree's root
  int shortcut_attempts = -1;  // random shortcuts tried on a found path; < 0: 32
  // A blocked extension still adds the last free point of its motion (when at least
  // range / 8 out). Measured slower on the maze (more iterations), so off by default: only whole
  // steps are added, as in OMPL's RRTConnect.
  bool extend_to_collision = false;
  // Each iteration grows the smaller tree towards the sample (VAMP's RRT-Connect, the paper's
  // reference planner, has it on) instead of the two trees in turn (Kuffner and LaValle's, and
  // OMPL's; false). Its queries measured 0.6x the time on the Figure 1(b) maze and 0.8-0.9x on
  // Random3D (1.1x on the corridor maze); in the closed loop, at the paper's 1 s a plan on
  // Random3D #1-#4 and the Figure 1(b) maze and at fixed simulation budgets, no difference shown
  // (bench/README.md).
  bool balance = true;
  int max_nodes = 0;  // node capacity per tree; 0: 4 x max_iterations + 64, at most 100000
  // One robot (2-D or 3-D): a query whose start and goal lie in different components of the
  // move lattice fails at once (Unreachable), and one RRT-Connect gives up on (a cap) takes
  // the lattice's fewest-moves path (move_lattice.h). Off: RRT-Connect alone.
  bool lattice_fallback = true;
};

// The settings with every 0 / negative "default" field filled in for this scene (the robot of
// the scene; dims is the configuration dimension). Throws std::invalid_argument naming the
// field when a value is unusable (negative range, goal_bias outside [0, 1], ...).
RrtSettings resolve_settings(const RrtSettings& s, const Scene& scene, int dims);

// The scene's free-space scale: the mean length of the free part of straight lines from
// kScaleRays random free robot centres in random directions (2-D robots in their plane), up to
// the configuration box's diagonal, checked at `resolution`. Seeded with a fixed seed, so a
// scene always has the same scale. About 3.3 m in Maze2D, 3.6 m in Random3D #4.
double free_space_scale(const Scene& scene, double resolution);

// The reference policy's settings for a scene: no clock cap (an iteration cap instead, so a
// seed replans alike on a busy machine), kReferenceIterations iterations, the derived range,
// balanced trees, the lattice fallback; a world's optional <custom> entries rrt_max_iterations,
// rrt_range (m), rrt_extend (1: a blocked extension keeps its free part) and rrt_balance (0: the
// two trees in turn) override them. Throws std::invalid_argument naming an entry out of range.
RrtSettings reference_settings(const Scene& scene);

}  // namespace ropras3::planner::motion
