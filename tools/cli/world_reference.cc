// `ropras3 world reference FILE`: how often the reference policy (RRT-Connect on the danger
// keep-out scene) fails in a world, with the world's rrt_* settings and with the defaults side
// by side, so a user can see what tuning them buys before running episodes. The queries are
// the planner's (sim/experiment/reference_check.h).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <string>

#include "planner/motion/rrt_settings.h"
#include "sim/experiment/reference_check.h"
#include "sim/world/world.h"
#include "tools/cli/commands.h"
#include "tools/cli/validators.h"

namespace ropras3::cli {
namespace {

struct ReferenceArgs {
  std::string file;
  int starts = 400;
  std::uint64_t seed = 7;
};

void print_run(const sim::experiment::ReferenceRun& run) {
  std::string reasons;
  for (const auto& [name, n] : run.failure_reasons)
    reasons +=
        fmt::format("{}{} {:.1f} %", reasons.empty() ? "" : ", ", name, 100.0 * n / run.calls);
  fmt::print(
      "{:<10} iterations {:>6}  range {:>6.2f} m  extend {}  failures {:5.1f} %  mean {:.3f} "
      "ms{}\n",
      run.label, run.settings.max_iterations, run.settings.range,
      run.settings.extend_to_collision ? "yes" : "no ",
      run.calls ? 100.0 * run.failures / run.calls : 0.0,
      run.calls ? 1e3 * run.seconds / run.calls : 0.0,
      reasons.empty() ? "" : "  (" + reasons + ")");
  fmt::print(
      "{:<10} solved: iterations median {}, p99 {}; {:.1f} % by the lattice path; a failed "
      "call {:.2f} ms\n",
      "", run.iterations_median, run.iterations_p99,
      run.calls ? 100.0 * run.lattice / run.calls : 0.0,
      run.failures ? 1e3 * run.failed_seconds / run.failures : 0.0);
}

void run_reference(const ReferenceArgs& a) {
  const sim::world::World world = sim::world::World::load(a.file);
  const sim::experiment::ReferenceCheck r =
      sim::experiment::check_reference_policy(world, a.starts, a.seed);
  fmt::print("{}: {} starts x {} targets ({}), seed {}\n", a.file, r.starts, r.targets,
             r.free_targets ? "free points of the map"
                            : "a free point of each goal, landmark and light region aimed at",
             a.seed);
  if (!r.unaimed.empty())
    fmt::print(
        "{} landmark/light region(s) with no free point in the keep-out scene, never aimed at "
        "(no queries): {}\n",
        r.unaimed.size(), fmt::join(r.unaimed, ", "));
  for (const std::string& g : r.goals_without_free_point)
    fmt::print(
        "warning: {}: no free point found in goal \"{}\" (in an obstacle or a danger's band); "
        "every plan to it fails\n",
        a.file, g);
  fmt::print("free-space scale {:.2f} m (the derived range is {} of it)\n", r.free_space_scale,
             planner::motion::kRangeScale);
  for (const sim::experiment::ReferenceRun& run : r.runs) print_run(run);
}

}  // namespace

void add_world_reference(CLI::App& world) {
  auto a = std::make_shared<ReferenceArgs>();
  CLI::App* cmd = world.add_subcommand(
      "reference", "measure the reference policy's (RRT-Connect) failure rate in a world");
  cmd->add_option("file", a->file, "world name (worlds/NAME.xml) or MJCF file")
      ->required()
      ->transform(world_file());
  cmd->add_option("--starts", a->starts, "random lattice starts")
      ->capture_default_str()
      ->check(whole_number(1, 10000000));
  cmd->add_option("--seed", a->seed, "seed of the starts and of RRT-Connect")
      ->check(any_uint64())
      ->capture_default_str();
  cmd->callback([a] { run_reference(*a); });
}

}  // namespace ropras3::cli
