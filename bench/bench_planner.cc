// bench_planner: the solvers at the paper's planning budgets (0.1 s Light-Dark, 1 s elsewhere)
// on the bench scenes (bench_planner_scenes.h), 1000-particle initial beliefs. Reports per
// plan() call: simulations per second, tree depth reached (macro levels), tree nodes, distinct
// root macro actions, SBMP calls and failures, and the share of the time spent in the SBMP.
// Results table: bench/README.md (planner section).
#include <benchmark/benchmark.h>

#include <functional>
#include <map>
#include <memory>

#include "bench_planner_scenes.h"
#include "planner/agent/free_space.h"
#include "planner/agent/keepout.h"
#include "planner/agent/kit.h"
#include "planner/agent/motion_adapter.h"
#include "planner/solvers/lattice_planner.h"

namespace ropras3::bench {
namespace {

struct Setup {
  Scene scene;
  double seconds;
};

Setup make_setup(const std::string& scenario) {
  if (scenario == "lightdark") return {lightdark_scene(3), 0.1};
  if (scenario == "maze2d") return {maze2d_scene(), 1.0};
  if (scenario == "random3d") return {random3d_scene(1), 1.0};
  return {drone_scene(), 1.0};
}

// sbmp: "rrt" (the motion core's RRT-Connect, the paper's setting) or "lattice" (exact A* on
// the move lattice). Both plan on the keep-out scene (danger zones as obstacles).
void BM_Plan(benchmark::State& state, std::string scenario, std::string solver_name,
             std::string heuristic, std::string sbmp) {
  const Setup setup = make_setup(scenario);
  agent::KitOptions ko;
  ko.heuristic = heuristic;
  const agent::MotionWiring w = agent::wire_motion(setup.scene);
  const Scene keepout = agent::keepout_scene(setup.scene);
  const solvers::PlanFn plan_fn =
      sbmp == "rrt" ? w.sbmp : solvers::lattice_plan_fn(keepout, agent::simd_free_space(keepout));
  const agent::PlannerKit kit(setup.scene, w.free, plan_fn, ko);
  Rng rng(1);
  const pomdp::ParticleBelief belief = kit.initial_belief(1000, rng);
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
  state.counters["sbmp_time_pct"] = 100 * sbmp_seconds / seconds;
}

#define PLAN_BENCH(label, scenario, solver, heuristic, iters)           \
  BENCHMARK_CAPTURE(BM_Plan, label, scenario, solver, heuristic, "rrt") \
      ->Iterations(iters)                                               \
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
PLAN_BENCH(random3d_rop_entropy, "random3d", "rop", "entropy", 3);
PLAN_BENCH(random3d_rop_uniform, "random3d", "rop", "uniform", 3);
PLAN_BENCH(dronetag_rop_drone, "dronetag", "rop", "drone", 3);

}  // namespace
}  // namespace ropras3::bench

BENCHMARK_MAIN();
