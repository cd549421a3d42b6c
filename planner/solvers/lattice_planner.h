// LatticePlanner: an exact shortest-path planner on the primitive-move lattice through the
// start (A* with the Manhattan heuristic, ties broken towards deeper nodes and then at random,
// so equal-length paths vary with the seed). It stands in for the SBMP where a lattice search is
// cheap and exact (Light- Dark's empty box, tests) and is the reference the RRT-Connect macro
// actions are compared with; the scenarios' benchmarks use the motion core's RRT-Connect.
#pragma once

#include "planner/pomdp/model.h"
#include "planner/scene.h"
#include "planner/solvers/solver.h"

namespace ropras3::planner::solvers {

// A PlanFn for one robot of `scene` over `free`. Searches at most `max_nodes` lattice nodes
// (0: the whole lattice in scene.bounds). The goal counts as reached at the first node within
// half a step of it on every axis; unreachable goals give solved = false. Past the call's
// deadline (checked every 64 expansions) it stops: stopped, not solved.
PlanFn lattice_plan_fn(const Scene& scene, pomdp::FreeSpace free, std::size_t max_nodes = 0);

}  // namespace ropras3::planner::solvers
