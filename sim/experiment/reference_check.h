// How often the reference policy (RRT-Connect on the danger keep-out scene) fails in a world,
// with the world's rrt_* settings and with the defaults side by side: what `ropras3 world
// reference` prints, so a user sees what tuning them buys before running episodes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "planner/motion/rrt_settings.h"
#include "sim/world/world.h"

namespace ropras3::sim::experiment {

struct ReferenceRun {
  std::string label;                      // "world" or "defaults"
  planner::motion::RrtSettings settings;  // as the planner resolved them
  long calls = 0, failures = 0;
  double seconds = 0;  // CPU time in the planner, all calls
};

struct ReferenceCheck {
  std::size_t starts = 0, targets = 0;
  std::vector<ReferenceRun> runs;
};

// `starts` random starts on the move lattice through the first spawn (valid in the keep-out
// scene) to every goal, landmark and light centre, seeded by `seed`. Throws
// std::invalid_argument naming the file for a multi-robot world.
ReferenceCheck check_reference_policy(const world::World& world, int starts, std::uint64_t seed);

}  // namespace ropras3::sim::experiment
