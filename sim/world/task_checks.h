// Checks of a world's task against its own geometry, run when it is loaded: settings that each
// pass their own range check but together make a world no robot can run in (issue 18: a
// step_size of 1e308 ran 800 steps of failed plans; overlapping drones start in contact).
#pragma once

#include <string>

#include "planner/scene.h"

namespace ropras3::sim::world {

// Throws WorldError ("FILE: custom numeric 'step_size': problem") when a primitive move is
// longer than the world's bounds along every axis the robot moves in (no move can stay in the
// world), or so short that the move lattice over the bounds (the planner's distance field and
// the reachability check search it) would exceed kMaxLatticePoints.
void check_step_size(const std::string& path, const planner::Scene& scene);
inline constexpr double kMaxLatticePoints = 1e7;

// Drone worlds (robot.count > 1): throws WorldError naming the sites (or the bodies, at the
// default starts) when two drones' collision hulls would overlap or touch where they start
// (the starts of planner::scenarios::drone_starts).
void check_drone_starts(const std::string& path, const planner::Scene& scene);

}  // namespace ropras3::sim::world
