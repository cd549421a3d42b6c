// `ropras3 world reference FILE`: how often the reference policy (RRT-Connect on the danger
// keep-out scene) fails in a world, with the world's rrt_* settings and with the defaults side
// by side, so a user can see what tuning them buys before running episodes. The queries are
// the planner's: from lattice points to targets drawn as its sampling heuristic draws them (a
// free point of each goal, landmark and light region; free points of the map for Drone Tag,
// whose drones are planned one at a time).
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "planner/heuristics/targets.h"
#include "planner/motion/motion_planner.h"
#include "planner/pomdp/model.h"
#include "planner/pomdp/rules.h"
#include "planner/random.h"
#include "planner/solvers/keepout.h"
#include "planner/solvers/motion_adapter.h"
#include "sim/episode.h"
#include "sim/world.h"
#include "tools/cli/commands.h"

namespace ropras3::cli {
namespace {

struct ReferenceArgs {
  std::string file;
  int starts = 400;
  std::uint64_t seed = 7;
};

// The regions the sampling heuristics aim at: goals, landmarks and lights.
std::vector<const planner::Region*> target_regions(const planner::Scene& s) {
  std::vector<const planner::Region*> out;
  for (auto kind :
       {planner::RegionKind::Goal, planner::RegionKind::Landmark, planner::RegionKind::Light})
    for (const planner::Region* r : s.regions_of(kind)) out.push_back(r);
  return out;
}

using Query = std::pair<Eigen::Vector3d, Eigen::Vector3d>;

void measure(const char* label, const planner::Scene& keepout,
             const planner::motion::RrtSettings& settings, const std::vector<Query>& queries,
             std::uint64_t seed) {
  const auto planner = planner::motion::MotionPlanner::create_single(keepout, settings);
  planner::Rng rng(seed);
  long calls = 0, failures = 0;
  std::map<std::string, long> why;
  double seconds = 0, failed_seconds = 0;
  long lattice = 0;
  std::vector<int> iterations;  // of the solved calls
  for (const auto& [start, target] : queries) {
    const auto r = planner->plan_point(start, target, rng, 10);
    ++calls;
    failures += r.solved ? 0 : 1;
    if (!r.solved) {
      ++why[planner::motion::to_string(r.status)];
      failed_seconds += r.seconds;
    } else {
      iterations.push_back(r.iterations);
      lattice += r.lattice;
    }
    seconds += r.seconds;
  }
  std::sort(iterations.begin(), iterations.end());
  auto quantile = [&](double q) {
    return iterations.empty() ? 0 : iterations[std::size_t(q * double(iterations.size() - 1))];
  };
  std::string reasons;
  for (const auto& [name, n] : why)
    reasons += fmt::format("{}{} {:.1f} %", reasons.empty() ? "" : ", ", name, 100.0 * n / calls);
  fmt::print(
      "{:<10} iterations {:>6}  range {:>6.2f} m  extend {}  failures {:5.1f} %  mean {:.3f} "
      "ms{}\n",
      label, planner->settings().max_iterations, planner->settings().range,
      planner->settings().extend_to_collision ? "yes" : "no ",
      calls ? 100.0 * failures / calls : 0.0, calls ? 1e3 * seconds / calls : 0.0,
      reasons.empty() ? "" : "  (" + reasons + ")");
  fmt::print(
      "{:<10} solved: iterations median {}, p99 {}; {:.1f} % by the lattice path; a failed "
      "call {:.2f} ms\n",
      "", quantile(0.5), quantile(0.99), calls ? 100.0 * lattice / calls : 0.0,
      failures ? 1e3 * failed_seconds / failures : 0.0);
}

void run_reference(const ReferenceArgs& a) {
  const sim::World world = sim::World::load(a.file);
  planner::Scene s = world.scene();
  planner::Rng rng(a.seed);
  if (s.params.scenario == "lightdark") {  // one episode's layout of the light and goal
    namespace rules = planner::pomdp::rules;
    rules::apply_lightdark_episode(
        s,
        rules::draw_lightdark_episode(s.bounds, rng, rules::LightDarkRules::from_params(s.params)));
  }
  const planner::Scene keepout = planner::solvers::keepout_scene(s);
  // One robot of the world (Drone Tag's drones are planned one at a time).
  std::shared_ptr<const planner::motion::MotionPlanner> checker =
      planner::motion::MotionPlanner::create_single(keepout, {});
  // Starts on the move lattice through the first spawn (where beliefs live), valid in the
  // keep-out scene, drawn uniformly.
  const double step = s.params.step_size;
  const auto spawns = s.regions_of(planner::RegionKind::Spawn);
  const Eigen::Vector3d anchor = spawns.empty() ? s.bounds.lo : spawns.front()->center;
  std::vector<Eigen::Vector3d> starts;
  for (int attempt = 0; int(starts.size()) < a.starts && attempt < 100 * a.starts; ++attempt) {
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k) {
      p[k] = rng.uniform(s.bounds.lo[k], s.bounds.hi[k]);
      p[k] = anchor[k] + step * std::round((p[k] - anchor[k]) / step);
    }
    if (s.robot.dims == 2) p.z() = s.robot.fixed_z;
    if (checker->valid(p)) starts.push_back(p);
  }
  // Targets as the sampling heuristic draws them, in the keep-out free space it uses.
  const auto model = planner::pomdp::make_model(s, planner::solvers::motion_free_space(checker));
  const planner::heuristics::TargetSampler sampler(
      *model, planner::solvers::motion_free_space(checker),
      s.params.scenario == "dronetag" ? "drone" : "uniform", {});
  const auto regions = target_regions(s);
  std::vector<Query> queries;
  for (const auto& start : starts) {
    for (const planner::Region* r : regions) queries.emplace_back(start, sampler.point_in(*r, rng));
    if (regions.empty())
      for (int k = 0; k < 4; ++k) queries.emplace_back(start, sampler.free_point(rng));
  }
  fmt::print("{}: {} starts x {} targets ({}), seed {}\n", a.file, starts.size(),
             regions.empty() ? 4 : regions.size(),
             regions.empty() ? "free points of the map"
                             : "a free point of each goal, landmark and light region",
             a.seed);
  fmt::print("free-space scale {:.2f} m (the derived range is {} of it)\n",
             planner::motion::free_space_scale(keepout, checker->settings().resolution),
             planner::motion::kRangeScale);
  measure("world", keepout, sim::reference_rrt_settings(world), queries, a.seed);
  planner::Scene plain = s;  // the same world without its rrt_* entries
  for (const char* name : {"rrt_max_iterations", "rrt_range", "rrt_extend"})
    plain.params.extra.erase(name);
  measure("defaults", keepout, sim::reference_rrt_settings(plain), queries, a.seed);
}

}  // namespace

void add_world_reference(CLI::App& world) {
  auto a = std::make_shared<ReferenceArgs>();
  CLI::App* cmd = world.add_subcommand(
      "reference", "measure the reference policy's (RRT-Connect) failure rate in a world");
  cmd->add_option("file", a->file, "MJCF world file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--starts", a->starts, "random lattice starts")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", a->seed, "seed of the starts and of RRT-Connect")
      ->capture_default_str();
  cmd->callback([a] { run_reference(*a); });
}

}  // namespace ropras3::cli
