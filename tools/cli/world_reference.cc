// `ropras3 world reference FILE`: how often the reference policy (RRT-Connect on the danger
// keep-out scene) fails in a world, with the world's rrt_* settings and with the defaults side
// by side, so a user can see what tuning them buys before running episodes.
#include <fmt/format.h>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "planner/agent/keepout.h"
#include "planner/motion/motion_planner.h"
#include "planner/motion/reference_settings.h"
#include "planner/random.h"
#include "sim/experiment/world_planning.h"
#include "sim/world/world.h"
#include "tools/cli/commands.h"

namespace ropras3::cli {
namespace {

struct ReferenceArgs {
  std::string file;
  int starts = 400;
  std::uint64_t seed = 7;
};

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

void measure(const char* label, const planner::Scene& keepout,
             const planner::motion::RrtSettings& settings,
             const std::vector<Eigen::Vector3d>& starts,
             const std::vector<Eigen::Vector3d>& targets, std::uint64_t seed) {
  const auto planner = planner::motion::MotionPlanner::create_single(keepout, settings);
  planner::Rng rng(seed);
  long calls = 0, failures = 0;
  double seconds = 0;
  for (const auto& start : starts)
    for (const auto& target : targets) {
      const auto r = planner->plan_point(start, target, rng, 10);
      ++calls;
      failures += r.solved ? 0 : 1;
      seconds += r.seconds;
    }
  fmt::print(
      "{:<10} iterations {:>6}  range {:>6.2f} m  extend {}  failures {:5.1f} %  mean {:.3f} ms\n",
      label, planner->settings().max_iterations, planner->settings().range,
      planner->settings().extend_to_collision ? "yes" : "no ",
      calls ? 100.0 * failures / calls : 0.0, calls ? 1e3 * seconds / calls : 0.0);
}

void run_reference(const ReferenceArgs& a) {
  const sim::world::World world = sim::world::World::load(a.file);
  const planner::Scene& s = world.scene();
  if (s.robot.count != 1)
    throw std::invalid_argument(a.file + ": `world reference` measures single-robot worlds");
  const planner::Scene keepout = planner::agent::keepout_scene(s);
  const auto checker = planner::motion::MotionPlanner::create_single(keepout, {});
  // Starts on the move lattice through the first spawn (where beliefs live), valid in the
  // keep-out scene, drawn uniformly.
  const double step = s.params.step_size;
  const auto spawns = s.regions_of(planner::RegionKind::Spawn);
  const Eigen::Vector3d anchor = spawns.empty() ? s.bounds.lo : spawns.front()->center;
  planner::Rng rng(a.seed);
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
  const auto targets = targets_of(s);
  fmt::print("{}: {} starts x {} targets (goals, landmarks, lights), seed {}\n", a.file,
             starts.size(), targets.size(), a.seed);
  measure("world", keepout, sim::experiment::reference_rrt_settings(world), starts, targets,
          a.seed);
  planner::Scene plain = s;  // the same world without its rrt_* entries
  for (const char* name : {"rrt_max_iterations", "rrt_range", "rrt_extend"})
    plain.params.extra.erase(name);
  measure("defaults", keepout, planner::motion::reference_rrt_settings(plain), starts, targets,
          a.seed);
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
