// How often the reference policy (RRT-Connect on the danger keep-out scene) fails in a world,
// with the world's rrt_* settings and with the defaults side by side: what `ropras3 world
// reference` prints, so a user sees what tuning them buys before running episodes. The queries
// are the planner's: from lattice points to targets drawn as its sampling heuristic draws them
// (a free point of each goal, and of each landmark and light region the heuristic aims at: those
// with a free point in the keep-out scene; free points of the map for worlds without such
// regions, Drone Tag's, whose drones are planned one at a time).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "planner/motion/rrt_settings.h"
#include "sim/world/world.h"

namespace ropras3::sim::experiment {

struct ReferenceRun {
  std::string label;                      // "world" or "defaults"
  planner::motion::RrtSettings settings;  // as the planner resolved them
  long calls = 0, failures = 0;
  std::map<std::string, long> failure_reasons;    // motion::to_string(status) -> failed calls
  double seconds = 0;                             // CPU time in the planner, all calls
  double failed_seconds = 0;                      // ... in the failed calls
  long lattice = 0;                               // solved calls the lattice path answered
  int iterations_median = 0, iterations_p99 = 0;  // of the solved calls
};

struct ReferenceCheck {
  std::size_t starts = 0;
  std::size_t targets = 0;    // per start
  bool free_targets = false;  // targets are free points of the map (no target regions)
  // Landmarks and lights with no free point in the keep-out scene (buried in an obstacle or in
  // a danger's band): the sampling heuristic never aims at them, so they get no queries.
  std::vector<std::string> unaimed;
  // Goals where no free point was found: every query to one fails ("invalid goal"), in episodes
  // as here; a world to mend.
  std::vector<std::string> goals_without_free_point;
  double free_space_scale = 0;     // of the keep-out scene (motion::free_space_scale)
  std::vector<ReferenceRun> runs;  // "world", then "defaults"
};

// `starts` random starts on the move lattice through the first spawn (valid in the keep-out
// scene of one robot of the world), each to a target per goal and per landmark and light region
// the sampling heuristic aims at, in the world's scene (one episode's layout where the scenario
// draws one per episode), else to four free points; seeded by `seed`.
ReferenceCheck check_reference_policy(const world::World& world, int starts, std::uint64_t seed);

}  // namespace ropras3::sim::experiment
