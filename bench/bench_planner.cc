// bench_planner: the solvers at the worlds' planning budgets (0.1 s Light-Dark, 1 s elsewhere:
// scenarios::plan_seconds) on the committed worlds, planned as episodes plan (the world's
// reference RRT-Connect settings, WorldPlanning), from one episode's scene and a 1000-particle
// initial belief. Reports per plan() call: simulations per second, tree depth reached (macro
// levels), tree nodes, distinct root macro actions, SBMP calls and failures, and the share of
// the time spent in the SBMP. Results table: bench/README.md (planner section).
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "planner/agent/keepout.h"
#include "planner/agent/kit.h"
#include "planner/agent/motion_adapter.h"
#include "planner/solvers/lattice_planner.h"
#include "sim/experiment/world_planning.h"
#include "sim/physics/environment.h"
#include "sim/scenarios/scenario.h"
#include "sim/world/world.h"
#include "sim/world/world_files.h"

namespace ropras3::bench {
namespace {
namespace agent = planner::agent;
namespace solvers = planner::solvers;
namespace sim = ropras3::sim;

// One committed world, wired as an episode wires it, and the scene of its first episode
// (drawn by its scenario: Light-Dark's layout is drawn per episode).
struct Setup {
  explicit Setup(const std::string& name)
      : world(sim::world::World::load(ropras3::sim::world::source_tree() + "/worlds/" + name +
                                      ".xml")),
        planning(world),
        scene(draw(world)),
        seconds(sim::scenarios::plan_seconds(world)) {}
  static planner::Scene draw(const sim::world::World& w) {
    sim::physics::Environment env(w, sim::scenarios::of(w));
    planner::Rng rng(3);
    return env.draw_scene(rng);
  }
  sim::world::World world;
  sim::experiment::WorldPlanning planning;
  planner::Scene scene;
  double seconds;
};

// sbmp: "rrt" (the motion core's RRT-Connect, the paper's setting) or "lattice" (exact A* on
// the move lattice). Both plan on the keep-out scene (danger zones as obstacles).
void BM_Plan(benchmark::State& state, std::string world, std::string solver_name,
             std::string heuristic, std::string sbmp) {
  const Setup setup(world);
  agent::KitOptions ko;
  ko.heuristic = heuristic;
  const agent::MotionWiring& w = setup.planning.wiring();
  const solvers::PlanFn plan_fn =
      sbmp == "rrt" ? w.sbmp
                    : solvers::lattice_plan_fn(agent::keepout_scene(setup.scene),
                                               agent::motion_free_space(w.reference));
  const agent::PlannerKit kit(setup.scene, w.free, plan_fn, ko);
  planner::Rng rng(1);
  const planner::pomdp::ParticleBelief belief = kit.initial_belief(1000, rng);
  auto solver = kit.make_solver(solver_name);
  double sims = 0, seconds = 0, sbmp_seconds = 0, depth = 0, nodes = 0, roots = 0, calls = 0,
         failures = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    const solvers::Plan p = solver->plan(belief, solvers::Budget::time(setup.seconds), seed++);
    benchmark::DoNotOptimize(p.action.moves.data());
    sims += double(p.stats.simulations);
    seconds += p.stats.total_seconds;
    sbmp_seconds += p.stats.sbmp_seconds;
    depth += p.stats.depth_reached;
    nodes += double(p.stats.tree_nodes);
    roots += p.stats.root_actions;
    calls += double(p.stats.sbmp_calls);
    failures += double(p.stats.sbmp_failures);
  }
  const double n = double(state.iterations());
  state.counters["sims_per_s"] = sims / seconds;
  state.counters["depth"] = depth / n;
  state.counters["nodes"] = nodes / n;
  state.counters["root_actions"] = roots / n;
  state.counters["sbmp_calls"] = calls / n;
  state.counters["sbmp_fail_pct"] = calls > 0 ? 100 * failures / calls : 0;
  // The queries' wall time over the plans' CPU time: the same on an idle machine, an
  // overestimate on a loaded one (sbmp_seconds is steady-clock time, see PlanStats).
  state.counters["sbmp_time_pct"] = 100 * sbmp_seconds / seconds;
}

#define PLAN_BENCH(label, world, solver, heuristic, iters)           \
  BENCHMARK_CAPTURE(BM_Plan, label, world, solver, heuristic, "rrt") \
      ->Iterations(iters)                                            \
      ->Unit(benchmark::kMillisecond)

PLAN_BENCH(lightdark_rop_entropy, "lightdark", "rop", "entropy", 10);
PLAN_BENCH(lightdark_rop_uniform, "lightdark", "rop", "uniform", 10);
PLAN_BENCH(maze2d_rop_entropy, "maze2d", "rop", "entropy", 3);
PLAN_BENCH(maze2d_rop_distance, "maze2d", "rop", "distance", 3);
BENCHMARK_CAPTURE(BM_Plan, maze2d_rop_entropy_lattice, "maze2d", "rop", "entropy", "lattice")
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond);
PLAN_BENCH(maze2d_refbasic, "maze2d", "refbasic", "entropy", 2);
PLAN_BENCH(maze2d_pomcp, "maze2d", "pomcp", "entropy", 2);
PLAN_BENCH(maze2d_rpomcp, "maze2d", "rpomcp", "entropy", 2);
PLAN_BENCH(maze2d_bvamp, "maze2d", "bvamp", "entropy", 20);
PLAN_BENCH(random3d_1_rop_entropy, "random3d_1", "rop", "entropy", 3);
PLAN_BENCH(random3d_1_rop_uniform, "random3d_1", "rop", "uniform", 3);
PLAN_BENCH(dronetag_rop_drone, "dronetag", "rop", "drone", 3);

}  // namespace
}  // namespace ropras3::bench

BENCHMARK_MAIN();
