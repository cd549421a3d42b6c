#include "sim/experiment/reference_check.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

#include "planner/agent/keepout.h"
#include "planner/agent/motion_adapter.h"
#include "planner/heuristics/targets.h"
#include "planner/motion/motion_planner.h"
#include "planner/random.h"
#include "planner/scenarios/scenario.h"
#include "sim/experiment/world_planning.h"
#include "sim/scenarios/scenario.h"

namespace ropras3::sim::experiment {
namespace {

using Query = std::pair<Eigen::Vector3d, Eigen::Vector3d>;

ReferenceRun measure(const char* label, const planner::Scene& keepout,
                     const planner::motion::RrtSettings& settings,
                     const std::vector<Query>& queries, std::uint64_t seed) {
  const auto planner = planner::motion::MotionPlanner::create_single(keepout, settings);
  planner::Rng rng(seed);
  ReferenceRun run;
  run.label = label;
  run.settings = planner->settings();
  std::vector<int> iterations;  // of the solved calls
  for (const auto& [start, target] : queries) {
    const auto r = planner->plan_point(start, target, rng, 10);
    ++run.calls;
    run.failures += r.solved ? 0 : 1;
    if (!r.solved) {
      ++run.failure_reasons[planner::motion::to_string(r.status)];
      run.failed_seconds += r.seconds;
    } else {
      iterations.push_back(r.iterations);
      run.lattice += r.lattice;
    }
    run.seconds += r.seconds;
  }
  std::sort(iterations.begin(), iterations.end());
  auto quantile = [&](double q) {
    return iterations.empty() ? 0 : iterations[std::size_t(q * double(iterations.size() - 1))];
  };
  run.iterations_median = quantile(0.5);
  run.iterations_p99 = quantile(0.99);
  return run;
}

}  // namespace

ReferenceCheck check_reference_policy(const world::World& world, int count, std::uint64_t seed) {
  planner::Rng rng(seed);
  // The world's scene, with one episode's layout where the scenario draws one (Light-Dark's
  // light and goal); the private model copy the scenario moves its sites in is dropped.
  std::unique_ptr<mjModel, decltype(&mj_deleteModel)> copy(nullptr, mj_deleteModel);
  const planner::Scene s = scenarios::of(world).draw_scene(world, rng, [&]() -> mjModel* {
    if (!copy) copy.reset(mj_copyModel(nullptr, world.model()));
    return copy.get();
  });
  const planner::Scene keepout = planner::agent::keepout_scene(s);
  // One robot of the world (Drone Tag's drones are planned one at a time).
  std::shared_ptr<const planner::motion::MotionPlanner> checker =
      planner::motion::MotionPlanner::create_single(keepout, {});
  // Starts on the move lattice through the first spawn (where beliefs live), valid in the
  // keep-out scene, drawn uniformly.
  const double step = s.params.step_size;
  const auto spawns = s.regions_of(planner::RegionKind::Spawn);
  const Eigen::Vector3d anchor = spawns.empty() ? s.bounds.lo : spawns.front()->center;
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
  // Targets as the sampling heuristic draws them, in the keep-out free space it uses.
  const planner::pomdp::FreeSpace free = planner::agent::motion_free_space(checker);
  const auto model = planner::scenarios::make_model(s, free);
  const planner::heuristics::TargetSampler sampler(
      *model, free, model->tracks_target() ? "drone" : "uniform", {});
  // The regions the heuristic aims at: every goal, and the landmarks and lights it kept.
  std::vector<const planner::Region*> regions = sampler.goals();
  regions.insert(regions.end(), sampler.informative().begin(), sampler.informative().end());
  ReferenceCheck out;
  for (auto kind : {planner::RegionKind::Landmark, planner::RegionKind::Light})
    for (const planner::Region* r : model->scene().regions_of(kind))  // the sampler's copy
      if (std::find(regions.begin(), regions.end(), r) == regions.end())
        out.unaimed.push_back(r->name);
  planner::Rng probe(seed + 1);  // apart from the queries' stream
  for (const planner::Region* g : sampler.goals())
    if (!free.valid(sampler.point_in(*g, probe))) out.goals_without_free_point.push_back(g->name);
  std::vector<Query> queries;
  for (const auto& start : starts) {
    for (const planner::Region* r : regions) queries.emplace_back(start, sampler.point_in(*r, rng));
    if (regions.empty())
      for (int k = 0; k < 4; ++k) queries.emplace_back(start, sampler.free_point(rng));
  }
  out.starts = starts.size();
  out.targets = regions.empty() ? 4 : regions.size();
  out.free_targets = regions.empty();
  out.free_space_scale = planner::motion::free_space_scale(keepout, checker->settings().resolution);
  out.runs.push_back(measure("world", keepout, reference_rrt_settings(world), queries, seed));
  planner::Scene plain = s;  // the same world without its rrt_* entries
  for (const char* name : {"rrt_max_iterations", "rrt_range", "rrt_extend", "rrt_balance"})
    plain.params.extra.erase(name);
  out.runs.push_back(
      measure("defaults", keepout, planner::motion::reference_settings(plain), queries, seed));
  return out;
}

}  // namespace ropras3::sim::experiment
