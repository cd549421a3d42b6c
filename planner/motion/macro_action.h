// Fashioning macro actions from planned paths: the path becomes a sequence of the scenario's
// primitive moves (cardinal steps of step_size) that follows it as a staircase, every step
// checked collision-free in the discrete model (SimdChecker::motion_valid at the model's
// resolution, as the generative model's step_valid), capped at max_steps.
#pragma once

#include <span>

#include "planner/motion/simd_checker.h"
#include "planner/moves.h"

namespace ropras3::planner::motion {

struct MacroOptions {
  double step_size = 1;     // length of one primitive move
  int max_steps = 10;       // cap on primitive steps (joint steps for teams)
  double resolution = 0.1;  // collision-check spacing of one step
  // One robot, in scenes of few obstacles: the walk's steps checked together (unchecked in a
  // box clear of obstacles, else the chain of first choices at once), with the same moves as
  // checking step by step, which false asks for (to compare).
  bool batched = true;
};

struct Fashioned {
  MacroAction action;
  bool reached = false;  // the walk ended within step_size / 2 (per axis) of the path's end
};

// One robot: `path` holds waypoints of `dims` (2 or 3) coordinates, the first the robot's
// start. A 2-D robot moves at z = robot.fixed_z. The walk stops early when no move towards the
// next waypoint is free (the macro action is then shorter; it may be empty).
Fashioned fashion_macro(const SimdChecker& checker, std::span<const double> path, int dims,
                        const MacroOptions& options);

// A team: waypoints of 3 * robot.count coordinates. Each joint step moves every robot (the
// vocabulary has no "stay": a robot at its path's end steps back and forth); every robot's step
// is valid on its own and the joint step keeps the robots apart (team_motion_valid).
Fashioned fashion_team_macro(const SimdChecker& checker, std::span<const double> path,
                             const MacroOptions& options);

}  // namespace ropras3::planner::motion
