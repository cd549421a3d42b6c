#include "planner/agent/motion_adapter.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "planner/agent/keepout.h"
#include "planner/pomdp/rules.h"

namespace ropras3::planner::agent {

pomdp::FreeSpace motion_free_space(std::shared_ptr<const motion::MotionPlanner> planner) {
  if (!planner || planner->robots() != 1)
    throw std::invalid_argument("motion_free_space: needs a single-robot MotionPlanner");
  pomdp::FreeSpace f;
  f.valid = [planner](const Eigen::Vector3d& q) { return planner->valid(q); };
  f.step_valid = [planner](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return planner->step_valid(a, b);
  };
  return f;
}

solvers::PlanFn rrt_plan_fn(std::shared_ptr<const motion::MotionPlanner> planner) {
  if (!planner || planner->robots() != 1)
    throw std::invalid_argument("rrt_plan_fn: needs a single-robot MotionPlanner");
  return [planner](const Eigen::Vector3d& start, const Eigen::Vector3d& goal, Rng& rng,
                   int max_steps, const Deadline& deadline) {
    motion::PlanResult r = planner->plan_point(start, goal, rng, max_steps, deadline);
    solvers::SbmpResult out;
    out.stopped = r.status == motion::PlanStatus::Deadline;
    // A path of no moves that ends at the goal is a success (the particle is already at its
    // target); no moves short of the goal means the first move along the path was blocked.
    out.solved = r.solved && (r.macro.steps() > 0 || r.macro_reaches_goal);
    out.action = std::move(r.macro);
    out.action.robots = 1;
    return out;
  };
}

solvers::PlanFn band_escape_plan_fn(std::shared_ptr<const motion::MotionPlanner> reference,
                                    std::shared_ptr<const motion::MotionPlanner> model_space,
                                    const Scene& scene) {
  if (!model_space || model_space->robots() != 1)
    throw std::invalid_argument("band_escape_plan_fn: needs a single-robot model-space planner");
  solvers::PlanFn plan = rrt_plan_fn(reference);
  std::vector<Region> dangers;
  for (const Region* r : scene.regions_of(RegionKind::Danger)) dangers.push_back(*r);
  const bool planar = scene.robot.dims == 2;
  const int moves = 2 * scene.robot.dims;
  const double step = scene.params.step_size;
  return [=](const Eigen::Vector3d& start, const Eigen::Vector3d& goal, Rng& rng, int max_steps,
             const Deadline& deadline) {
    if (reference->valid(start) || !model_space->valid(start) || dangers.empty())
      return plan(start, goal, rng, max_steps, deadline);
    auto in_danger = [&](const Eigen::Vector3d& p) {
      for (const Region& r : dangers)
        if (pomdp::rules::distance_to(r, p, planar) <= 0) return true;
      return false;
    };
    // Breadth-first over lattice moves from the start (a few hundred nodes at most).
    constexpr int kMaxEscape = 6;
    constexpr std::size_t kMaxNodes = 512;
    struct Node {
      Eigen::Vector3d p;
      int parent;
      Move move;
      int depth;
    };
    std::vector<Node> nodes{{start, -1, 0, 0}};
    int found = -1;
    for (std::size_t i = 0; i < nodes.size() && found < 0 && nodes.size() < kMaxNodes; ++i) {
      if (nodes[i].depth >= kMaxEscape) break;
      for (int m = 0; m < moves && found < 0; ++m) {
        const Eigen::Vector3d q = nodes[i].p + move_delta(Move(m), step);
        const bool seen = std::any_of(nodes.begin(), nodes.end(), [&](const Node& n) {
          return (n.p - q).cwiseAbs().maxCoeff() < 0.25 * step;
        });
        if (seen || in_danger(q) || !model_space->step_valid(nodes[i].p, q)) continue;
        nodes.push_back({q, int(i), Move(m), nodes[i].depth + 1});
        if (reference->valid(q)) found = int(nodes.size()) - 1;
      }
    }
    if (found < 0) return plan(start, goal, rng, max_steps, deadline);  // the failure it is
    std::vector<Move> escape;
    for (int k = found; nodes[k].parent >= 0; k = nodes[k].parent) escape.push_back(nodes[k].move);
    std::reverse(escape.begin(), escape.end());
    solvers::SbmpResult out;
    out.action.robots = 1;
    if (int(escape.size()) >= max_steps) {  // the walk out of the band fills the macro action
      escape.resize(std::size_t(std::max(max_steps, 1)));
      out.solved = true;
      out.action.moves = std::move(escape);
      return out;
    }
    solvers::SbmpResult rest =
        plan(nodes[found].p, goal, rng, std::max(0, max_steps - int(escape.size())), deadline);
    out.solved = rest.solved;
    out.stopped = rest.stopped;
    out.action.moves = std::move(escape);
    if (rest.solved)
      out.action.moves.insert(out.action.moves.end(), rest.action.moves.begin(),
                              rest.action.moves.end());
    if (int(out.action.moves.size()) > max_steps) out.action.moves.resize(std::size_t(max_steps));
    return out;
  };
}

MotionWiring wire_motion(const Scene& scene, const motion::RrtSettings& settings) {
  MotionWiring w;
  w.model_space = motion::MotionPlanner::create_single(scene, settings);
  w.reference = motion::MotionPlanner::create_single(keepout_scene(scene), settings);
  w.free = motion_free_space(w.model_space);
  // `keepout_band` 0 plans without the escape (the old behaviour, for ablations).
  w.sbmp = scene.params.extra_or("keepout_band", 1, 0, 1, true) != 0
               ? band_escape_plan_fn(w.reference, w.model_space, scene)
               : rrt_plan_fn(w.reference);
  return w;
}

}  // namespace ropras3::planner::agent
