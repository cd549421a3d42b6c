// sim::extract_scene: the planner's scene (planner::Scene) from a compiled MuJoCo world.
//
// Obstacles: every colliding geom (contype or conaffinity non-zero) not on an excluded body
// (the robots and the target). Boxes keep their rotation; spheres, capsules and cylinders are
// exact; a plane becomes a slab box filling its back half-space over the map; a mesh is read
// from its file with assimp and bounded by its tightest face-aligned oriented box. Regions are
// the sites named landmark*, danger*, goal*, spawn*, light*; task parameters come from <custom>.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "planner/scene.h"

namespace ropras3::sim::world {

struct ExtractOptions {
  std::string path;                  // the world file (for mesh files and messages)
  std::vector<int> excluded_bodies;  // robot and target bodies: their geoms are not obstacles
  std::vector<int> robot_geoms;      // geoms giving the robot's collision shape (one robot's)
  int robot_count = 1;
  int robot_dims = 2;
  double robot_fixed_z = 0.5;
};

// Throws WorldError (world_error.h) naming the file, the element and what is wrong.
// `region_sites`, if given, receives the site id of each region of the result, in order.
planner::Scene extract_scene(const mjModel* m, const ExtractOptions& options,
                             std::vector<int>* region_sites = nullptr);

// The task parameters of the world's <custom> block, with SCENARIOS.md's defaults and range
// checks (slip_prob in [0, 1], discount in (0, 1], step_size > 0, …).
planner::TaskParams extract_params(const mjModel* m, const std::string& path);

}  // namespace ropras3::sim::world
