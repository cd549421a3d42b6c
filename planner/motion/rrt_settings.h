// RrtSettings: the knobs of the RRT-Connect reference planner, with defaults per scene.
#pragma once

#include "planner/scene.h"

namespace ropras3::planner::motion {

struct RrtSettings {
  double range =
      0;  // longest tree edge; 0: 0.2 x the configuration box's diagonal (OMPL's default)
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
  int max_nodes = 0;  // node capacity per tree; 0: 4 x max_iterations + 64, at most 100000
};

// The settings with every 0 / negative "default" field filled in for this scene (the robot of
// the scene; dims is the configuration dimension). Throws std::invalid_argument naming the
// field when a value is unusable (negative range, goal_bias outside [0, 1], ...).
RrtSettings resolve_settings(const RrtSettings& s, const Scene& scene, int dims);

}  // namespace ropras3::planner::motion
