// bench_deadline: how far planning calls run past their budget. For every committed world and
// every solver it runs closed-loop episodes (sim::experiment::run_episode, as `ropras3 run`
// does) with a time budget of B per planning call and collects every call's thread CPU time and
// wall time, so the beliefs planned from are those real episodes meet. Per world and solver:
// calls, and the median, p95, p99 and max of (call time - B), CPU and wall; the share of calls
// whose SBMP query the deadline stopped; the machine's load before and after. Not run by CI.
//
//   build/bin/bench_deadline                       # every world and solver, B = the world's
//   build/bin/bench_deadline --budget 0.1 --calls 100 maze2d random3d_1   # some worlds
//   build/bin/bench_deadline --solvers rop,bvamp
//
// Results table: bench/README.md (planning deadline).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "planner/solvers/solver.h"
#include "sim/experiment/episode.h"
#include "sim/experiment/world_planning.h"
#include "sim/scenarios/scenario.h"
#include "sim/world/world.h"
#include "sim/world/world_files.h"

namespace {
namespace ex = ropras3::sim::experiment;
namespace solvers = ropras3::planner::solvers;

std::string loadavg() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return a + " " + b + " " + c;
}

// Nearest-rank percentile of sorted values.
double percentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return NAN;
  const std::size_t k = std::size_t(std::ceil(p * double(sorted.size())));
  return sorted[std::min(sorted.size() - 1, k > 0 ? k - 1 : 0)];
}

std::string ms(double s) {
  return fmt::format("{:.2f}", 1e3 * s);
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  double budget = 0;  // 0: the world's own (0.1 s Light-Dark, 1 s elsewhere)
  int calls = 100;
  std::vector<std::string> solver_names = {"rop", "refbasic", "bvamp", "pomcp", "rpomcp"};
  std::vector<std::string> worlds;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--budget" && i + 1 < argc) {
      budget = std::atof(argv[++i]);
    } else if (a == "--calls" && i + 1 < argc) {
      calls = std::atoi(argv[++i]);
    } else if (a == "--solvers" && i + 1 < argc) {
      solver_names = split(argv[++i]);
    } else if (!a.empty() && a[0] != '-') {
      worlds.push_back(a);
    } else {
      fmt::print(stderr, "bench_deadline: unknown argument '{}'\n", a);
      return 2;
    }
  }
  if (worlds.empty())
    worlds = {"lightdark",  "maze2d",     "maze2d_corridors", "random3d_1",      "random3d_2",
              "random3d_3", "random3d_4", "dronetag",         "dronetag_pillars"};
  fmt::print("load average at the start: {}\n\n", loadavg());
  fmt::print(
      "| world | solver | B | calls | episodes | CPU - B: median | p95 | p99 | max | wall - B: "
      "median | p95 | p99 | max | SBMP stopped | worst call: sims, SBMP calls |\n");
  fmt::print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
  for (const std::string& name : worlds) {
    const auto world = ropras3::sim::world::World::load(ropras3::sim::world::source_tree() +
                                                        "/worlds/" + name + ".xml");
    const ex::WorldPlanning planning(world);
    const double b = budget > 0 ? budget : ropras3::sim::scenarios::plan_seconds(world);
    for (const std::string& solver : solver_names) {
      ex::EpisodeSettings settings;
      settings.planner = solver;
      settings.budget = solvers::Budget::time(b);
      settings.recorded_particles = 0;
      // Several episodes per cell, so the beliefs are those of several runs, early and late.
      settings.max_plans = std::max(10, calls / 4);
      std::vector<double> cpu, wall;
      std::int64_t stopped = 0;
      double worst = -1;
      std::string worst_what;
      int episodes = 0;
      for (int k = 0; int(cpu.size()) < calls && k < 200; ++k) {
        const ex::EpisodeRecord r =
            ex::run_episode(world, planning, settings, ex::episode_seed(11, k));
        ++episodes;
        for (const ex::StepRecord& s : r.trajectory) {
          if (!s.plan) continue;
          const solvers::PlanStats& st = s.plan->stats;
          cpu.push_back(st.total_seconds - b);
          wall.push_back(st.wall_seconds - b);
          if (st.sbmp_stopped > 0) ++stopped;
          if (st.total_seconds - b > worst) {
            worst = st.total_seconds - b;
            worst_what = fmt::format("{}, {}", st.simulations, st.sbmp_calls);
          }
        }
      }
      std::sort(cpu.begin(), cpu.end());
      std::sort(wall.begin(), wall.end());
      fmt::print(
          "| {} | {} | {} s | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {:.0f} % | {} |\n",
          name, solver, b, cpu.size(), episodes, ms(percentile(cpu, 0.5)),
          ms(percentile(cpu, 0.95)), ms(percentile(cpu, 0.99)), ms(cpu.back()),
          ms(percentile(wall, 0.5)), ms(percentile(wall, 0.95)), ms(percentile(wall, 0.99)),
          ms(wall.back()), 100.0 * double(stopped) / double(cpu.size()), worst_what);
      std::fflush(stdout);
    }
  }
  fmt::print("\nload average at the end: {}\n", loadavg());
  return 0;
}
