// `ropras3 world inspect FILE`: what the scene extractor makes of a world file.
#include <fmt/format.h>

#include <string>

#include "sim/experiment/world_planning.h"
#include "sim/world/world.h"
#include "tools/cli/commands.h"
#include "tools/cli/validators.h"

namespace ropras3::cli {
namespace {

std::string vec(const Eigen::Vector3d& v) {
  return fmt::format("({:.3g}, {:.3g}, {:.3g})", v.x(), v.y(), v.z());
}

void run_inspect(const std::string& file) {
  const sim::world::World world = sim::world::World::load(file);
  // The checks `run` makes before its first episode, so a world inspect passes, run accepts.
  sim::experiment::check_planning_entries(world, sim::experiment::WorldPlanning(world));
  const planner::Scene& s = world.scene();
  const planner::TaskParams& p = s.params;
  fmt::print("world     {}\n", file);
  fmt::print("scenario  {}\n", p.scenario);
  fmt::print("bounds    {} .. {}\n", vec(s.bounds.lo), vec(s.bounds.hi));
  const planner::Robot& r = s.robot;
  fmt::print("robot     {} x{} {}-D, {} {}{}\n", world.robots().front().name, r.count, r.dims,
             r.shape == planner::RobotShape::Box ? "box half" : "sphere radius",
             r.shape == planner::RobotShape::Box ? vec(r.half) : fmt::format("{:.3g}", r.radius),
             r.dims == 2 ? fmt::format(", centre at z = {:.3g}", r.fixed_z) : "");
  std::size_t rotated = 0;
  for (const planner::Box& b : s.boxes) rotated += b.axis_aligned ? 0 : 1;
  fmt::print("obstacles {} (boxes {} of which rotated {}, spheres {}, capsules {}, cylinders {})\n",
             s.obstacle_count(), s.boxes.size(), rotated, s.spheres.size(), s.capsules.size(),
             s.cylinders.size());
  if (world.target_body() >= 0) fmt::print("target    mocap body 'target'\n");
  fmt::print("regions   {}\n", s.regions.size());
  for (const planner::Region& g : s.regions) {
    const char* shape = g.shape == planner::RegionShape::Box      ? "box"
                        : g.shape == planner::RegionShape::Sphere ? "sphere"
                                                                  : "cylinder";
    fmt::print("  {:<9} {:<12} {:<8} centre {} half {}\n", planner::to_string(g.kind), g.name,
               shape, vec(g.center), vec(g.half));
  }
  fmt::print("params    step_size {}  slip_prob {}  obs_noise {}  max_steps {}  discount {}\n",
             p.step_size, p.slip_prob, p.obs_noise, p.max_steps, p.discount);
  fmt::print("          step_reward {}  goal_reward {}  danger_reward {}\n", p.step_reward,
             p.goal_reward, p.danger_reward);
  for (const auto& [name, value] : p.extra) fmt::print("          {} {}\n", name, value);
}

}  // namespace

void add_world_inspect(CLI::App& world) {
  auto file = std::make_shared<std::string>();
  CLI::App* cmd =
      world.add_subcommand("inspect", "print what the scene extractor reads from a world");
  cmd->add_option("file", *file, "world name (worlds/NAME.xml) or MJCF file")
      ->required()
      ->transform(world_file());
  cmd->callback([file] { run_inspect(*file); });
}

}  // namespace ropras3::cli
