#include "sim/experiment/reference_check.h"

#include <cmath>
#include <stdexcept>

#include "planner/agent/keepout.h"
#include "planner/motion/motion_planner.h"
#include "planner/motion/reference_settings.h"
#include "planner/random.h"
#include "sim/experiment/world_planning.h"

namespace ropras3::sim::experiment {
namespace {

// The targets the sampling heuristics aim at: every goal, landmark and light region's centre.
std::vector<Eigen::Vector3d> targets_of(const planner::Scene& s) {
  std::vector<Eigen::Vector3d> out;
  for (auto kind :
       {planner::RegionKind::Goal, planner::RegionKind::Landmark, planner::RegionKind::Light})
    for (const planner::Region* r : s.regions_of(kind)) {
      Eigen::Vector3d c = r->center;
      if (s.robot.dims == 2) c.z() = s.robot.fixed_z;
      out.push_back(c);
    }
  return out;
}

ReferenceRun measure(const char* label, const planner::Scene& keepout,
                     const planner::motion::RrtSettings& settings,
                     const std::vector<Eigen::Vector3d>& starts,
                     const std::vector<Eigen::Vector3d>& targets, std::uint64_t seed) {
  const auto planner = planner::motion::MotionPlanner::create_single(keepout, settings);
  planner::Rng rng(seed);
  ReferenceRun run;
  run.label = label;
  run.settings = planner->settings();
  for (const auto& start : starts)
    for (const auto& target : targets) {
      const auto r = planner->plan_point(start, target, rng, 10);
      ++run.calls;
      run.failures += r.solved ? 0 : 1;
      run.seconds += r.seconds;
    }
  return run;
}

}  // namespace

ReferenceCheck check_reference_policy(const world::World& world, int count, std::uint64_t seed) {
  const planner::Scene& s = world.scene();
  if (s.robot.count != 1)
    throw std::invalid_argument(world.path() + ": `world reference` measures single-robot worlds");
  const planner::Scene keepout = planner::agent::keepout_scene(s);
  const auto checker = planner::motion::MotionPlanner::create_single(keepout, {});
  // Starts on the move lattice through the first spawn (where beliefs live), valid in the
  // keep-out scene, drawn uniformly.
  const double step = s.params.step_size;
  const auto spawns = s.regions_of(planner::RegionKind::Spawn);
  const Eigen::Vector3d anchor = spawns.empty() ? s.bounds.lo : spawns.front()->center;
  planner::Rng rng(seed);
  std::vector<Eigen::Vector3d> starts;
  for (int attempt = 0; int(starts.size()) < count && attempt < 100 * count; ++attempt) {
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k) {
      p[k] = rng.uniform(s.bounds.lo[k], s.bounds.hi[k]);
      p[k] = anchor[k] + step * std::round((p[k] - anchor[k]) / step);
    }
    if (s.robot.dims == 2) p.z() = s.robot.fixed_z;
    if (checker->valid(p)) starts.push_back(p);
  }
  const auto targets = targets_of(s);
  ReferenceCheck out;
  out.starts = starts.size();
  out.targets = targets.size();
  out.runs.push_back(
      measure("world", keepout, reference_rrt_settings(world), starts, targets, seed));
  planner::Scene plain = s;  // the same world without its rrt_* entries
  for (const char* name : {"rrt_max_iterations", "rrt_range", "rrt_extend"})
    plain.params.extra.erase(name);
  out.runs.push_back(measure("defaults", keepout, planner::motion::reference_rrt_settings(plain),
                             starts, targets, seed));
  return out;
}

}  // namespace ropras3::sim::experiment
