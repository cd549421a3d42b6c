#include "sim/world/reachability.h"

#include <fmt/format.h>

#include <cmath>
#include <memory>

#include "planner/heuristics/distance_field.h"
#include "planner/motion/motion_planner.h"
#include "sim/world/world_error.h"

namespace ropras3::sim::world {

void check_goals_reachable(const std::string& path, const planner::Scene& scene) {
  const auto spawns = scene.regions_of(planner::RegionKind::Spawn);
  const auto goals = scene.regions_of(planner::RegionKind::Goal);
  if (spawns.empty() || goals.empty() || scene.robot.count != 1) return;
  auto refuse = [&](const planner::Region& r, const std::string& problem) {
    throw WorldError(fmt::format("{}: site '{}': {}", path, r.name, problem));
  };
  // Only the collision checks are wanted: a set range skips measuring the free-space scale,
  // and the move lattice (the planner's fallback) is not built.
  planner::motion::RrtSettings checks;
  checks.range = 1;
  checks.lattice_fallback = false;
  std::unique_ptr<planner::motion::MotionPlanner> free;
  try {
    free = planner::motion::MotionPlanner::create_single(scene, checks);
  } catch (const std::invalid_argument& e) {
    throw WorldError(fmt::format("{}: robot: {}", path, e.what()));
  }
  auto centre = [&](const planner::Region& r) {
    Eigen::Vector3d c = r.center;
    if (scene.robot.dims == 2) c.z() = scene.robot.fixed_z;
    return c;
  };
  for (const planner::Region* s : spawns)
    if (!free->valid(centre(*s)))
      refuse(*s, "its centre is inside an obstacle: the robot cannot start there");
  std::unique_ptr<planner::heuristics::DistanceField> field;
  try {
    field = std::make_unique<planner::heuristics::DistanceField>(
        scene, centre(*spawns.front()),
        [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return free->step_valid(a, b); });
  } catch (const std::invalid_argument& e) {
    refuse(*spawns.front(), e.what());
  }
  for (const planner::Region* s : spawns) {
    if (std::isfinite(field->moves_to_goal(centre(*s)))) continue;
    // Say which end is wrong: a goal whose lattice point is inside an obstacle, else the walls.
    bool goal_free = false;
    for (const planner::Region* g : goals)
      goal_free = goal_free || free->valid(field->nearest_node(centre(*g)));
    if (!goal_free)
      refuse(*goals.front(), fmt::format("inside an obstacle: its point on the robot's move "
                                         "lattice (step_size {:g} from site '{}') is not free",
                                         scene.params.step_size, spawns.front()->name));
    refuse(*s, fmt::format("no goal is reachable from it by the robot's moves (step_size {:g}): "
                           "walls close the goal, or the spawn, off",
                           scene.params.step_size));
  }
}

}  // namespace ropras3::sim::world
