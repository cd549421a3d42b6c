// What the agent plans with in one world, built once and shared by every episode thread: the
// motion core's checks for the generative model and its RRT-Connect, with the world's
// reference settings, as the reference policy's SBMP (planning around danger zones).
#pragma once

#include "planner/agent/motion_adapter.h"
#include "planner/motion/motion_planner.h"
#include "planner/motion/rrt_settings.h"
#include "planner/pomdp/model.h"
#include "sim/world/world.h"

namespace ropras3::sim::experiment {

// motion::reference_settings of the world's scene; throws naming the file and entry.
planner::motion::RrtSettings reference_rrt_settings(const world::World& world);

class WorldPlanning {
 public:
  explicit WorldPlanning(const world::World& world);
  const planner::pomdp::FreeSpace& free() const { return wiring_.free; }
  const planner::solvers::PlanFn& sbmp() const { return wiring_.sbmp; }
  const planner::motion::MotionPlanner& motion() const { return *wiring_.model_space; }
  // The reference policy's planner (on the keep-out scene).
  const planner::motion::MotionPlanner& reference() const { return *wiring_.reference; }
  const planner::agent::MotionWiring& wiring() const { return wiring_; }

 private:
  planner::agent::MotionWiring wiring_;
};

// Reads every optional planner and scenario entry of the world (and its --set overrides) as
// an episode would, so that one out of range (tree_depth 0, capture_radius -1, …) is refused
// before any episode runs, naming the file and the entry; `ropras3 world inspect` and `run`
// share it. Throws std::invalid_argument.
void check_planning_entries(const world::World& world, const WorldPlanning& planning);

}  // namespace ropras3::sim::experiment
