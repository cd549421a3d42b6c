// A world whose goal cannot be reached is refused when it is loaded, not discovered by an
// episode that plans in vain until its horizon (issue 18: a walled-in goal ran one Maze2D
// episode for over 400 s).
#pragma once

#include <string>

#include "planner/scene.h"

namespace ropras3::sim::world {

// Throws WorldError ("FILE: site 'NAME': problem") unless every spawn's centre is free and
// reaches some goal over the primitive moves of the robot, on the true obstacles (danger zones
// are a risk, not a wall, so they are ignored). The search is the planner's own distance field
// (heuristics::DistanceField, the move lattice through the first spawn, as the leaf value and
// the Random3D generator use it). Worlds without goal regions (Drone Tag) pass.
void check_goals_reachable(const std::string& path, const planner::Scene& scene);

}  // namespace ropras3::sim::world
