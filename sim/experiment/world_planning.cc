#include "sim/experiment/world_planning.h"

#include <memory>

#include "planner/agent/kit.h"
#include "sim/scenarios/scenario.h"

namespace ropras3::sim::experiment {

planner::motion::RrtSettings reference_rrt_settings(const world::World& world) {
  return world::naming_file(world,
                            [&] { return planner::motion::reference_settings(world.scene()); });
}

WorldPlanning::WorldPlanning(const world::World& world)
    : wiring_(planner::agent::wire_motion(world.scene(), reference_rrt_settings(world))) {}

void check_planning_entries(const world::World& world, const WorldPlanning& planning) {
  world::naming_file(world, [&] {
    const planner::TaskParams& p = world.params();
    (void)scenarios::plan_seconds(world);
    (void)p.extra_or("max_plans", 0, 0, 1e9, true);
    (void)p.extra_or("replan_on_reading", 1, 0, 1, true);
    (void)p.extra_or("replan_risk", 0, 0, 1, false);
    (void)p.extra_or("replan_risk_steps", 0, 0, 1e6, true);
    // A scene as an episode draws it (Light-Dark's layout is drawn per episode), from a seed
    // of its own: no episode's draws are touched.
    planner::Rng rng(1);
    std::unique_ptr<mjModel, void (*)(mjModel*)> copy(nullptr, mj_deleteModel);
    const planner::Scene scene = scenarios::of(world).draw_scene(world, rng, [&] {
      if (!copy) copy.reset(mj_copyModel(nullptr, world.model()));
      return copy.get();
    });
    const planner::agent::PlannerKit kit(scene, planning.free(), planning.sbmp(), {});
    for (const std::string& name : planner::solvers::solver_names()) (void)kit.make_solver(name);
    return 0;
  });
}

}  // namespace ropras3::sim::experiment
