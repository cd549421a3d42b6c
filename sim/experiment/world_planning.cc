#include "sim/experiment/world_planning.h"

namespace ropras3::sim::experiment {

planner::motion::RrtSettings reference_rrt_settings(const world::World& world) {
  return world::naming_file(world,
                            [&] { return planner::motion::reference_settings(world.scene()); });
}

WorldPlanning::WorldPlanning(const world::World& world)
    : wiring_(planner::agent::wire_motion(world.scene(), reference_rrt_settings(world))) {}

}  // namespace ropras3::sim::experiment
